// The PPO update's limits and the pieces the other tests do not reach: the target-KL early stop
// (the update stays near the rollout's policy; without it the same update leaves it far behind),
// the linear learning-rate schedule, advantage normalisation in a minibatch's gradient, the
// ratio > 1 + clip branch, and Adam's first step.
#include <gtest/gtest.h>

#include <cmath>

#include "rl/actor_critic.h"
#include "rl/adam.h"
#include "rl/ppo.h"

using namespace davil::rl;

namespace {

// A rollout of a 6-head policy (the stiffness action's shape) with large, consistent
// advantages: the kind of batch that pushes many epochs far from the collecting policy.
Rollout six_head_rollout(ActorCritic& net, int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  Rollout r;
  for (int i = 0; i < n; ++i) {
    VectorXd o(4);
    for (int k = 0; k < 4; ++k) o[k] = normal(rng);
    Decision d = net.act(o, rng, false);
    r.obs.push_back(o);
    r.action.push_back(d.action);
    r.log_prob.push_back(d.log_prob);
    r.value.push_back(d.value);
    double rew = 0;
    for (int a : d.action) rew += a == 1 ? 1.0 : -0.2;
    r.reward.push_back(rew);
    r.last.push_back(i % 20 == 19);
  }
  return r;
}

NetShape six_heads() { return {4, {32, 32, 32, 32}, {32, 32, 32, 32}, {5, 5, 5, 5, 5, 5}}; }

// Approximate KL (k3) of the network's current policy to the rollout's, over the whole rollout.
double kl_to_rollout(ActorCritic& net, const Rollout& r) {
  MatrixXd obs(4, Eigen::Index(r.size()));
  for (size_t i = 0; i < r.size(); ++i) obs.col(Eigen::Index(i)) = r.obs[i];
  MatrixXd logits;
  Eigen::RowVectorXd values;
  net.forward(obs, &logits, &values);
  double kl = 0;
  for (size_t i = 0; i < r.size(); ++i) {
    double lr = net.dist().log_prob(logits.col(Eigen::Index(i)), r.action[i]) - r.log_prob[i];
    kl += (std::exp(lr) - 1 - lr) / double(r.size());
  }
  return kl;
}

}  // namespace

TEST(PpoTrustRegion, TargetKlStopsTheUpdateNearTheRolloutsPolicy) {
  PpoConfig cfg;
  cfg.learning_rate = 3e-3;  // deliberately large: without the stop the update runs away
  cfg.epochs = 10;
  cfg.entropy_coef = 0;
  ActorCritic free_net(six_heads(), 3), stopped_net(six_heads(), 3);
  Rollout r = six_head_rollout(free_net, 1200, 4);
  Adam a1, a2;
  UpdateStats free_st = ppo_update(free_net, a1, r, cfg, 5);
  cfg.target_kl = 0.015;
  UpdateStats st = ppo_update(stopped_net, a2, r, cfg, 5);
  const double kl_free = kl_to_rollout(free_net, r), kl = kl_to_rollout(stopped_net, r);
  std::printf("after one update: KL %.4f without the stop (%d epochs), %.4f with target 0.015 (%d epochs, %d steps); "
              "clip fraction %.2f vs %.2f\n",
              kl_free, free_st.epochs_run, kl, st.epochs_run, st.minibatches, free_st.loss_mean.clip_fraction,
              st.loss_mean.clip_fraction);
  EXPECT_FALSE(free_st.stopped_early);
  EXPECT_EQ(free_st.epochs_run, 10);
  EXPECT_GT(kl_free, 3 * cfg.target_kl);  // the failure the stop prevents
  EXPECT_GT(free_st.loss_mean.clip_fraction, 0.3);
  EXPECT_TRUE(st.stopped_early);
  EXPECT_LT(st.epochs_run, 10);
  EXPECT_LT(kl, 2 * cfg.target_kl);  // one minibatch step past 1.5 target at most
  EXPECT_LE(st.loss_mean.approx_kl, 1.5 * cfg.target_kl);  // every step taken was within the bound
}

TEST(PpoTrustRegion, WithoutNewKeysTheUpdateIsTheOldOne) {
  // target_kl 0 and a constant rate: every epoch runs at the configured rate.
  PpoConfig cfg;
  ActorCritic net(six_heads(), 8);
  Rollout r = six_head_rollout(net, 300, 9);
  Adam adam;
  UpdateStats st = ppo_update(net, adam, r, cfg, 1, 0.7);
  EXPECT_EQ(st.epochs_run, cfg.epochs);
  EXPECT_EQ(st.learning_rate, cfg.learning_rate);
  EXPECT_EQ(st.minibatches, cfg.epochs * 5);  // 300 / 64 -> 4 full minibatches + one of 44
}

TEST(PpoTrustRegion, LinearScheduleFromStartToFinal) {
  PpoConfig cfg;
  cfg.learning_rate = 1e-3;
  cfg.learning_rate_final = 1e-4;
  EXPECT_DOUBLE_EQ(learning_rate_at(cfg, 0), 1e-3);
  EXPECT_DOUBLE_EQ(learning_rate_at(cfg, 0.5), 5.5e-4);
  EXPECT_DOUBLE_EQ(learning_rate_at(cfg, 1), 1e-4);
  EXPECT_DOUBLE_EQ(learning_rate_at(cfg, 3), 1e-4);  // past the planned steps (a resumed, longer run)
}

