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
  // Linear decay of the learning rate from learning_rate (progress 0) to this (progress 1);
  // < 0: constant (the committed policies' setting).
  double learning_rate_final = -1;
  // Trust region: an update's epochs stop at the first minibatch whose approximate KL to the
  // rollout's policy exceeds 1.5 target_kl, before its step (as Stable-Baselines3); 0: never.
  double target_kl = 0;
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
  LossTerms loss;       // means over the minibatches of the last epoch run
  LossTerms loss_mean;  // means over every minibatch stepped, all epochs (SB3's figures)
  double grad_norm = 0;  // mean pre-clip norm
  double explained_variance = 0;
  int epochs_run = 0;         // whole or partial epochs; fewer than cfg.epochs after an early stop
  bool stopped_early = false;  // the target KL ended the update
  int minibatches = 0;         // steps taken
  double learning_rate = 0;
};

double learning_rate_at(const PpoConfig& cfg, double progress);  // progress in [0, 1] of the run

// One minibatch: gathers the samples idx, normalises their advantages (mean 0, sd 1), zeroes the
// network's gradients and accumulates the loss's gradient. The update's step calls this.
LossTerms minibatch_gradient(ActorCritic& net, const Rollout& r, const std::vector<double>& adv,
                             const std::vector<double>& ret, const std::vector<int>& idx, const PpoConfig& cfg);

// `progress`: how far the run is (decisions so far / planned), for the learning-rate schedule.
UpdateStats ppo_update(ActorCritic& net, Adam& adam, const Rollout& r, const PpoConfig& cfg, uint64_t seed,
                       double progress = 0);

}  // namespace davil::rl
