// Pose: a rigid transform as position + unit quaternion, the form every message carries
// (x y z, qw qx qy qz).
#pragma once
#include <Eigen/Dense>
#include <Eigen/Geometry>

namespace davil {

struct Pose {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();

  Eigen::Isometry3d iso() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = q.toRotationMatrix();
    t.translation() = p;
    return t;
  }
  static Pose from(const Eigen::Isometry3d& t) { return {t.translation(), Eigen::Quaterniond(t.linear()).normalized()}; }
  static Pose from7(const double* v) { return {{v[0], v[1], v[2]}, Eigen::Quaterniond(v[3], v[4], v[5], v[6]).normalized()}; }
  // As sent, bit for bit (for poses that were normalised before they were written out).
  static Pose raw7(const double* v) { return {{v[0], v[1], v[2]}, Eigen::Quaterniond(v[3], v[4], v[5], v[6])}; }
  void to7(double* v) const {
    for (int k = 0; k < 3; ++k) v[k] = p[k];
    v[3] = q.w(); v[4] = q.x(); v[5] = q.y(); v[6] = q.z();
  }
  Pose operator*(const Pose& o) const { return {p + q * o.p, (q * o.q).normalized()}; }
  Pose inverse() const {
    Eigen::Quaterniond qi = q.conjugate();
    return {-(qi * p), qi};
  }
};

}  // namespace davil
