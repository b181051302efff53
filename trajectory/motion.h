// Motion of a frame along a reference: pose, twist and acceleration, all in the world frame
// (linear velocity of the frame origin, angular velocity; their time derivatives).
#pragma once
#include "robot/pose.h"

namespace davil {

struct Motion {
  Pose pose;
  Eigen::Matrix<double, 6, 1> twist = Eigen::Matrix<double, 6, 1>::Zero();  // v, w
  Eigen::Matrix<double, 6, 1> accel = Eigen::Matrix<double, 6, 1>::Zero();  // dv, dw
};

// Interpolates from a to b with the time scaling (s, ds, dds): straight line in position,
// SLERP (shortest arc) in orientation, both following the same s.
Motion interpolate(const Pose& a, const Pose& b, double s, double ds, double dds);

// Motion of a frame rigidly attached to `body` at `offset` (expressed in the body frame).
Motion attached(const Motion& body, const Pose& offset);

// Orientation error as the quaternion logarithm: the rotation vector (world frame) taking
// `from` to `to`, shortest arc.
Eigen::Vector3d rotation_error(const Eigen::Quaterniond& to, const Eigen::Quaterniond& from);

}  // namespace davil
