#include "controller/impedance_task.h"

#include "trajectory/motion.h"

namespace davil {

void impedance_terms(const ArmDynamics& dyn, const Vector7d& qd, const Motion& ref, const Vector6d& K,
                     ImpedanceTerms* out) {
  Eigen::Quaterniond q(dyn.tool.linear());
  out->e.head<3>() = ref.pose.p - dyn.tool.translation();
  out->e.tail<3>() = rotation_error(ref.pose.q, q);
  out->ed = ref.twist - dyn.J * qd;
  out->M_inv = dyn.M.llt().solve(Eigen::Matrix<double, 7, 7>::Identity());
  out->Lambda_inv = dyn.J * out->M_inv * dyn.J.transpose();
  // sqrt(Lambda) from the eigen decomposition of Lambda^-1 (symmetric positive definite).
  Eigen::SelfAdjointEigenSolver<Matrix6d> eig(out->Lambda_inv);
  Vector6d lam = eig.eigenvalues().cwiseMax(1e-9);
  const Matrix6d& V = eig.eigenvectors();
  out->Lambda = V * lam.cwiseInverse().asDiagonal() * V.transpose();
  Matrix6d sqrt_lambda = V * lam.cwiseInverse().cwiseSqrt().asDiagonal() * V.transpose();
  out->sqrt_Lambda = sqrt_lambda;
  Vector6d sqrt_k = K.cwiseSqrt();  // K >= 0: checked where it enters (stiffness_fault)
  out->D = sqrt_lambda * sqrt_k.asDiagonal();
  out->D += sqrt_k.asDiagonal() * sqrt_lambda;
  out->f = out->D * out->ed + K.asDiagonal() * out->e;
}

}  // namespace davil
