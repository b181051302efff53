#include "trajectory/motion.h"

#include <cmath>

namespace davil {

Eigen::Vector3d rotation_error(const Eigen::Quaterniond& to, const Eigen::Quaterniond& from) {
  Eigen::Quaterniond d = to * from.conjugate();
  if (d.w() < 0) d.coeffs() = -d.coeffs();  // shortest arc
  double n = d.vec().norm();
  if (n < 1e-12) return 2.0 * d.vec();      // log(q) ~ vec for tiny angles
  double angle = 2.0 * std::atan2(n, d.w());
  return d.vec() * (angle / n);
}

Motion interpolate(const Pose& a, const Pose& b, double s, double ds, double dds) {
  Motion m;
  Eigen::Vector3d dp = b.p - a.p;
  m.pose.p = a.p + s * dp;
  // Rotation vector of the whole turn, world frame: q(s) = exp(s * w/2) * q_a.
  Eigen::Vector3d turn = rotation_error(b.q, a.q);
  double angle = turn.norm();
  if (angle < 1e-12) {
    m.pose.q = a.q;
  } else {
    m.pose.q = (Eigen::Quaterniond(Eigen::AngleAxisd(s * angle, turn / angle)) * a.q).normalized();
  }
  m.twist << ds * dp, ds * turn;
  m.accel << dds * dp, dds * turn;
  return m;
}

Motion attached(const Motion& body, const Pose& offset) {
  Motion m;
  m.pose = body.pose * offset;
  Eigen::Vector3d r = body.pose.q * offset.p;  // body origin -> attached point, world frame
  Eigen::Vector3d v = body.twist.head<3>(), w = body.twist.tail<3>();
  Eigen::Vector3d a = body.accel.head<3>(), al = body.accel.tail<3>();
  m.twist << v + w.cross(r), w;
  m.accel << a + al.cross(r) + w.cross(w.cross(r)), al;
  return m;
}

}  // namespace davil