TEST(PpoPieces, AMinibatchsGradientUsesNormalisedAdvantages) {
  ActorCritic net(six_heads(), 12);
  Rollout r = six_head_rollout(net, 80, 13);
  std::vector<double> adv, ret;
  gae(r, 0.99, 0.95, &adv, &ret);
  std::vector<int> idx;
  for (int i = 3; i < 67; ++i) idx.push_back(i);
  PpoConfig cfg;
  cfg.entropy_coef = 0.01;
  minibatch_gradient(net, r, adv, ret, idx, cfg);
  std::vector<double> got;
  for (const ParamRef& p : net.params()) got.insert(got.end(), p.grad, p.grad + p.size);
  // By hand: the same samples, advantages shifted to mean 0 and scaled to sample sd 1.
  const int b = int(idx.size());
  MatrixXd obs(4, b);
  std::vector<std::vector<int>> act;
  VectorXd olp(b), a(b), rt(b);
  double mean = 0;
  for (int j = 0; j < b; ++j) mean += adv[size_t(idx[size_t(j)])] / b;
  double var = 0;
  for (int j = 0; j < b; ++j) var += std::pow(adv[size_t(idx[size_t(j)])] - mean, 2) / (b - 1);
  for (int j = 0; j < b; ++j) {
    const size_t k = size_t(idx[size_t(j)]);
    obs.col(j) = r.obs[k];
    act.push_back(r.action[k]);
    olp[j] = r.log_prob[k];
    a[j] = (adv[k] - mean) / (std::sqrt(var) + 1e-8);
    rt[j] = ret[k];
  }
  EXPECT_NEAR(a.mean(), 0, 1e-12);
  net.zero_grad();
  ppo_loss(net, obs, act, olp, a, rt, cfg, true);
  std::vector<double> want;
  for (const ParamRef& p : net.params()) want.insert(want.end(), p.grad, p.grad + p.size);
  ASSERT_EQ(got.size(), want.size());
  double worst = 0;
  for (size_t i = 0; i < got.size(); ++i) worst = std::max(worst, std::abs(got[i] - want[i]));
  EXPECT_LT(worst, 1e-12);
  // And raw advantages would have given another gradient: the normalisation matters here.
  VectorXd raw(b);
  for (int j = 0; j < b; ++j) raw[j] = adv[size_t(idx[size_t(j)])];
  net.zero_grad();
  ppo_loss(net, obs, act, olp, raw, rt, cfg, true);
  double diff = 0;
  size_t i = 0;
  for (const ParamRef& p : net.params())
    for (Eigen::Index k = 0; k < p.size; ++k, ++i) diff = std::max(diff, std::abs(p.grad[k] - want[i]));
  EXPECT_GT(diff, 1e-6);
}

TEST(PpoPieces, RatioAboveOnePlusClipWithPositiveAdvantageIsFlat) {
  ActorCritic net({4, {8, 8, 8, 8}, {8, 8, 8, 8}, {3, 3}}, 21);
  MatrixXd obs(4, 2);
  obs << 0.1, -0.3, 0.5, 0.2, -0.4, 0.9, 0.3, -0.1;
  MatrixXd logits;
  Eigen::RowVectorXd values;
  net.forward(obs, &logits, &values);
  std::vector<std::vector<int>> act{{0, 2}, {1, 1}};
  VectorXd olp(2), adv(2), ret = VectorXd::Zero(2);
  PpoConfig cfg;
  cfg.entropy_coef = 0;
  cfg.value_coef = 0;
  for (int i = 0; i < 2; ++i) olp[i] = net.dist().log_prob(logits.col(i), act[size_t(i)]) - std::log(1.5);  // ratio 1.5
  // A > 0, ratio > 1 + clip: the clipped term (1.2 A) is the min, its gradient zero.
  adv << 2.0, 0.5;
  net.zero_grad();
  LossTerms L = ppo_loss(net, obs, act, olp, adv, ret, cfg, true);
  EXPECT_NEAR(L.policy, -(1 + cfg.clip) * adv.mean(), 1e-12);
  EXPECT_NEAR(L.clip_fraction, 1.0, 1e-12);
  double g = 0;
  for (const ParamRef& p : net.params())
    for (Eigen::Index k = 0; k < p.size; ++k) g = std::max(g, std::abs(p.grad[k]));
  EXPECT_EQ(g, 0.0);
  // A < 0 at the same ratio: the unclipped term is the min, the gradient flows.
  adv << -2.0, -0.5;
  net.zero_grad();
  L = ppo_loss(net, obs, act, olp, adv, ret, cfg, true);
  EXPECT_NEAR(L.policy, -1.5 * adv.mean(), 1e-9);
  g = 0;
  for (const ParamRef& p : net.params())
    for (Eigen::Index k = 0; k < p.size; ++k) g = std::max(g, std::abs(p.grad[k]));
  EXPECT_GT(g, 1e-6);
}

TEST(PpoPieces, AdamsFirstStepIsLrTimesTheSignOfTheGradient) {
  VectorXd w(4), g(4);
  w << 1, -2, 3, 0.5;
  g << 0.3, -7, 1e-3, -0.02;
  std::vector<ParamRef> p{{w.data(), g.data(), 4}};
  const VectorXd w0 = w;
  Adam adam;
  adam.step(p, 0.01);
  for (int i = 0; i < 4; ++i) {
    // m/(sqrt(v)+eps) after bias correction = g/(|g|+eps): lr sign(g) up to eps/|g|.
    const double expect = -0.01 * g[i] / (std::abs(g[i]) + adam.eps);
    EXPECT_NEAR(w[i] - w0[i], expect, 1e-12) << i;
    EXPECT_NEAR(w[i] - w0[i], -0.01 * (g[i] > 0 ? 1 : -1), 0.01 * adam.eps / std::abs(g[i]) + 1e-12) << i;
  }
}
