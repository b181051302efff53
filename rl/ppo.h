// PPO (Schulman et al. 2017) for the multi-categorical stiffness action: generalised advantage
// estimation over whole episodes, then epochs of shuffled minibatches of the clipped surrogate
// + value loss - entropy bonus, gradient-norm clipping and Adam. Everything random comes from
// the seed passed in, so the same rollout and seed give the same update on any run.
#pragma once
#include <cstdint>
#include <vector>

#include "rl/actor_critic.h"
#include "rl/adam.h"

namespace davil::rl {

struct PpoConfig {
  double learning_rate = 3e-4;
  int epochs = 10;
  int minibatch = 64;
  double gamma = 0.99, lambda = 0.95;
  double clip = 0.2;
  double value_coef = 0.5, entropy_coef = 0.0;
  double max_grad_norm = 0.5;
};

// Transitions of whole episodes, in order; normalised observations as the policy saw them.
struct Rollout {
  std::vector<VectorXd> obs;
  std::vector<std::vector<int>> action;
  std::vector<double> log_prob, value, reward;
  std::vector<bool> last;  // the episode's final transition (terminal: no bootstrap)
  void clear();
  void append(const Rollout& o);
  size_t size() const { return reward.size(); }
};

// Advantages and returns (advantage + value) by GAE(gamma, lambda).
void gae(const Rollout& r, double gamma, double lambda, std::vector<double>* adv, std::vector<double>* ret);

struct LossTerms {
  double total = 0, policy = 0, value = 0, entropy = 0, approx_kl = 0, clip_fraction = 0;
};

// The PPO loss of one minibatch (columns of obs), its gradient accumulated into the network's
// parameter gradients when `backward`. adv is used as given (normalise it before).
LossTerms ppo_loss(ActorCritic& net, const MatrixXd& obs, const std::vector<std::vector<int>>& action,
                   const VectorXd& old_log_prob, const VectorXd& adv, const VectorXd& ret, const PpoConfig& cfg,
                   bool backward);

struct UpdateStats {
  LossTerms loss;  // means over the minibatches of the last epoch
  double grad_norm = 0;  // mean pre-clip norm
  double explained_variance = 0;
};

UpdateStats ppo_update(ActorCritic& net, Adam& adam, const Rollout& r, const PpoConfig& cfg, uint64_t seed);

}  // namespace davil::rl
