// The whole process group over LCM (sim_server, trajectory, controller as separate processes,
// each test on its own port, ttl=0): lockstep reproduces the in-process episode bit for bit;
// real time at 1 kHz completes an episode; killing the controller makes the sim fall back.
#include <gtest/gtest.h>

#include <array>

#include <davil/arm_state_t.hpp>
#include <davil/controller_status_t.hpp>
#include <davil/health_t.hpp>
#include <davil/plan_t.hpp>
#include <davil/stiffness_t.hpp>
#include <davil/torque_command_t.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>

#include "child_process.h"
#include "env/episode_runner.h"
#include "env/policy_stiffness.h"
#include "env/trainer.h"
#include "env/workspace.h"
#include "node/bus.h"
#include "node/stats.h"
#include "node/task_confirmation.h"
#include "trajectory/plan_msg.h"

namespace davil {
namespace {

using test::ChildProcess;

struct Group {
  Group(const std::string& url, bool lockstep, const std::string& object, double mass, const std::string& policy = "",
        const std::string& condition = "ideal", const std::vector<std::string>& controller_extra = {}) {
    std::vector<std::string> sim{SIM_SERVER_BIN, "--lcm-url", url, "--object", object, "--mass", std::to_string(mass),
                                 "--condition", condition};
    if (lockstep) sim.push_back("--lockstep");
    procs.emplace_back(new ChildProcess(sim));
    procs.emplace_back(new ChildProcess({TRAJECTORY_BIN, "--lcm-url", url}));
    // The controller is told the loop's delay, as pick_place.sh tells it (its bandwidth cap).
    std::vector<std::string> ctl{CONTROLLER_BIN, "--lcm-url", url, "--mode", "qp", "--loop-delay-ticks",
                                 condition == "real" ? "1" : "0"};
    ctl.insert(ctl.end(), controller_extra.begin(), controller_extra.end());
    controller = new ChildProcess(ctl);
    procs.emplace_back(controller);
    // policy: a source name (fixed, uniform) or a policy file path.
    if (policy.find('/') != std::string::npos)
      procs.emplace_back(new ChildProcess({POLICY_SERVER_BIN, "--lcm-url", url, "--policy", policy}));
    else if (!policy.empty())
      procs.emplace_back(new ChildProcess({POLICY_SERVER_BIN, "--lcm-url", url, "--source", policy}));
  }
  std::vector<std::unique_ptr<ChildProcess>> procs;
  ChildProcess* controller;
};

// Observer and episode client in one: sends the task, records what crosses the bus.
struct Client {
  explicit Client(const std::string& url) : lcm(url) {
    lcm.subscribe(channel::kHealth, &Client::on_health, this);
    lcm.subscribe(channel::kArmState, &Client::on_state, this);
    lcm.subscribe(channel::kTorqueCmd, &Client::on_cmd, this);
    lcm.subscribe(channel::kControllerStatus, &Client::on_status, this);
    lcm.subscribe(channel::kStiffness, &Client::on_stiffness, this);
  }
  void on_stiffness(const lcm::ReceiveBuffer*, const std::string&, const stiffness_t* m) {
    if (m->run_id != run_id || m->episode != episode) return;
    Vector6d k;
    for (int i = 0; i < 6; ++i) k[i] = m->k[0][i];
    stiffness[m->state_tick] = k;
  }
  void on_health(const lcm::ReceiveBuffer*, const std::string&, const health_t* h) {
    if (h->status == 1) healthy[h->process] = *h;
    latest[h->process] = *h;
  }
  void on_state(const lcm::ReceiveBuffer*, const std::string&, const arm_state_t* s) {
    if (run_id == 0) run_id = s->run_id;  // the group's run, as the sim chose it
    if (s->run_id != run_id) return;
    if (s->episode != episode) return;
    state_us[s->tick] = monotonic_us();
    last_state = *s;
    ++states;
    if (on_state_hook) on_state_hook(*s);
  }
  void on_cmd(const lcm::ReceiveBuffer*, const std::string&, const torque_command_t* c) {
    if (c->run_id != run_id || !reset_seen()) return;
    torques[c->state_tick] = c->tau;
    last_cmd_tick = std::max(last_cmd_tick, c->state_tick);
    auto it = state_us.find(c->state_tick);
    if (it != state_us.end()) latency.add(double(monotonic_us() - it->second));
  }
  void on_status(const lcm::ReceiveBuffer*, const std::string&, const controller_status_t* s) {
    if (s->run_id != run_id || s->episode != episode || done) return;
    status = *s;
    done = s->stage == kDone;
  }
  bool reset_seen() const { return states > 0; }
  bool wait(std::function<bool()> until, double seconds) {
    int64_t end = monotonic_us() + int64_t(seconds * 1e6);
    while (!until() && monotonic_us() < end) lcm.handleTimeout(10);
    return until();
  }
  void send(const Task& task) {
    wait([&] { return run_id != 0; }, 5);
    episode = task.episode;
    task_request_t m = to_msg(task);
    m.run_id = run_id;
    publish_task(lcm, channel::kTaskRequest, m);
  }

