// Adam (Kingma & Ba) over a network's parameter blocks, with the global gradient-norm clip PPO
// uses before each step.
#pragma once
#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "rl/mlp.h"

namespace davil::rl {

struct Adam {
  double beta1 = 0.9, beta2 = 0.999, eps = 1e-5;
  Eigen::VectorXd m, v;  // first and second moments, all blocks end to end
  int64_t t = 0;

  // Scales the gradients so their global L2 norm is at most max_norm (<= 0: no clip); returns
  // the norm before clipping.
  static double clip_grad_norm(const std::vector<ParamRef>& params, double max_norm);
  void step(const std::vector<ParamRef>& params, double lr);
};

}  // namespace davil::rl
