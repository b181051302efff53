// The learning environment: the observation's layout, the reward's terms, the learned policy
// as a stiffness source, the weights file checked against this build, the training config,
// and the trainer - the same run for any number of threads, and a run resumed from its
// checkpoint identical to one that never stopped.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

#include "robot/stiffness_bins.h"
#include "policy/stiffness_source.h"
#include "policy/observation.h"
#include "env/policy_stiffness.h"
#include "env/reward.h"
#include "env/trainer.h"
#include "env/workspace.h"

namespace davil {
namespace {

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Observation, LayoutAsThePaper) {
  Task task = make_task("chair", 2.5, 3);
  GraspTable grasps = GraspTable::load(GraspTable::default_path());
  std::array<Pose, 2> start{Pose{{0.4, 0.3, 0.5}, Eigen::Quaterniond::Identity()}, Pose{{0.4, -0.3, 0.5}, Eigen::Quaterniond::Identity()}};
  Plan plan = make_plan(task, grasps, start, PlanTiming());
  ArmStateView s;
  s.tick = 4000;
  PlanSample ref;
  plan.sample(4.0, &ref);
  s.tool = {ref.ee[0].pose, ref.ee[1].pose};
  s.tool[1].p.x() += 0.01;  // the right hand 1 cm behind its reference in x
  for (int i = 0; i < 14; ++i) s.q[i] = 0.1 * i;
  s.wrench[0] << 1, 2, 3, 4, 5, 6;
  s.wrench[1] << -1, -2, -3, -4, -5, -6;
  s.object = Pose{{0.5, 0.1, 0.3}, Eigen::Quaterniond(-0.5, 0.5, 0.5, 0.5)};
  Vector6d k;
  k << 100, 200, 400, 20, 40, 80;
  Eigen::VectorXd o;
  build_observation(s, plan, 0.001, k, 80, &o);
  ASSERT_EQ(o.size(), kObsDim);
  ASSERT_EQ(kObsDim, 69);
  EXPECT_LT(o.segment(0, 3).norm(), 1e-12);                  // left: on its reference
  EXPECT_NEAR(o[3], 1.0, 1e-12);                             // identity orientation error
  EXPECT_NEAR(o[7], -0.01, 1e-12);                           // right: p_ref - p
  EXPECT_NEAR(o[14], 0.5, 0);
  EXPECT_GT(o[17], 0);                                       // quaternion with w >= 0
  EXPECT_NEAR(o[17], 0.5, 1e-12);
  EXPECT_NEAR(o[18], -0.5, 1e-12);
  for (int i = 0; i < 14; ++i) EXPECT_EQ(o[21 + i], 0.1 * i);
  EXPECT_EQ(o[35], 1);
  EXPECT_EQ(o[46], -6);
  EXPECT_NEAR(o[47], std::log(100.0), 1e-12);
  EXPECT_NEAR(o[52], std::log(80.0), 1e-12);
  double emb[8];
  sinusoidal_embedding(80, emb);
  EXPECT_NEAR(emb[0], std::sin(80.0), 1e-12);
  EXPECT_NEAR(emb[3], std::cos(8.0), 1e-12);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(o[53 + i], emb[i]);
  sinusoidal_embedding(2.5, emb);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(o[61 + i], emb[i]);
  // "Ours + goal": the same 69, then the goal relative to the object.
  Eigen::VectorXd g;
  build_observation(s, plan, 0.001, k, 80, &g, true);
  ASSERT_EQ(g.size(), kObsDim + kGoalObsDim);
  EXPECT_EQ(g.head(kObsDim), o);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(g[69 + i], task.goal.p[i] - s.object.p[i], 1e-12);
  Eigen::Quaterniond turn = s.object.q.conjugate() * task.goal.q;
  if (turn.w() < 0) turn.coeffs() = -turn.coeffs();
  EXPECT_NEAR(g[72], turn.w(), 1e-12);
  EXPECT_NEAR(g[75], turn.z(), 1e-12);
  EXPECT_GE(g[72], 0);
}

TEST(Observation, AGoalPolicyObservesTheGoalAndAFileWhoseSizeDisagreesWithItsConfigIsRefused) {
  TrainConfig cfg = TrainConfig::load(default_train_config_path());
  cfg.observe_goal = 1;
  rl::PolicyFile f = new_policy_file(cfg, 1);
  EXPECT_EQ(f.shape.obs_dim, kObsDim + kGoalObsDim);
  EXPECT_NE(f.config_text.find("observe_goal = 1"), std::string::npos);
  Policy::check_matches_build(f, "goal.bin");
  const Policy p(f);
  EXPECT_TRUE(p.observes_goal());
  Task task = make_task("chair", 1, 3);
  GraspTable grasps = GraspTable::load(GraspTable::default_path());
  std::array<Pose, 2> start{Pose{{0.4, 0.3, 0.5}, Eigen::Quaterniond::Identity()}, Pose{{0.4, -0.3, 0.5}, Eigen::Quaterniond::Identity()}};
  Plan plan = make_plan(task, grasps, start, PlanTiming());
  ArmStateView s;
  s.object = task.start;
  std::mt19937_64 rng(1);
  Eigen::VectorXd raw;
  p.decide(s, plan, p.initial_k(), 0, rng, true, &raw);
  EXPECT_EQ(raw.size(), kObsDim + kGoalObsDim);
  // The paper's observation size under a config that asks for the goal, and the reverse.
  rl::PolicyFile wrong = new_policy_file(TrainConfig::load(default_train_config_path()), 1);
  wrong.config_text = f.config_text;
  try {
    Policy::check_matches_build(wrong, "wrong.bin");
    ADD_FAILURE() << "a 69-value file whose config observes the goal was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("observation size 69, this build's is 76 (with the goal)"), std::string::npos) << e.what();
  }
  f.config_text = TrainConfig::load(default_train_config_path()).canonical();  // 76 values, the paper's config
  EXPECT_THROW(Policy::check_matches_build(f, "wrong.bin"), std::runtime_error);
}

// Metrics of `n` ticks in the pick stage with the object `err` metres off its reference.
void add_ticks(EpisodeMetrics* m, int n, double err, int qp_status) {
  PlanSample ref;
  ref.stage = kPick;
  Pose obj;
  obj.p.x() = err;
  ControlOutput out;
  out.qp_status = qp_status;
  for (int i = 0; i < n; ++i) m->add(ref, obj, 20.0, out);
}

TEST(Reward, TermsAsConfigured) {
  RewardConfig cfg;
  cfg.w_internal = 1;
  RewardTracker r(cfg, 50);
  Pose goal;
  goal.p.x() = 1.0;
  r.reset(goal);
  EpisodeMetrics m;
  Pose obj;
  EXPECT_EQ(r.stretch(m, obj).total(), 0);  // the first decision has no past
  add_ticks(&m, 50, 0.01, 0);
  obj.p.x() = 0.1;  // 0.1 m closer to the goal
  RewardTerms t = r.stretch(m, obj);
  EXPECT_NEAR(t.object, cfg.w_object * std::exp(-0.01 / cfg.object_scale), 1e-12);
  EXPECT_NEAR(t.progress, cfg.w_progress, 1e-12);
  EXPECT_NEAR(t.internal, 20.0 / cfg.internal_scale, 1e-12);
  EXPECT_EQ(t.infeasible, 0);
  add_ticks(&m, 25, 0.0, 1);  // half a stretch, every tick infeasible
  t = r.stretch(m, obj);
  EXPECT_NEAR(t.object, 0.5 * cfg.w_object, 1e-12);
  EXPECT_NEAR(t.infeasible, 0.5 * cfg.w_infeasible, 1e-12);
  // The EMA term: a step beyond the threshold is penalised per axis, a small one is not.
  Vector6d k = Vector6d::Constant(1000);
  EXPECT_EQ(r.ema_penalty(k), 0);
  EXPECT_EQ(r.ema_penalty(k * 1.2), 0);
  Vector6d jump = k;
  jump[0] = jump[1] = 1000 * std::exp(cfg.ema_threshold + 0.3);
  EXPECT_NEAR(r.ema_penalty(jump), 2 * cfg.w_ema / 6, 1e-12);
  // Dropping ends with the penalty.
  add_ticks(&m, 10, 0.5, 0);
  ASSERT_TRUE(m.dropped());
  t = r.finish(m);
  EXPECT_EQ(t.drop, cfg.w_drop);
  EXPECT_EQ(t.goal, 0);
}

TEST(Reward, TheLogTrackingTermsPayRelativeImprovements) {
  RewardConfig cfg;
  cfg.tracking_log_scale = 0.05;
  RewardTracker r(cfg, 50);
  r.reset(Pose());
  EpisodeMetrics m;
  r.stretch(m, Pose());
  add_ticks(&m, 50, 0.008, 0);
  const double at8 = r.stretch(m, Pose()).object;
  EXPECT_NEAR(at8, cfg.w_object * std::log(0.05 / 0.008), 1e-12);
  add_ticks(&m, 50, 0.004, 0);
  const double at4 = r.stretch(m, Pose()).object;
  add_ticks(&m, 50, 0.001, 0);
  const double at1 = r.stretch(m, Pose()).object;
  add_ticks(&m, 50, 0.0005, 0);
  const double at05 = r.stretch(m, Pose()).object;
  EXPECT_NEAR(at4 - at8, at05 - at1, 1e-12);  // halving the error pays alike at 8 and at 1 mm
  EXPECT_NEAR(at4 - at8, cfg.w_object * std::log(2.0), 1e-12);
  add_ticks(&m, 50, 0.0, 0);
  EXPECT_NEAR(r.stretch(m, Pose()).object, cfg.w_object * std::log(0.05 / 1e-4), 1e-12);  // bounded at 0.1 mm
  RewardConfig plain;  // absent from a config: the exp form, and the canonical text unchanged
  EXPECT_EQ(plain.tracking_log_scale, 0);
  const TrainConfig v3 = TrainConfig::load(std::string(DAVIL_SOURCE_DIR) + "/policies/ppo_v3.conf");
  EXPECT_EQ(v3.canonical().find("tracking_log_scale"), std::string::npos);
}

TEST(TrainConfigFile, KeysTheFirstPoliciesLackKeepTheirOldMeaning) {
  // ppo_v1.conf (the committed policies' config) names no target KL, schedule or bin set: it
  // reads as before, its canonical text (and so its hash) leaves them out, and a new policy
  // from it acts in the first bin set; ppo.conf asks for the extended set and the trust region.
  TrainConfig v1 = TrainConfig::load(std::string(DAVIL_SOURCE_DIR) + "/policies/ppo_v1.conf");
  EXPECT_EQ(v1.ppo.target_kl, 0);
  EXPECT_LT(v1.ppo.learning_rate_final, 0);
  EXPECT_EQ(v1.stiffness_bins, "first");
  EXPECT_EQ(v1.canonical().find("target_kl"), std::string::npos);
  EXPECT_EQ(v1.canonical().find("stiffness_bins"), std::string::npos);
  EXPECT_EQ(new_policy_file(v1, 1).bin_values[0].back(), 25600);
  TrainConfig now = TrainConfig::load(default_train_config_path());
  EXPECT_EQ(now.stiffness_bins, "extended");
  EXPECT_GT(now.ppo.target_kl, 0);
  EXPECT_NE(now.canonical().find("stiffness_bins = extended"), std::string::npos);
  EXPECT_EQ(TrainConfig::parse(now.canonical(), "x").canonical(), now.canonical());
  rl::PolicyFile f = new_policy_file(now, 1);
  EXPECT_EQ(f.bin_values[0].back(), 100000);
  EXPECT_EQ(f.shape.bins[0], 21);
  // The committed chair policy's embedded config is the v1 config's canonical text.
  EXPECT_EQ(Policy::load(std::string(DAVIL_SOURCE_DIR) + "/policies/ideal/ours_chair.bin").file().config_text, v1.canonical());
  EXPECT_THROW(TrainConfig::parse(v1.canonical() + "stiffness_bins = huge\n", "cfg"), std::runtime_error);
}

TEST(TrainConfigFile, ValidationAndThePlateauWindowAreConfigKeysTheV4RunsLack) {
  // Absent: 8 validation goals and the last-quarter rule, so the v4 configs' hashes stand.
  const TrainConfig v4 = TrainConfig::load(std::string(DAVIL_SOURCE_DIR) + "/policies/ppo_v4.conf");
  EXPECT_EQ(v4.validation_goals, 8);
  EXPECT_EQ(v4.plateau_window, 0);
  EXPECT_EQ(v4.plateau_min_points, 16);
  EXPECT_EQ(v4.canonical().find("validation_goals"), std::string::npos);
  const TrainConfig c = TrainConfig::parse(v4.canonical() + "validation_goals = 32\nplateau_window = 6\nplateau_min_points = 12\n", "cfg");
  EXPECT_EQ(c.validation_goals, 32);
  EXPECT_EQ(c.plateau_window, 6);
  EXPECT_EQ(c.plateau_min_points, 12);
  EXPECT_NE(c.canonical().find("validation_goals = 32"), std::string::npos);
  EXPECT_EQ(TrainConfig::parse(c.canonical(), "x").canonical(), c.canonical());
  EXPECT_THROW(TrainConfig::parse(v4.canonical() + "validation_goals = 0\n", "cfg"), std::runtime_error);
  EXPECT_THROW(TrainConfig::parse(v4.canonical() + "plateau_window = 2.5\n", "cfg"), std::runtime_error);
}

TEST(TrainConfigFile, StrictAndCanonical) {
  TrainConfig c = TrainConfig::load(default_train_config_path());
  EXPECT_EQ(TrainConfig::parse(c.canonical(), "x").canonical(), c.canonical());
  std::string text = slurp(default_train_config_path());
  auto fails = [&](const std::string& t, const std::string& why) {
    try {
      TrainConfig::parse(t, "cfg");
      ADD_FAILURE() << "accepted: " << why;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  fails(text + "\nlerning_rate = 1\n", "unknown key 'lerning_rate'");
  fails(text + "\ngamma = 0.9\n", "'gamma' given twice");
  fails(text.substr(0, text.find("gamma")) + text.substr(text.find("\n", text.find("gamma"))), "'gamma' is missing");
  std::string nan = text;
  nan.replace(nan.find("clip = 0.2"), 10, "clip = nan");
  fails(nan, "clip = 'nan'");
  std::string rate = text;
  rate.replace(rate.find("policy_rate_hz = 20"), 19, "policy_rate_hz = 5");
  fails(rate, "policy_rate_hz");
  EXPECT_THROW(TrainConfig::load("/no/such/ppo.conf"), std::runtime_error);
}

TEST(TrainConfigFile, TheCompliantRetrainingDiffersFromOursOnlyInTheInternalForceTerm) {
  TrainConfig ours = TrainConfig::load(default_train_config_path());
  TrainConfig compliant = TrainConfig::load(std::string(DAVIL_SOURCE_DIR) + "/policies/ppo_compliant_v2.conf");
  EXPECT_EQ(ours.reward.w_internal, 0);
  EXPECT_GT(compliant.reward.w_internal, 0);
  compliant.reward.w_internal = ours.reward.w_internal;
  EXPECT_EQ(compliant.canonical(), ours.canonical());
}

TEST(TrainConfigFile, ThePriorCentreIsWhereTheFirstPolicyPeaksAndStarts) {
  // init_bin_center moves the first policy's preferred bins and the first decision's previous K
  // together; absent, they stay at 1600 N/m / 320 Nm/rad and the canonical text omits it.
  TrainConfig v1 = TrainConfig::load(std::string(DAVIL_SOURCE_DIR) + "/policies/ppo_v1.conf");
  EXPECT_EQ(v1.init_bin_center, 1600);
  EXPECT_EQ(v1.canonical().find("init_bin_center"), std::string::npos);
  for (double centre : {1600.0, 3200.0, 12800.0}) {
    TrainConfig c = TrainConfig::load(default_train_config_path());
    c.init_bin_center = centre;
    c = TrainConfig::parse(c.canonical(), "x");
    EXPECT_EQ(c.init_bin_center, centre);
    rl::PolicyFile f = new_policy_file(c, 3);
    f.kind = "policy";
    const Eigen::VectorXd& b = f.net.mlps()[1]->layers().back().b;
    int o = 0;
    for (int a = 0; a < 6; ++a) {
      const int n = f.shape.bins[size_t(a)];
      Eigen::Index top;
      b.segment(o, n).maxCoeff(&top);
      EXPECT_EQ(f.bin_values[size_t(a)][size_t(top)], a < 3 ? centre : centre / 5) << "axis " << a;
      o += n;
    }
    const Vector6d k0 = Policy(f).initial_k();
    for (int a = 0; a < 6; ++a) EXPECT_EQ(k0[a], a < 3 ? centre : centre / 5);
  }
  EXPECT_THROW(TrainConfig::parse(v1.canonical() + "init_bin_center = 3000\n", "cfg"), std::runtime_error);
  EXPECT_THROW(TrainConfig::parse(v1.canonical() + "init_bin_center = 140\n", "cfg"), std::runtime_error);  // 28 is no rotational bin
}

// A policy for this build with a sharpened random head, so its K depends on the state.
Policy test_policy(uint64_t seed) {
  TrainConfig cfg = TrainConfig::load(default_train_config_path());
  rl::PolicyFile f = new_policy_file(cfg, seed);
  f.kind = "policy";
  f.net.mlps()[1]->layers().back().W *= 300;
  return Policy(f);
}

TEST(PolicyFileCheck, AFileFromAnotherBuildIsRefusedNamingTheMismatch) {
  const std::string path = testing::TempDir() + "foreign_policy.bin";
  auto refused = [&](rl::PolicyFile f, const std::string& why) {
    rl::save_policy_file(path, f);
    try {
      Policy::load(path);
      ADD_FAILURE() << "accepted: " << why;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  rl::PolicyFile good = test_policy(1).file();
  rl::save_policy_file(path, good);
  EXPECT_NO_THROW(Policy::load(path));
  rl::PolicyFile bins = good;
  bins.bin_values[2][3] += 20;
  refused(bins, "stiffness bins are neither StiffnessBins::first()");
  rl::PolicyFile rate = good;
  rate.rate_hz = 10;
  refused(rate, "policy rate");
  rl::PolicyFile obs = good;
  obs.shape.obs_dim = 70;
  obs.norm = rl::RunningNorm(70);
  obs.net = rl::ActorCritic(obs.shape, 1);
  refused(obs, "observation size 70");
}

TEST(PolicySource, DecidesAtThePolicyRateAndHoldsKBetween) {
  Policy p = test_policy(2);
  PolicyStiffness src(p, true);
  EpisodeRunner runner;
  EpisodeConfig c;
  c.task = make_task("stool", 1.0, 5);
  std::vector<Vector6d> per_tick;
  c.on_command = [&](int64_t, const PlanSample&, ControlOutput&) {};
  c.input_hook = [&](ControlInput& in) { per_tick.push_back(in.K[0]); };
  EpisodeResult r = runner.run(c, src);
  ASSERT_GT(per_tick.size(), 1000u);
  const int period = p.period_ticks();
  EXPECT_EQ(period, 50);
  for (size_t t = 1; t < per_tick.size(); ++t)
    if (t % size_t(period) != 0) {
      EXPECT_EQ(per_tick[t], per_tick[t - 1]) << "K changed between decisions at tick " << t;
    }
  EXPECT_EQ(src.decision_ticks().front(), 0);
  EXPECT_EQ(src.decision_ticks()[1], period);
  EXPECT_EQ(int64_t(src.k_trace().size()), r.ticks / period + 1);  // ticks 0, 50, ... up to the last
  std::set<double> distinct;
  for (const Vector6d& k : src.k_trace()) {
    EXPECT_TRUE(StiffnessBins::policy().contains(k));
    distinct.insert(k[0]);
  }
  EXPECT_GT(distinct.size(), 1u);  // the K depends on the state
  // Greedy: the same episode again gives the same K sequence and torques.
  PolicyStiffness again(p, true);
  EXPECT_EQ(runner.run(c, again).metrics.torque_digest(), r.metrics.torque_digest());
  EXPECT_EQ(again.k_trace(), src.k_trace());
}

std::vector<double> params_of(const std::string& checkpoint) {
  rl::PolicyFile f = rl::load_policy_file(checkpoint);
  std::vector<double> v(f.norm.mean.data(), f.norm.mean.data() + f.norm.mean.size());
  for (const rl::ParamRef& p : f.net.params()) v.insert(v.end(), p.value, p.value + p.size);
  v.insert(v.end(), f.adam.m.data(), f.adam.m.data() + f.adam.m.size());
  v.push_back(double(f.adam.t));
  return v;
}

// Learning-log rows without the wall-clock columns.
std::vector<std::string> log_rows(const std::string& path) {
  std::vector<std::string> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell, kept;
    for (int col = 0; std::getline(ss, cell, ','); ++col)
      if (col != 3 && col != 4) kept += cell + ",";
    rows.push_back(kept);
  }
  return rows;
}

// A short crate run (two episodes an update, seed 7) under its own copy of the training config.
TrainOptions small_crate_run(const std::string& conf) {
  const std::string path = testing::TempDir() + conf;
  TrainConfig small = TrainConfig::load(default_train_config_path());
  small.episodes_per_update = 2;
  std::ofstream(path) << small.canonical();
  TrainOptions o;
  o.object = "crate";
  o.seed = 7;
  o.config_path = path;
  return o;
}

TEST(Trainer, SameRunForAnyThreadCountAndAfterResuming) {
  const std::string dir = testing::TempDir();
  TrainOptions o = small_crate_run("small.conf");
  o.steps = 500;  // two updates of two episodes (194 decisions each unless dropped)
  o.eval_every = 0;
  o.jobs = 2;
  TrainPaths a = TrainPaths::for_output(dir + "run_a.bin");
  UpdateRow ra = Trainer(o, a, "").run(nullptr);
  EXPECT_GE(ra.update, 2);
  // One thread, stopped after the first update, then resumed from the checkpoint.
  o.jobs = 1;
  TrainPaths b = TrainPaths::for_output(dir + "run_b.bin");
  TrainOptions first = o;
  first.steps = 1;
  EXPECT_EQ(Trainer(first, b, "").run(nullptr).update, 1);
  std::ofstream(b.log, std::ios::app) << "2,123";  // a row cut off mid-write by the kill
  Trainer resumed(o, b, b.checkpoint);
  EXPECT_EQ(resumed.update(), 1);
  EXPECT_EQ(resumed.run(nullptr).update, ra.update);
  EXPECT_EQ(params_of(a.checkpoint), params_of(b.checkpoint));
  EXPECT_EQ(log_rows(a.log), log_rows(b.log));
  EXPECT_EQ(log_rows(a.log).size(), size_t(ra.update) + 1);
  // The policy file written at the end acts like the checkpoint's network.
  Policy pa = Policy::load(a.policy);
  EXPECT_EQ(pa.file().kind, "policy");
  rl::PolicyFile ck = rl::load_policy_file(a.checkpoint);
  rl::PolicyFile fin = pa.file();
  EXPECT_EQ(fin.norm.mean, ck.norm.mean);
  EXPECT_EQ(fin.norm.var, ck.norm.var);
  std::mt19937_64 obs_rng(3), r1(4), r2(4);
  for (int i = 0; i < 50; ++i) {  // same greedy bins and value, and the same draws, on any observation
    Eigen::VectorXd o(fin.shape.obs_dim);
    for (Eigen::Index k = 0; k < o.size(); ++k) o[k] = 3 * rl::normal(obs_rng);
    rl::Decision g1 = fin.net.act(o, r1, true), g2 = ck.net.act(o, r2, true);
    EXPECT_EQ(g1.action, g2.action);
    EXPECT_EQ(g1.value, g2.value);
    rl::Decision s1 = fin.net.act(o, r1, false), s2 = ck.net.act(o, r2, false);
    EXPECT_EQ(s1.action, s2.action);
    EXPECT_EQ(s1.log_prob, s2.log_prob);
  }
  // A checkpoint resumed with other options is refused, naming the option.
  TrainOptions other = o;
  other.seed = 8;
  try {
    Trainer t(other, b, b.checkpoint);
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("seed"), std::string::npos) << e.what();
  }
}

// --validate-k's score is the log's: the same goals, the same runner. A Trainer that only
// validates writes no file.
TEST(Trainer, ValidationTrackingIsWhatTheLogScores) {
  const std::string dir = testing::TempDir();
  TrainOptions o = small_crate_run("small_v.conf");
  o.steps = 1;
  o.eval_every = 1;
  o.eval_episodes = 2;
  TrainPaths run = TrainPaths::for_output(dir + "run_v.bin");
  UpdateRow r = Trainer(o, run, "").run(nullptr);
  ASSERT_EQ(r.update, 1);
  TrainPaths none = TrainPaths::for_output(dir + "never_v.bin");
  Trainer scorer(o, none, "");
  const Policy trained = Policy::load(run.policy);
  EXPECT_EQ(scorer.validation_tracking(StiffnessChoice::learned(trained)), r.eval_tracking);
  EXPECT_EQ(scorer.validation_tracking(StiffnessChoice::uniform()), r.oic_tracking);
  const double soft = scorer.validation_tracking(StiffnessChoice::fixed(parse_stiffness("400,400,400,80,80,80")));
  const double stiff = scorer.validation_tracking(StiffnessChoice::fixed(parse_stiffness("12800,12800,12800,1280,1280,1280")));
  EXPECT_GT(soft, stiff);  // 400 N/m sags a crate the 12800 N/m grasp carries
  for (const std::string& f : {none.log, none.checkpoint, none.policy, none.manifest})
    EXPECT_FALSE(std::ifstream(f).good()) << f << " was written";
}

// Rewrites one cell of a learning log: row 1 is update 1 (row 0 the header).
void set_log_cell(const std::string& path, int row, int col, const std::string& value) {
  std::ifstream in(path);
  std::string text, line;
  for (int n = 0; std::getline(in, line); ++n) {
    if (n == row) {
      std::vector<std::string> c;
      std::stringstream ss(line);
      for (std::string x; std::getline(ss, x, ',');) c.push_back(x);
      c.at(size_t(col)) = value;
      line.clear();
      for (size_t k = 0; k < c.size(); ++k) line += (k ? "," : "") + c[k];
    }
    text += line + "\n";
  }
  in.close();
  std::ofstream(path) << text;
}

// Under the plateau rule the policy file is the exported network (env/plateau.h), written when
// scored; a run whose exported network is no longer on disk runs again up to it, bit for bit.
TEST(Trainer, ExportsTheNewestNetworkWithinTheFractionOfTheBestAndRegeneratesALostOne) {
  const std::string dir = testing::TempDir();
  TrainOptions o = small_crate_run("small_x.conf");
  o.steps = 500;  // two updates
  o.eval_every = 1;
  o.eval_episodes = 2;
  o.until_plateau = 0.02;
  TrainPaths a = TrainPaths::for_output(dir + "run_x.bin");
  for (const char* f : {".regenerate.ckpt", ".regenerate.log.csv", ".regenerate.bin"})  // an earlier run's
    std::remove((a.policy + f).c_str());
  std::vector<double> first_params;
  UpdateRow last = Trainer(o, a, "").run([&](const UpdateRow& r) {
    if (r.update == 1) first_params = params_of(a.policy);  // written at its validation
  });
  ASSERT_EQ(last.update, 2);
  ASSERT_FALSE(first_params.empty());
  // Make the last validation the worst by far (as a dropped goal does), and lose the file.
  set_log_cell(a.log, 2, 20, "1.0");  // update 2's eval_tracking
  std::remove(a.policy.c_str());
  std::remove(a.manifest.c_str());
  Trainer resumed(o, a, a.checkpoint);
  EXPECT_EQ(resumed.run(nullptr).update, 2);  // nothing more to train
  rl::PolicyFile exported = rl::load_policy_file(a.policy);
  EXPECT_EQ(exported.kind, "policy");
  EXPECT_EQ(exported.meta.at("update"), "1");
  EXPECT_EQ(params_of(a.policy), first_params);  // update 1's network, bit for bit
  std::ifstream man(a.manifest);
  const std::string m((std::istreambuf_iterator<char>(man)), std::istreambuf_iterator<char>());
  EXPECT_NE(m.find("exported_update: 1\n"), std::string::npos) << m;
  EXPECT_NE(m.find("last_validation_tracking_m: 1.000000\n"), std::string::npos) << m;
  EXPECT_FALSE(std::ifstream(a.policy + ".regenerate.ckpt").good());
  // A run again that is not the run (here: the log says update 1 returned otherwise) is refused.
  set_log_cell(a.log, 1, 5, "-1");  // update 1's mean_return
  std::remove(a.policy.c_str());
  std::remove(a.manifest.c_str());
  try {
    Trainer(o, a, a.checkpoint).run(nullptr);
    ADD_FAILURE() << "a regeneration that differs from the log was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("update 1 differs from the run's log"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace davil
