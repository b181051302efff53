// The learning library: every layer's and the PPO loss's gradients against central finite
// differences, GAE against a hand computation, the normaliser against batch statistics, PPO
// solving tasks whose answers are known (a contextual bandit; picking the stiffness bin that
// tracks best in a 1-D spring-damper) from three seeds, and the weights file: save -> load ->
// identical actions, and damaged or foreign files refused with the problem named.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "rl/actor_critic.h"
#include "rl/adam.h"
#include "policy/policy_file.h"
#include "rl/ppo.h"
#include "rl/running_norm.h"

using namespace davil::rl;

namespace {

MatrixXd random_matrix(int r, int c, std::mt19937_64& rng) {
  MatrixXd m(r, c);
  for (int j = 0; j < c; ++j)
    for (int i = 0; i < r; ++i) m(i, j) = normal(rng);
  return m;
}

// Checks the analytic gradient of loss() w.r.t. every entry of each block against central
// differences; returns the worst relative error.
double worst_fd_error(const std::vector<ParamRef>& params, const std::function<double()>& loss, double h = 1e-6) {
  double worst = 0;
  for (const ParamRef& p : params)
    for (Eigen::Index i = 0; i < p.size; ++i) {
      double keep = p.value[i];
      p.value[i] = keep + h;
      double lp = loss();
      p.value[i] = keep - h;
      double lm = loss();
      p.value[i] = keep;
      double fd = (lp - lm) / (2 * h);
      worst = std::max(worst, std::abs(fd - p.grad[i]) / std::max(1e-6, std::abs(fd) + std::abs(p.grad[i])));
    }
  return worst;
}

}  // namespace

TEST(Layers, LinearAndTanhGradientsMatchFiniteDifferences) {
  std::mt19937_64 rng(3);
  Mlp mlp({5, 7, 6, 3}, false);
  mlp.init(rng, std::sqrt(2.0), 1.0);
  MatrixXd x = random_matrix(5, 4, rng), w = random_matrix(3, 4, rng);
  auto loss = [&] { return (mlp.forward(x).array() * w.array()).sum(); };
  mlp.zero_grad();
  loss();
  MatrixXd dx = mlp.backward(w);
  std::vector<ParamRef> p;
  mlp.params(&p);
  EXPECT_LT(worst_fd_error(p, loss), 1e-6);
  // The input gradient too.
  for (int i = 0; i < 5; ++i) {
    double keep = x(i, 1);
    x(i, 1) = keep + 1e-6;
    double lp = loss();
    x(i, 1) = keep - 1e-6;
    double lm = loss();
    x(i, 1) = keep;
    EXPECT_NEAR(dx(i, 1), (lp - lm) / 2e-6, 1e-6);
  }
  // An activated last layer (the extractor) as well.
  Mlp ext({4, 6, 6}, true);
  ext.init(rng, std::sqrt(2.0), std::sqrt(2.0));
  MatrixXd x2 = random_matrix(4, 3, rng), w2 = random_matrix(6, 3, rng);
  auto loss2 = [&] { return (ext.forward(x2).array() * w2.array()).sum(); };
  ext.zero_grad();
  loss2();
  ext.backward(w2);
  std::vector<ParamRef> p2;
  ext.params(&p2);
  EXPECT_LT(worst_fd_error(p2, loss2), 1e-6);
}

