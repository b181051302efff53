// RunningNorm: running mean and variance of the observations (the parallel update of Chan et
// al., as Stable-Baselines3's VecNormalize), and the clipped standardisation the policy sees.
// Training updates it after each rollout, so every decision within a rollout, and the update
// that learns from it, see the same statistics.
#pragma once
#include <Eigen/Dense>

namespace davil::rl {

struct RunningNorm {
  Eigen::VectorXd mean, var;
  double count = 1e-4;  // as VecNormalize: a tiny prior count keeps the first update finite
  double clip = 10;

  RunningNorm() = default;
  explicit RunningNorm(int dim, double clip = 10);
  void update(const Eigen::MatrixXd& batch);  // one sample per column
  void normalize(const Eigen::VectorXd& x, Eigen::VectorXd* out) const;
  int dim() const { return int(mean.size()); }
};

}  // namespace davil::rl
