// DualArmModel: the two arms' RobotModels side by side, with joint vectors laid out as
// [left 7 | right 7] like every message and the simulator.
#pragma once
#include <array>

#include "controller/robot_model.h"

namespace davil {


class DualArmModel {
 public:
  explicit DualArmModel(const std::string& urdf_path = default_urdf_path(),
                        const Eigen::Isometry3d& left_base = default_base(0),
                        const Eigen::Isometry3d& right_base = default_base(1));
  const RobotModel& arm(int a) const { return arms_[a]; }
  std::array<ArmLimits, 2> limits() const { return {arms_[0].limits(), arms_[1].limits()}; }
  void compute(const Vector14d& q, const Vector14d& qd, const std::array<double, 2>& finger_width,
               std::array<ArmDynamics, 2>* out) const;
  // h = C qd + g for both arms: the torque that holds the arms where they are.
  Vector14d bias(const Vector14d& q, const Vector14d& qd, const std::array<double, 2>& finger_width) const;

 private:
  std::array<RobotModel, 2> arms_;
};

}  // namespace davil
