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
  Vector14d h;
  for (int a = 0; a < 2; ++a) h.segment<7>(7 * a) = arms_[a].bias(q.segment<7>(7 * a), qd.segment<7>(7 * a), finger_width[a]);
  return h;
}

}  // namespace davil