  lcm::LCM lcm;
  int64_t run_id = 0;
  std::map<std::string, health_t> healthy, latest;
  int64_t episode = -1, states = 0, last_cmd_tick = -1;
  std::map<int64_t, int64_t> state_us;
  std::map<int64_t, std::vector<double>> torques;
  std::map<int64_t, Vector6d> stiffness;  // left arm's K per decision tick
  arm_state_t last_state{};
  controller_status_t status{};
  bool done = false;
  SampleStats latency{20000};
  std::function<void(const arm_state_t&)> on_state_hook;
};

bool all_healthy(const Client& c) {
  return c.healthy.count("sim_server") && c.healthy.count("trajectory") && c.healthy.count("controller");
}

TEST(ProcessGroup, LockstepOverLcmReproducesTheInProcessEpisodeExactly) {
  EpisodeRunner runner;
  EpisodeConfig cfg;
  cfg.task = make_task("chair", 1.0, 7, 0, 1);
  cfg.record_torques = true;
  FixedStiffness K(default_stiffness());
  EpisodeResult local = runner.run(cfg, K);

  const std::string url = "udpm://239.255.76.67:7841?ttl=0";
  Group g(url, true, "chair", 1.0);
  Client c(url);
  ASSERT_TRUE(c.wait([&] { return all_healthy(c); }, 20)) << "process group not healthy";
  c.send(cfg.task);
  ASSERT_TRUE(c.wait([&] { return c.done; }, 120)) << "episode did not finish over LCM";

  char a[32], b[32];
  std::snprintf(a, sizeof a, "%.6f", local.metrics.tracking_error());
  std::snprintf(b, sizeof b, "%.6f", c.status.tracking_error);
  EXPECT_STREQ(a, b);
  EXPECT_EQ(local.metrics.tracking_error(), c.status.tracking_error);  // to the last bit
  EXPECT_EQ(int64_t(local.metrics.torque_digest()), c.status.torque_digest);
  // Every torque command seen on the bus equals the in-process one for the same tick.
  int64_t compared = 0, different = 0;
  for (const auto& [tick, tau] : c.torques) {
    if (tick >= int64_t(local.torques.size())) continue;
    ++compared;
    if (std::memcmp(tau.data(), local.torques[tick].data(), 14 * sizeof(double)) != 0) ++different;
  }
  EXPECT_EQ(different, 0);
  EXPECT_GT(compared, int64_t(local.torques.size()) * 99 / 100);
  std::printf("tracking error: in-process %s, lockstep LCM %s; %lld of %zu torque commands compared, %lld differ\n", a, b,
              (long long)compared, local.torques.size(), (long long)different);
}

// The learned policy over LCM: policy_server decides from ARM_STATE and PLAN, the controller
// waits for each decision in lockstep, and the episode is the in-process one to the last bit:
// the same K at every decision, the same torques, the same tracking error. Real condition
// (noised states), so the policy sees exactly the noised state the controller sees.
TEST(ProcessGroup, LockstepWithThePolicyServerReproducesTheInProcessPolicyEpisode) {
  TrainConfig tc = TrainConfig::load(default_train_config_path());
  rl::PolicyFile f = new_policy_file(tc, 99);
  f.kind = "policy";
  f.net.mlps()[1]->layers().back().W *= 300;  // a random policy whose K depends on the state
  const std::string path = testing::TempDir() + "lockstep_policy.bin";
  rl::save_policy_file(path, f);
  Policy policy = Policy::load(path);

  EpisodeRunner runner;
  EpisodeConfig cfg;
  cfg.task = make_task("monitor", 2.5, 13, 0, 1);
  cfg.condition = ArmCondition::by_name("real");
  PolicyStiffness K(policy, true);
  EpisodeResult local = runner.run(cfg, K);

  const std::string url = "udpm://239.255.76.67:7848?ttl=0";
  Group g(url, true, "monitor", 2.5, path, "real", {"--await-stiffness", std::to_string(policy.period_ticks())});
  Client c(url);
  ASSERT_TRUE(c.wait([&] { return all_healthy(c) && c.healthy.count("policy_server"); }, 20)) << "group not healthy";
  c.send(cfg.task);
  ASSERT_TRUE(c.wait([&] { return c.done; }, 120)) << "episode did not finish over LCM";
  EXPECT_EQ(local.metrics.tracking_error(), c.status.tracking_error);
  EXPECT_EQ(int64_t(local.metrics.torque_digest()), c.status.torque_digest);
  ASSERT_EQ(c.stiffness.size(), K.k_trace().size());
  size_t i = 0, changes = 0;
  for (const auto& [tick, k] : c.stiffness) {
    EXPECT_EQ(tick, K.decision_ticks()[i]);
    EXPECT_EQ(k, K.k_trace()[i]) << "decision " << i;
    if (i && K.k_trace()[i] != K.k_trace()[i - 1]) ++changes;
    ++i;
  }
  EXPECT_GT(changes, 0u);  // the comparison covers a K that moves
  // The inference time is on HEALTH.
  ASSERT_TRUE(c.wait([&] { return c.latest.count("policy_server") && c.latest["policy_server"].latency_max_us > 0; }, 5));
  std::printf("policy over LCM: %zu decisions, %zu changes of K, tracking %.6f m both; inference p50 %.1f us, p99 %.1f us\n",
              c.stiffness.size(), changes, c.status.tracking_error, c.latest["policy_server"].latency_p50_us,
              c.latest["policy_server"].latency_p99_us);
}

// A policy_server that dies mid-episode in lockstep: the controller waits 2 s for the decision,
// then goes on with the last K and says so on HEALTH; the episode completes.
TEST(ProcessGroup, LockstepOutlivesAPolicyServerThatDies) {
  TrainConfig tc = TrainConfig::load(default_train_config_path());
  rl::PolicyFile f = new_policy_file(tc, 5);
  f.kind = "policy";
  const std::string path = testing::TempDir() + "dying_policy.bin";
  rl::save_policy_file(path, f);
  const std::string url = "udpm://239.255.76.67:7850?ttl=0";
  Group g(url, true, "crate", 1.0, path, "ideal", {"--await-stiffness", "50"});
  Client c(url);
  ASSERT_TRUE(c.wait([&] { return all_healthy(c) && c.healthy.count("policy_server"); }, 20));
  c.send(make_task("crate", 1.0, 4, 0, 1));
  ASSERT_TRUE(c.wait([&] { return c.status.episode == 1 && c.status.state_tick > 1000; }, 30));
  g.procs.back()->kill_now(SIGKILL);
  ASSERT_TRUE(c.wait([&] { return c.done; }, 60)) << "the episode stalled without its policy";
  ASSERT_TRUE(c.wait([&] { return c.latest["controller"].message.find("no STIFFNESS") != std::string::npos; }, 2))
      << c.latest["controller"].message;
  EXPECT_EQ(c.status.stage, kDone);
}

TEST(ProcessGroup, PolicyServerRefusesAMissingOrForeignPolicyFileAtStart) {
  const std::string url = "udpm://239.255.76.67:7849?ttl=0";
  ChildProcess missing({POLICY_SERVER_BIN, "--lcm-url", url, "--policy", "/no/such/policy.bin"});
  EXPECT_NE(missing.wait_exit(5000), 0);
  const std::string foreign = testing::TempDir() + "foreign.bin";
  std::ofstream(foreign) << "davil-policy 0\nnot this format\n";
  ChildProcess bad({POLICY_SERVER_BIN, "--lcm-url", url, "--policy", foreign});
  EXPECT_NE(bad.wait_exit(5000), 0);
}

// A second publisher floods ARM_STATE with well-formed states of the same episode, ticks far
// ahead of (and behind) the real ones, during a lockstep episode: the controller rejects and
// counts them, never answers them. Another run's ARM_STATE (the next tick: plausible but
// foreign), TORQUE_CMD (the current state's tick, large torques), STIFFNESS and PLAN (a new
// episode, which would stall the controller) are rejected and counted on HEALTH by the sim and
// the controller. The episode is the in-process one to the last bit.
TEST(ProcessGroup, ForeignRunsAndFarAheadOrBackwardStatesAreRejectedAndTheEpisodeIsUnchanged) {
  EpisodeRunner runner;
  EpisodeConfig cfg;
  cfg.task = make_task("laptop", 2.5, 8, 0, 1);
  FixedStiffness K(default_stiffness());
  EpisodeResult local = runner.run(cfg, K);
  const std::string url = "udpm://239.255.76.67:7853?ttl=0";
  Group g(url, true, "laptop", 2.5);
  Client c(url);
  lcm::LCM intruder(url);
  ASSERT_TRUE(c.wait([&] { return all_healthy(c); }, 20));
  c.send(cfg.task);
  int64_t sent = 0, foreign = 0;
  GraspTable grasps = GraspTable::load(GraspTable::default_path());
  Task other = make_task("laptop", 2.5, 9, 0, 77);
  plan_t foreign_plan;
  c.on_state_hook = [&](const arm_state_t& s) {
    if (s.tick < 200 || s.tick % 7 != 0) return;
    arm_state_t fake = s;
    for (int64_t d : {3000, 40, -150}) {  // far ahead, a little ahead, behind
      fake.tick = s.tick + d;
      if (fake.tick < 0) continue;
      intruder.publish(channel::kArmState, &fake);
      ++sent;
    }
    const int64_t them = s.run_id ^ 0x5a5a5a5a5a5a5a5aLL;
    fake.tick = s.tick + 1;
    fake.run_id = them;
    intruder.publish(channel::kArmState, &fake);
    torque_command_t cmd{};
    cmd.run_id = them;
    cmd.state_tick = s.tick;
    cmd.num_joints = 14;
    cmd.tau.assign(14, 30.0);
    intruder.publish(channel::kTorqueCmd, &cmd);
    stiffness_t k{};
    k.run_id = them;
    k.episode = s.episode;
    k.state_tick = s.tick;
    for (int a = 0; a < 2; ++a)
      for (int i = 0; i < 6; ++i) k.k[a][i] = 100;
    intruder.publish(channel::kStiffness, &k);
    if (foreign_plan.stages.empty()) {
      std::array<Pose, 2> tools{Pose::from7(s.tool_pose[0]), Pose::from7(s.tool_pose[1])};
      foreign_plan = to_msg(make_plan(other, grasps, tools));
      foreign_plan.run_id = them;
    }
    intruder.publish(channel::kPlan, &foreign_plan);
    foreign += 4;
  };
  ASSERT_TRUE(c.wait([&] { return c.done; }, 120)) << "episode did not finish";
  c.on_state_hook = nullptr;
  EXPECT_GT(sent, 1000);
  EXPECT_EQ(int64_t(local.metrics.torque_digest()), c.status.torque_digest);
  EXPECT_EQ(local.metrics.tracking_error(), c.status.tracking_error);
  ASSERT_TRUE(c.wait([&] { return c.latest["controller"].message.find("ahead of the publisher's clock") != std::string::npos; }, 2));
  // Counted: the controller heard the foreign states, stiffness and plans; the sim the commands.
  ASSERT_TRUE(c.wait([&] { return c.latest["controller"].foreign_messages > foreign / 2 &&
                                   c.latest["sim_server"].foreign_messages > foreign / 8; }, 2))
      << "controller counted " << c.latest["controller"].foreign_messages << ", sim " << c.latest["sim_server"].foreign_messages
      << " of " << foreign;
  EXPECT_EQ(c.latest["controller"].run_id, c.run_id);
  std::printf("%lld implausible and %lld foreign-run messages sent; controller: %s; foreign counted: controller %lld, sim %lld\n",
              (long long)sent, (long long)foreign, c.latest["controller"].message.c_str(),
              (long long)c.latest["controller"].foreign_messages, (long long)c.latest["sim_server"].foreign_messages);
}

TEST(ProcessGroup, LockstepInTheRealConditionReproducesTheInProcessEpisode) {
  // sim_server --condition real adds the same friction, seeded noise and one tick of delay on
  // the driver side as the in-process runner: the episodes match to the last bit.
  EpisodeRunner runner;
  EpisodeConfig cfg;
  cfg.task = make_task("stool", 5.0, 3, 0, 1);
  cfg.condition = ArmCondition::by_name("real");
  FixedStiffness K(default_stiffness());
  EpisodeResult local = runner.run(cfg, K);
  EpisodeConfig ideal = cfg;
  ideal.condition = ArmCondition::by_name("ideal");
  EXPECT_NE(runner.run(ideal, K).metrics.torque_digest(), local.metrics.torque_digest());

  const std::string url = "udpm://239.255.76.67:7846?ttl=0";
  Group g(url, true, "stool", 5.0, "", "real");
  Client c(url);
  ASSERT_TRUE(c.wait([&] { return all_healthy(c); }, 20)) << "process group not healthy";
  c.send(cfg.task);
  ASSERT_TRUE(c.wait([&] { return c.done; }, 120)) << "episode did not finish over LCM";
  EXPECT_EQ(local.metrics.tracking_error(), c.status.tracking_error);
  EXPECT_EQ(int64_t(local.metrics.torque_digest()), c.status.torque_digest);
  std::printf("real condition: in-process %.6f m, lockstep LCM %.6f m\n", local.metrics.tracking_error(), c.status.tracking_error);
}

TEST(ProcessGroup, ATaskThatSwitchesObjectAndMassRunsAFullEpisode) {
  // One group, two episodes: the chair at 1 kg, then the stockpot at 5 kg. The sim reloads its
  // scene, the trajectory and controller follow the new task, and the second episode is the
  // in-process one to the last bit.
  EpisodeRunner runner;
  FixedStiffness K(default_stiffness());
  EpisodeConfig second;
  second.task = make_task("stockpot", 5.0, 8, 0, 2);
  EpisodeResult local = runner.run(second, K);
  ASSERT_TRUE(local.metrics.success());

  const std::string url = "udpm://239.255.76.67:7847?ttl=0";
  Group g(url, true, "chair", 1.0);
  Client c(url);
  ASSERT_TRUE(c.wait([&] { return all_healthy(c); }, 20)) << "process group not healthy";
  c.send(make_task("chair", 1.0, 8, 0, 1));
  ASSERT_TRUE(c.wait([&] { return c.done; }, 120)) << "first episode did not finish";
  EXPECT_TRUE(c.status.success);
  c.done = false;
  c.states = 0;
  c.torques.clear();
  c.send(second.task);
  ASSERT_TRUE(c.wait([&] { return c.done; }, 120)) << "second episode (stockpot, 5 kg) did not finish";
  EXPECT_EQ(c.status.episode, 2);
  EXPECT_TRUE(c.status.success);
  EXPECT_EQ(int64_t(local.metrics.torque_digest()), c.status.torque_digest);
  EXPECT_EQ(local.metrics.tracking_error(), c.status.tracking_error);
}

TEST(ProcessGroup, RealTimeEpisodeAt1kHzCompletes) {
  const std::string url = "udpm://239.255.76.67:7842?ttl=0";
  Group g(url, false, "crate", 1.0);
  Client c(url);
  ASSERT_TRUE(c.wait([&] { return all_healthy(c); }, 20));
  int64_t late0 = c.healthy["sim_server"].late_ticks;
  c.send(make_task("crate", 1.0, 3, 0, 1));
  int64_t t0 = monotonic_us();
  ASSERT_TRUE(c.wait([&] { return c.done; }, 60)) << "real-time episode did not finish";
  ASSERT_TRUE(c.wait([&] { return c.last_state.tick >= 10000; }, 5));  // 10 s at 1 kHz in all
  double wall = double(monotonic_us() - t0) * 1e-6;
  c.wait([] { return false; }, 0.3);  // one more health report
  int64_t late = c.healthy["sim_server"].late_ticks - late0;
  std::printf("real time: %.2f s wall for %lld ticks, %lld late ticks; state->command latency seen on the bus: "
              "p50 %.0f us, p99 %.0f us, p99.9 %.0f us, max %.0f us (%zu samples)\n",
              wall, (long long)c.last_state.tick, (long long)late, c.latency.percentile(0.5), c.latency.percentile(0.99),
              c.latency.percentile(0.999), c.latency.max(), c.latency.count());
  EXPECT_GE(c.last_state.tick, 10000);
  EXPECT_GT(wall, 9.5);  // paced by the clock, not free-running
  EXPECT_TRUE(c.status.success);
  EXPECT_GT(double(c.torques.size()), 0.95 * double(c.last_state.tick));
}

TEST(ProcessGroup, KilledControllerMakesTheSimFallBackWithin25ms) {
  const std::string url = "udpm://239.255.76.67:7843?ttl=0";
  Group g(url, false, "stockpot", 1.0);
  Client c(url);
  ASSERT_TRUE(c.wait([&] { return all_healthy(c); }, 20));
  c.send(make_task("stockpot", 1.0, 5, 0, 1));
  // Mid-episode (carrying the object), kill the controller without warning.
  ASSERT_TRUE(c.wait([&] { return c.last_state.tick > 4500; }, 30));
  g.controller->kill_now(SIGKILL);
  int64_t fallback_tick = -1;
  double max_qd_after = 0;
  c.on_state_hook = [&](const arm_state_t& s) {
    if (fallback_tick < 0 && s.fallback) fallback_tick = s.tick;
    if (fallback_tick >= 0)
      for (double v : s.qd) max_qd_after = std::max(max_qd_after, std::abs(v));
  };
  ASSERT_TRUE(c.wait([&] { return fallback_tick >= 0 && c.last_state.tick > fallback_tick + 2000; }, 10));
  std::printf("last command for tick %lld, fallback from tick %lld (%lld ms later), max |qd| afterwards %.3f rad/s\n",
              (long long)c.last_cmd_tick, (long long)fallback_tick, (long long)(fallback_tick - c.last_cmd_tick), max_qd_after);
  EXPECT_LE(fallback_tick - c.last_cmd_tick, 25);
  EXPECT_LT(max_qd_after, 0.5);
}

// The controller paused for 300 ms (SIGSTOP) mid-carry of a 5 kg object, in real time: the
// driver's fallback holds the posture the arms had when the commands stopped (and the load they
// carried): after 200 ms held every joint is slower than 0.05 rad/s (after 100 ms: 0.078, with
// libfranka's hold gains) and within 0.02 rad of where
// the hold began, the object sags less than 1 cm, and the episode completes when the controller
// resumes. The plan waits for the held arms (TaskController::resume_after_outage), so after the
// resume no joint is faster than 0.6 rad/s either: the carry goes on from where it stopped
// instead of catching up 300 ms. (The carry itself moves the stool's joints at up to 0.51 rad/s
// where the pause comes, since the approach aims at the grasp posture; 0.49 before.)
TEST(ProcessGroup, AControllerPausedMidCarryIsHeldAndTheEpisodeCompletes) {
  const std::string url = "udpm://239.255.76.67:7854?ttl=0";
  Group g(url, false, "stool", 5.0);
  Client c(url);
  ASSERT_TRUE(c.wait([&] { return all_healthy(c); }, 20));
  c.send(make_task("stool", 5.0, 2, 0, 1));
  ASSERT_TRUE(c.wait([&] { return c.last_state.tick > 4500; }, 30));
  double z0 = NAN, z_min = 1e9, max_qd_held = 0, max_qd_resume = 0, max_qd_settled = 0, max_drift = 0;
  int64_t held_ticks = 0, first_held_tick = -1;
  std::array<double, 14> q_hold{};
  bool paused = true;
  c.on_state_hook = [&](const arm_state_t& s) {
    double qd = 0;
    for (double v : s.qd) qd = std::max(qd, std::abs(v));
    if (!paused) {
      max_qd_resume = std::max(max_qd_resume, qd);
      return;
    }
    if (std::isnan(z0)) z0 = s.object_pose[2];
    z_min = std::min(z_min, s.object_pose[2]);
    if (s.fallback) {
      ++held_ticks;
      max_qd_held = std::max(max_qd_held, qd);
      if (first_held_tick < 0) {
        first_held_tick = s.tick;
        for (int j = 0; j < 14; ++j) q_hold[size_t(j)] = s.q[size_t(j)];
      }
      for (int j = 0; j < 14; ++j) max_drift = std::max(max_drift, std::abs(s.q[size_t(j)] - q_hold[size_t(j)]));
      if (s.tick - first_held_tick >= 200) max_qd_settled = std::max(max_qd_settled, qd);  // the hold itself
    }
  };
  g.controller->kill_now(SIGSTOP);
  c.wait([] { return false; }, 0.3);
  g.controller->kill_now(SIGCONT);
  c.wait([] { return false; }, 0.05);
  paused = false;
  c.wait([] { return false; }, 0.5);
  c.on_state_hook = nullptr;
  ASSERT_TRUE(c.wait([&] { return c.done; }, 60)) << "the episode did not complete after the pause";
  std::printf("paused 300 ms mid-carry: %lld ticks held by the driver, object sag %.2f mm, max |qd| held %.3f rad/s "
              "(after 200 ms held %.4f), drift from the held posture %.4f rad, in the 0.5 s after the resume %.3f rad/s; "
              "episode %s, tracking %.4f m\n", (long long)held_ticks, 1e3 * (z0 - z_min), max_qd_held, max_qd_settled, max_drift,
              max_qd_resume, c.status.success ? "placed" : "not placed", c.status.tracking_error);
  EXPECT_GT(held_ticks, 100);  // the pause really put the driver in its fallback (~280 ticks; the client may miss some)
  EXPECT_LT(z0 - z_min, 0.01);
  EXPECT_LT(max_qd_held, 0.6);
  EXPECT_LT(max_qd_settled, 0.05);
  EXPECT_LT(max_drift, 0.02);
  EXPECT_LT(max_qd_resume, 0.6);
  EXPECT_FALSE(c.status.dropped);
}

TEST(ProcessGroup, PolicyServerStiffnessReachesBothArms) {
  const std::string url = "udpm://239.255.76.67:7845?ttl=0";
  Group g(url, false, "laptop", 1.0, "uniform");
  Client c(url);
  ASSERT_TRUE(c.wait([&] { return all_healthy(c) && c.healthy.count("policy_server"); }, 20));
  Task task = make_task("laptop", 1.0, 21, 0, 1);
  c.send(task);
  UniformStiffness expected = oic_stiffness();
  expected.reset(uint64_t(task.seed));
  StiffnessPair k = expected.at(0);
  // Once the drawn K is in use, stop the policy: a stale K is kept, not reset to the default.
  ASSERT_TRUE(c.wait([&] { return c.status.episode == 1 && c.status.k[1][3] == k[1][3] && c.status.tick > 500; }, 20));
  g.procs.back()->kill_now(SIGKILL);
  ASSERT_TRUE(c.wait([&] { return c.done; }, 60));
  for (int a = 0; a < 2; ++a)
    for (int i = 0; i < 6; ++i) EXPECT_EQ(c.status.k[a][i], k[a][i]) << "arm " << a << " axis " << i;
  EXPECT_NE(k[0], default_stiffness());  // the draw differs from the controller's default
  EXPECT_EQ(c.status.stage, kDone);       // (a random K need not place the object: OIC's weakness)
}

TEST(ProcessGroup, BadMessagesAreRejectedNamedAndSurvived) {
  const std::string url = "udpm://239.255.76.67:7844?ttl=0";
  Group g(url, false, "crate", 1.0);
  Client c(url);
  ASSERT_TRUE(c.wait([&] { return all_healthy(c); }, 20));
  auto reports = [&](const std::string& process, const std::string& text) {
    return c.wait([&] {
      auto it = c.latest.find(process);
      // Named on HEALTH; the process stays healthy (it rejected an input and goes on).
      return it != c.latest.end() && it->second.status == 1 && it->second.message.find(text) != std::string::npos;
    }, 3);
  };
  // Unknown object: sim_server and trajectory both say so, naming it, and keep running.
  Task bad = make_task("crate", 1.0, 1, 0, 5);
  bad.object = "sofa";
  c.send(bad);
  EXPECT_TRUE(reports("sim_server", "'sofa'"));
  EXPECT_TRUE(reports("trajectory", "'sofa'"));
  // A mass that is not a number.
  Task nan_mass = make_task("crate", 1.0, 1, 0, 6);
  nan_mass.mass = std::nan("");
  c.send(nan_mass);
  EXPECT_TRUE(reports("sim_server", "mass"));
  // A good task clears the error and runs.
  c.send(make_task("crate", 1.0, 1, 0, 7));
  ASSERT_TRUE(c.wait([&] { return c.status.stage >= kGrasp && c.status.episode == 7 && c.status.tick > 100; }, 10));
  EXPECT_TRUE(c.wait([&] { return c.latest["sim_server"].status == 1; }, 2));
  // NaN stiffness for the running episode and tick (so that only the NaN can reject it) is
  // ignored and named on HEALTH: the controller keeps its K.
  stiffness_t k{};
  k.run_id = c.run_id;
  k.episode = c.status.episode;
  k.state_tick = c.status.state_tick;
  for (int a = 0; a < 2; ++a)
    for (int i = 0; i < 6; ++i) k.k[a][i] = i == 2 ? std::nan("") : 500.0;
  c.lcm.publish(channel::kStiffness, &k);
  EXPECT_TRUE(reports("controller", "STIFFNESS rejected: arm 0 axis 2 is nan"));
  EXPECT_EQ(c.status.k[0][0], default_stiffness()[0]);
  // A malformed plan is rejected and named; the running episode goes on.
  // (A stage count that disagrees with the array cannot even be encoded by lcm-gen's C++, so
  // the malformed field is a NaN pose.)
  plan_t p{};
  p.run_id = c.run_id;
  p.episode = 8;
  p.num_stages = 1;
  p.stages.resize(1);
  p.grasp_left[0] = std::nan("");
  c.lcm.publish(channel::kPlan, &p);
  EXPECT_TRUE(reports("controller", "plan rejected"));
  // A NaN torque command is counted by the sim and never applied.
  torque_command_t cmd{};
  cmd.run_id = c.run_id;
  cmd.episode = c.last_state.episode;
  cmd.state_tick = c.last_state.tick;
  cmd.num_joints = 14;
  cmd.tau.assign(14, std::nan(""));
  c.lcm.publish(channel::kTorqueCmd, &cmd);
  EXPECT_TRUE(c.wait([&] { return c.last_state.commands_rejected >= 1; }, 2));
  ASSERT_TRUE(c.wait([&] { return c.done; }, 30)) << "episode did not finish after the bad messages";
  EXPECT_TRUE(c.status.success);
  for (auto& p : g.procs) EXPECT_TRUE(p->running());
}

}  // namespace
}  // namespace davil
