// stiffness_step_bins: the K in force moves at most that many bins per axis and decision toward
// the drawn bins; the drawn action itself (what PPO's log-probability is of) is unchanged, and
// a config without the key acts as before (its canonical text and hash unchanged).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "env/trainer.h"
#include "policy/policy.h"
#include "policy/train_config.h"
#include "env/workspace.h"
#include "trajectory/grasp_table.h"
#include "trajectory/plan.h"

namespace davil {
namespace {

int index_of(const std::vector<double>& v, double k) {
  for (size_t i = 0; i < v.size(); ++i)
    if (v[i] == k) return int(i);
  return -1;
}

// A policy with a flat head (each bin about as likely), so draws land far from the K in force.
Policy flat_policy(int step_bins) {
  TrainConfig cfg = TrainConfig::load(default_train_config_path());
  cfg.init_bin_spread = 0;
  cfg.stiffness_step_bins = step_bins;
  rl::PolicyFile f = new_policy_file(cfg, 11);
  f.kind = "policy";
  return Policy(f);
}

TEST(StiffnessSteps, TheKInForceMovesAtMostTheLimitTowardTheDrawnBin) {
  const Policy free = flat_policy(0), limited = flat_policy(1);
  ASSERT_EQ(limited.step_bins(), 1);
  const Task task = make_task("crate", 1.0, 4);
  std::array<Pose, 2> tools;
  tools[0].p << 0.3, 0.45, 0.49;
  tools[1].p << 0.3, -0.45, 0.49;
  tools[0].q = tools[1].q = Eigen::Quaterniond(0, 1, 0, 0);
  const Plan plan = make_plan(task, GraspTable::load(GraspTable::default_path()), tools);
  ArmStateView s;
  s.tick = 0;
  std::mt19937_64 ra(5), rb(5);
  Vector6d k_lim = limited.initial_k();
  int far = 0, moved = 0;
  for (int d = 0; d < 400; ++d) {
    Eigen::VectorXd obs;
    const PolicyDecision a = free.decide(s, plan, k_lim, d, ra, false, &obs);
    const PolicyDecision b = limited.decide(s, plan, k_lim, d, rb, false, &obs);
    ASSERT_EQ(a.bins, b.bins);  // the same draw: the limit acts on the K, not on the action
    for (int ax = 0; ax < 6; ++ax) {
      const auto& v = limited.file().bin_values[ax];
      const int from = index_of(v, k_lim[ax]), drawn = b.bins[ax], to = index_of(v, b.k[ax]);
      ASSERT_GE(from, 0);
      ASSERT_GE(to, 0);
      EXPECT_EQ(a.k[ax], v[drawn]);  // without the limit, K is the drawn bin
      EXPECT_LE(std::abs(to - from), 1);
      EXPECT_EQ(to, drawn < from ? from - 1 : drawn > from ? from + 1 : from);  // toward the drawn bin
      far += std::abs(drawn - from) > 1;
      moved += to != from;
    }
    k_lim = b.k;
  }
  EXPECT_GT(far, 1000);  // the limit was exercised, not vacuous
  EXPECT_GT(moved, 1000);
}

TEST(StiffnessSteps, AConfigWithoutTheKeyIsUnchanged) {
  // v3's config, written before the key existed (policies/ppo.conf now sets it to 1).
  std::string v3 = default_train_config_path();
  v3.replace(v3.rfind("ppo.conf"), 8, "ppo_v3.conf");
  const TrainConfig base = TrainConfig::load(v3);
  EXPECT_EQ(base.stiffness_step_bins, 0);
  EXPECT_EQ(TrainConfig::load(default_train_config_path()).stiffness_step_bins, 1);
  EXPECT_EQ(base.canonical().find("stiffness_step_bins"), std::string::npos);
  TrainConfig c = base;
  c.stiffness_step_bins = 1;
  const TrainConfig back = TrainConfig::parse(c.canonical(), "cfg");
  EXPECT_EQ(back.stiffness_step_bins, 1);
  EXPECT_NE(c.canonical(), base.canonical());
  EXPECT_THROW(TrainConfig::parse(base.canonical() + "stiffness_step_bins = 1.5\n", "cfg"), std::runtime_error);
  EXPECT_THROW(TrainConfig::parse(base.canonical() + "stiffness_step_bins = -1\n", "cfg"), std::runtime_error);
}

}  // namespace
}  // namespace davil
