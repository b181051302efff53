// The vector types every module shares. Joint vectors are [left 7 | right 7]; arm 0 is the left
// arm. A 6-vector is force (or translation) first, then torque (or rotation).
#pragma once
#include <Eigen/Dense>

namespace davil {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector7d = Eigen::Matrix<double, 7, 1>;
using Vector14d = Eigen::Matrix<double, 14, 1>;

}  // namespace davil
