#include "controller/dual_arm_model.h"

namespace davil {

DualArmModel::DualArmModel(const std::string& urdf_path, const Eigen::Isometry3d& left_base,
                           const Eigen::Isometry3d& right_base)
    : arms_{RobotModel(urdf_path, left_base), RobotModel(urdf_path, right_base)} {}

void DualArmModel::compute(const Vector14d& q, const Vector14d& qd, const std::array<double, 2>& finger_width,
                           std::array<ArmDynamics, 2>* out) const {
  for (int a = 0; a < 2; ++a) arms_[a].compute(q.segment<7>(7 * a), qd.segment<7>(7 * a), finger_width[a], &(*out)[a]);
}

Vector14d DualArmModel::bias(const Vector14d& q, const Vector14d& qd, const std::array<double, 2>& finger_width) const {
  std::array<ArmDynamics, 2> d;
  compute(q, qd, finger_width, &d);
  Vector14d h;
  h << d[0].h, d[1].h;
  return h;
}

}  // namespace davil
