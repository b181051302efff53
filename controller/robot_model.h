// RobotModel: the controller's model of one Panda arm, read from the URDF with liburdfdom into
// an orocos KDL chain from the base link to the tool point, placed in the world at the arm's
// base pose. Gives, in the world frame: tool pose, the 6x7 Jacobian (rows: linear, angular;
// reference point: the tool point), Jdot*qdot, the joint-space mass matrix M (with the joint
// armature added to its diagonal, as MuJoCo does) and h = C(q, qd) qd + g(q).
//
// Links hanging off the chain (the two fingers) are lumped into the hand at the current finger
// opening, so M and h stay exact while the hand opens and closes.
// Not thread-safe: compute() reuses internal buffers so it never allocates on the 1 kHz path.
#pragma once
#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "robot/types.h"

namespace davil {

struct ArmLimits {
  Eigen::Matrix<double, 7, 1> q_min, q_max, qd_max, tau_max;
};

struct ArmDynamics {
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();  // tool point in world
  Eigen::Matrix<double, 6, 7> J = Eigen::Matrix<double, 6, 7>::Zero();
  Eigen::Matrix<double, 6, 1> Jdqd = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 7, 7> M = Eigen::Matrix<double, 7, 7>::Zero();
  Eigen::Matrix<double, 7, 1> h = Eigen::Matrix<double, 7, 1>::Zero();
};

class RobotModel {
 public:
  // Reflected rotor inertia per joint, kg m^2 (the MJCF uses the same; a test checks it).
  static constexpr double kArmature = 0.1;

  // Throws std::runtime_error naming the file or link on failure.
  RobotModel(const std::string& urdf_path, const Eigen::Isometry3d& base_in_world,
             const std::string& base_link = "panda_link0", const std::string& tip_link = "panda_tcp");
  ~RobotModel();
  RobotModel(RobotModel&&) noexcept;
  RobotModel& operator=(RobotModel&&) noexcept;

  // Everything at once (what the controller needs each tick).
  void compute(const Vector7d& q, const Vector7d& qd, double finger_width, ArmDynamics* out) const;
  Eigen::Isometry3d tool_pose(const Vector7d& q) const;
  // Pose of the frame at the end of joint `n` (1..7) or of any chain link by name.
  Eigen::Isometry3d link_pose(const Vector7d& q, const std::string& link) const;
  Vector7d gravity(const Vector7d& q, double finger_width) const;
  // h = C(q, qd) qd + g(q) alone (one Newton-Euler pass), as compute() gives it.
  Vector7d bias(const Vector7d& q, const Vector7d& qd, double finger_width) const;

  const ArmLimits& limits() const;
  const Eigen::Isometry3d& base() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Default base poses of the two arms in our scene (must match models/dual_panda.xml; tested).
Eigen::Isometry3d default_base(int arm);
std::string default_urdf_path();

}  // namespace davil