TEST(Layers, InferEqualsBatchForward) {
  std::mt19937_64 rng(4);
  Mlp mlp({6, 8, 8, 5}, false);
  mlp.init(rng, std::sqrt(2.0), 0.5);
  MatrixXd x = random_matrix(6, 3, rng);
  MatrixXd y = mlp.forward(x);
  for (int c = 0; c < 3; ++c) {
    VectorXd yi;
    mlp.infer(x.col(c), &yi);
    EXPECT_LT((yi - y.col(c)).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(Layers, OrthogonalInitIsOrthogonal) {
  std::mt19937_64 rng(5);
  MatrixXd w = orthogonal(8, 5, 2.0, rng);
  EXPECT_LT((w.transpose() * w - 4 * MatrixXd::Identity(5, 5)).norm(), 1e-12);
  MatrixXd v = orthogonal(3, 7, 1.0, rng);
  EXPECT_LT((v * v.transpose() - MatrixXd::Identity(3, 3)).norm(), 1e-12);
}

TEST(MultiCategorical, LogProbEntropyAndGradients) {
  MultiCategorical d({3, 4});
  std::mt19937_64 rng(6);
  VectorXd z(7);
  for (int i = 0; i < 7; ++i) z[i] = normal(rng);
  std::vector<int> a{2, 1};
  // log p against a direct softmax.
  auto lsm = [](VectorXd s, int k) { return s[k] - std::log(s.array().exp().sum()); };
  EXPECT_NEAR(d.log_prob(z, a), lsm(z.head(3), 2) + lsm(z.tail(4), 1), 1e-12);
  // Uniform logits: entropy ln 3 + ln 4.
  EXPECT_NEAR(d.entropy(VectorXd::Zero(7)), std::log(3.0) + std::log(4.0), 1e-12);
  VectorXd g = VectorXd::Zero(7);
  d.grad(z, a, 0.7, -0.3, g);
  for (int i = 0; i < 7; ++i) {
    VectorXd zp = z, zm = z;
    zp[i] += 1e-6;
    zm[i] -= 1e-6;
    double fd = (0.7 * d.log_prob(zp, a) - 0.3 * d.entropy(zp) - 0.7 * d.log_prob(zm, a) + 0.3 * d.entropy(zm)) / 2e-6;
    EXPECT_NEAR(g[i], fd, 1e-7);
  }
  // Greedy picks the largest logit of each axis; sampling follows the probabilities.
  std::vector<int> pick;
  VectorXd z2(7);
  z2 << 0, 3, 0, 0, 0, 0, 5;
  d.sample(z2, rng, true, &pick);
  EXPECT_EQ(pick, (std::vector<int>{1, 3}));
  int hits = 0;
  for (int i = 0; i < 4000; ++i) {
    d.sample(z2, rng, false, &pick);
    hits += pick[0] == 1;
  }
  double p1 = std::exp(3.0) / (2 + std::exp(3.0));
  EXPECT_NEAR(hits / 4000.0, p1, 0.03);
}

TEST(Ppo, LossGradientMatchesFiniteDifferences) {
  NetShape shape{5, {6, 6, 6, 6}, {5, 5, 5, 5}, {3, 4, 2}};
  ActorCritic net(shape, 11);
  std::mt19937_64 rng(12);
  const int B = 6;
  MatrixXd obs = random_matrix(5, B, rng);
  std::vector<std::vector<int>> act;
  VectorXd olp(B), adv(B), ret(B);
  MatrixXd logits;
  Eigen::RowVectorXd values;
  net.forward(obs, &logits, &values);
  for (int i = 0; i < B; ++i) {
    act.push_back({int(rng() % 3), int(rng() % 4), int(rng() % 2)});
    // Old log-probs near the current ones, some far enough that the clip binds.
    olp[i] = net.dist().log_prob(logits.col(i), act[i]) + (i % 3 == 0 ? 0.5 : 0.05 * normal(rng));
    adv[i] = normal(rng);
    ret[i] = normal(rng);
  }
  PpoConfig cfg;
  cfg.entropy_coef = 0.05;
  net.zero_grad();
  LossTerms L = ppo_loss(net, obs, act, olp, adv, ret, cfg, true);
  EXPECT_GT(L.clip_fraction, 0.0);  // the clipped branch is exercised
  auto loss = [&] { return ppo_loss(net, obs, act, olp, adv, ret, cfg, false).total; };
  EXPECT_LT(worst_fd_error(net.params(), loss), 1e-5);
}

TEST(Ppo, GaeMatchesHandComputation) {
  Rollout r;
  r.reward = {1, 2, 3, 4, 5};
  r.value = {0.5, 0.4, 0.3, 0.2, 0.1};
  r.last = {false, false, true, false, true};
  r.obs.resize(5);
  r.action.resize(5);
  r.log_prob.assign(5, 0);
  std::vector<double> adv, ret;
  const double g = 0.9, l = 0.8;
  gae(r, g, l, &adv, &ret);
  // Episode 1: steps 0..2; episode 2: steps 3..4, each terminal at its end.
  double d2 = 3 - 0.3, d1 = 2 + g * 0.3 - 0.4, d0 = 1 + g * 0.4 - 0.5;
  double a2 = d2, a1 = d1 + g * l * a2, a0 = d0 + g * l * a1;
  double d4 = 5 - 0.1, d3 = 4 + g * 0.1 - 0.2;
  double a4 = d4, a3 = d3 + g * l * a4;
  std::vector<double> want{a0, a1, a2, a3, a4};
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(adv[i], want[i], 1e-12) << i;
    EXPECT_NEAR(ret[i], want[i] + r.value[i], 1e-12) << i;
  }
}

TEST(RunningNormTest, MatchesBatchStatistics) {
  std::mt19937_64 rng(13);
  MatrixXd all = random_matrix(3, 300, rng);
  all.row(0) = all.row(0).array() * 5 + 2;
  RunningNorm n(3);
  n.update(all.leftCols(100));
  n.update(all.middleCols(100, 150));
  n.update(all.rightCols(50));
  VectorXd mean = all.rowwise().mean();
  VectorXd var = (all.colwise() - mean).array().square().rowwise().mean();
  EXPECT_LT((n.mean - mean).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((n.var - var).cwiseAbs().maxCoeff(), 1e-4);
  VectorXd out;
  VectorXd far = VectorXd::Constant(3, 1e6);
  n.normalize(far, &out);
  EXPECT_EQ(out.maxCoeff(), n.clip);
}

TEST(AdamTest, ClipsTheGlobalNormAndMinimisesAQuadratic) {
  VectorXd w(2), g(2);
  w << 3, -2;
  std::vector<ParamRef> p{{w.data(), g.data(), 2}};
  g << 30, 40;
  EXPECT_NEAR(Adam::clip_grad_norm(p, 0.5), 50, 1e-12);
  EXPECT_NEAR(g.norm(), 0.5, 1e-6);
  Adam adam;
  for (int i = 0; i < 3000; ++i) {
    g = 2 * (w - VectorXd::Constant(2, 1.0));
    adam.step(p, 0.01);
  }
  EXPECT_LT((w - VectorXd::Constant(2, 1.0)).norm(), 1e-3);
}

namespace {

// A contextual bandit: 4 contexts (one-hot), 2 action axes of 5 bins; reward 1 per axis whose
// bin is the context's answer. One-step episodes.
double train_bandit(uint64_t seed) {
  const int answers[4][2] = {{0, 4}, {3, 1}, {2, 2}, {4, 0}};
  NetShape shape{4, {32, 32, 32, 32}, {32, 32, 32, 32}, {5, 5}};
  ActorCritic net(shape, seed);
  Adam adam;
  PpoConfig cfg;
  cfg.learning_rate = 1e-3;
  cfg.epochs = 4;
  cfg.entropy_coef = 0.0;
  std::mt19937_64 rng(seed + 100);
  for (int update = 0; update < 60; ++update) {
    Rollout r;
    for (int i = 0; i < 256; ++i) {
      int c = int(rng() % 4);
      VectorXd obs = VectorXd::Zero(4);
      obs[c] = 1;
      Decision d = net.act(obs, rng, false);
      r.obs.push_back(obs);
      r.action.push_back(d.action);
      r.log_prob.push_back(d.log_prob);
      r.value.push_back(d.value);
      r.reward.push_back((d.action[0] == answers[c][0]) + (d.action[1] == answers[c][1]));
      r.last.push_back(true);
    }
    ppo_update(net, adam, r, cfg, seed * 1000 + update);
  }
  int right = 0;
  for (int c = 0; c < 4; ++c) {
    VectorXd obs = VectorXd::Zero(4);
    obs[c] = 1;
    Decision d = net.act(obs, rng, true);
    right += (d.action[0] == answers[c][0]) + (d.action[1] == answers[c][1]);
  }
  return right / 8.0;
}

// 1-D tracking: a unit mass on a spring-damper of stiffness k (one of the bins) toward a
// reference that steps every 10 ticks, integrated with semi-implicit Euler at dt = 0.05 s.
// Stiffer tracks better until k dt^2 gets near the integrator's stability limit, so the best
// bin is inside the table: found by brute force, then PPO must pick it.
const std::vector<double> kBins1d{10, 40, 160, 400, 700, 1100};
double spring_step(double* x, double* v, double r, double k) {
  const double dt = 0.05, d = 2 * std::sqrt(k);
  *v += dt * (k * (r - *x) - d * *v);
  *x += dt * *v;
  return std::abs(r - *x);
}
double reference(int t) { return (t / 10) % 2 ? 1.0 : -1.0; }
double fixed_bin_error(int bin) {
  double x = 0, v = 0, e = 0;
  for (int t = 0; t < 40; ++t) e += std::min(10.0, spring_step(&x, &v, reference(t), kBins1d[bin]));
  return e / 40;
}
VectorXd spring_obs(double x, double v, int t) {
  VectorXd o(4);
  o << x, v, reference(t), t / 40.0;
  return o;
}

int train_spring(uint64_t seed) {
  NetShape shape{4, {32, 32, 32, 32}, {32, 32, 32, 32}, {int(kBins1d.size())}};
  ActorCritic net(shape, seed);
  Adam adam;
  PpoConfig cfg;
  cfg.learning_rate = 1e-3;
  cfg.epochs = 4;
  std::mt19937_64 rng(seed + 7);
  for (int update = 0; update < 40; ++update) {
    Rollout r;
    for (int ep = 0; ep < 8; ++ep) {
      double x = 0, v = 0;
      for (int t = 0; t < 40; ++t) {
        VectorXd o = spring_obs(x, v, t);
        Decision d = net.act(o, rng, false);
        double e = std::min(10.0, spring_step(&x, &v, reference(t), kBins1d[d.action[0]]));
        r.obs.push_back(o);
        r.action.push_back(d.action);
        r.log_prob.push_back(d.log_prob);
        r.value.push_back(d.value);
        r.reward.push_back(-e);
        r.last.push_back(t == 39);
      }
    }
    ppo_update(net, adam, r, cfg, seed * 7919 + update);
  }
  // The bin the greedy policy uses most over an episode.
  std::vector<int> count(kBins1d.size(), 0);
  double x = 0, v = 0;
  for (int t = 0; t < 40; ++t) {
    Decision d = net.act(spring_obs(x, v, t), rng, true);
    ++count[size_t(d.action[0])];
    spring_step(&x, &v, reference(t), kBins1d[d.action[0]]);
  }
  return int(std::max_element(count.begin(), count.end()) - count.begin());
}

}  // namespace

TEST(PpoSolves, ContextualBanditFromThreeSeeds) {
  for (uint64_t seed : {1, 2, 3}) EXPECT_EQ(train_bandit(seed), 1.0) << "seed " << seed;
}

TEST(PpoSolves, PickTheBinThatTracksFromThreeSeeds) {
  int best = 0;
  for (int b = 1; b < int(kBins1d.size()); ++b)
    if (fixed_bin_error(b) < fixed_bin_error(best)) best = b;
  // The answer is inside the table: neither the softest nor the stiffest bin.
  ASSERT_GT(best, 0);
  ASSERT_LT(best, int(kBins1d.size()) - 1);
  for (uint64_t seed : {1, 2, 3}) EXPECT_EQ(train_spring(seed), best) << "seed " << seed;
}

TEST(Ppo, SameSeedSameUpdate) {
  auto run = [] {
    NetShape shape{3, {8, 8, 8, 8}, {8, 8, 8, 8}, {4}};
    ActorCritic net(shape, 9);
    Adam adam;
    std::mt19937_64 rng(10);
    Rollout r;
    for (int i = 0; i < 100; ++i) {
      VectorXd o(3);
      for (int k = 0; k < 3; ++k) o[k] = normal(rng);
      Decision d = net.act(o, rng, false);
      r.obs.push_back(o);
      r.action.push_back(d.action);
      r.log_prob.push_back(d.log_prob);
      r.value.push_back(d.value);
      r.reward.push_back(d.action[0] == 2);
      r.last.push_back(i % 10 == 9);
    }
    ppo_update(net, adam, r, PpoConfig(), 77);
    std::vector<double> all;
    for (const ParamRef& p : net.params()) all.insert(all.end(), p.value, p.value + p.size);
    return all;
  };
  EXPECT_EQ(run(), run());
}

namespace {
PolicyFile sample_file() {
  PolicyFile f;
  f.shape = {5, {6, 6, 6, 6}, {4, 4, 4, 4}, {3, 2}};
  f.bin_values = {{100, 200, 300}, {20, 40}};
  f.rate_hz = 20;
  f.config_text = "a = 1\nb = 2\n";
  f.norm = RunningNorm(5);
  f.norm.mean << 1, 2, 3, 4, 5;
  f.norm.count = 42;
  f.net = ActorCritic(f.shape, 21);
  f.meta["command"] = "train --seed 1";
  return f;
}
std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
void spit(const std::string& p, const std::string& s) { std::ofstream(p, std::ios::binary | std::ios::trunc) << s; }
}  // namespace

TEST(PolicyFileTest, SaveLoadGivesIdenticalActions) {
  PolicyFile f = sample_file();
  const std::string path = testing::TempDir() + "policy_roundtrip.bin";
  save_policy_file(path, f);
  PolicyFile g = load_policy_file(path);
  EXPECT_EQ(g.config_text, f.config_text);
  EXPECT_EQ(g.meta.at("command"), "train --seed 1");
  EXPECT_EQ(g.norm.count, 42);
  EXPECT_EQ(g.bin_values, f.bin_values);
  std::mt19937_64 r1(5), r2(5), rng(6);
  for (int i = 0; i < 50; ++i) {
    VectorXd o(5);
    for (int k = 0; k < 5; ++k) o[k] = normal(rng);
    Decision a = f.net.act(o, r1, false), b = g.net.act(o, r2, false);
    EXPECT_EQ(a.action, b.action);
    EXPECT_EQ(a.log_prob, b.log_prob);
    EXPECT_EQ(a.value, b.value);
  }
  // A checkpoint carries the optimiser too.
  f.kind = "checkpoint";
  f.adam.m = VectorXd::Constant(f.net.num_params(), 0.25);
  f.adam.v = VectorXd::Constant(f.net.num_params(), 0.5);
  f.adam.t = 17;
  save_policy_file(path, f);
  PolicyFile c = load_policy_file(path);
  EXPECT_EQ(c.adam.t, 17);
  EXPECT_EQ(c.adam.m, f.adam.m);
  EXPECT_EQ(c.adam.v, f.adam.v);
}

TEST(PolicyFileTest, DamagedAndForeignFilesAreRefusedNamingTheProblem) {
  PolicyFile f = sample_file();
  const std::string path = testing::TempDir() + "policy_bad.bin";
  save_policy_file(path, f);
  const std::string good = slurp(path);
  auto refused = [&](const std::string& content, const std::string& why) {
    spit(path, content);
    try {
      load_policy_file(path);
      ADD_FAILURE() << "accepted a file that should fail with: " << why;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  };
  refused(good.substr(0, good.size() - 100), "truncated");
  refused(good.substr(0, 40), "truncated header");
  std::string flipped = good;
  flipped[flipped.size() - 50] ^= 0x10;
  refused(flipped, "checksum mismatch");
  refused("PK\x03\x04 a zip file", "not a DA-VIL policy file");
  refused(good + "x", "unexpected bytes");
  std::string other_config = good;
  other_config.replace(other_config.find("a = 1"), 5, "a = 7");
  refused(other_config, "config_hash");
  try {
    load_policy_file(testing::TempDir() + "no_such_policy.bin");
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}
