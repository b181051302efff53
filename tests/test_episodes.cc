// In-process pick-and-place episodes (no LCM): the QP controller carries every object at 1 and
// 5 kg; the IC baseline runs to the end; grasps hold a 5 kg object without slipping and fail
// with one hand open; each arm's reference and stiffness reach that arm only.
#include <gtest/gtest.h>

#include <map>

#include "env/episode_runner.h"
#include "env/workspace.h"

namespace davil {
namespace {

class Episodes : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { runner_ = new EpisodeRunner(); }
  static void TearDownTestSuite() { delete runner_; }
  EpisodeConfig config(const std::string& object, double mass, const std::string& law = "qp", int64_t seed = 1) {
    EpisodeConfig c;
    c.task = make_task(object, mass, seed);
    c.controller.law = law;
    return c;
  }
  static EpisodeRunner* runner_;
};
EpisodeRunner* Episodes::runner_ = nullptr;

// Measured tracking errors (all-T metric, seed 1, default K) of the QP and IC runs below; the
// tests hold each episode within 25 % of them, so a change that moves tracking shows. Both since
// the load is fed forward (before it, QP then IC: chair 0.0087/0.0180, 0.0090/0.0184; crate
// 0.0020/0.0104, 0.0027/0.0111; laptop 0.0021/0.0102, 0.0043/0.0119; monitor 0.0020/0.0101,
// 0.0025/0.0106; stockpot 0.0047/0.0125, 0.0053/0.0131; stool 0.0087/0.0180, 0.0089/0.0184).
const std::map<std::string, std::array<double, 4>> kMeasured{
    // object      QP 1 kg   QP 5 kg  IC 1 kg   IC 5 kg
    {"chair", {0.0068, 0.00831, 0.0071, 0.00861}},      {"crate", {0.000468, 0.000664, 0.00079, 0.00104}},
    {"laptop", {0.000756, 0.00119, 0.00303, 0.00356}},  {"monitor", {0.000639, 0.00158, 0.00073, 0.00165}},
    {"stockpot", {0.00215, 0.00265, 0.00292, 0.00329}}, {"stool", {0.0067, 0.00828, 0.0071, 0.0086}}};

void expect_near_measured(double value, double measured, const std::string& what) {
  EXPECT_GT(value, 0.75 * measured) << what;
  EXPECT_LT(value, 1.25 * measured) << what;
}

TEST_F(Episodes, QpControllerCarriesEveryObjectAtOneAndFiveKg) {
  FixedStiffness K(default_stiffness());
  for (const auto& object : runner_->grasps().objects())
    for (double mass : {1.0, 5.0}) {
      EpisodeResult r = runner_->run(config(object, mass), K);
      const EpisodeMetrics& m = r.metrics;
      std::printf("%-8s %.1f kg: tracking %.4f m, max %.4f m, goal %.4f m, infeasible %lld\n", object.c_str(), mass,
                  m.tracking_error(), m.max_object_error(), m.final_goal_error(), (long long)m.infeasible_ticks());
      expect_near_measured(m.tracking_error(), kMeasured.at(object)[mass > 1 ? 1 : 0], object + " QP " + std::to_string(mass));
      EXPECT_EQ(m.infeasible_ticks(), 0) << object << " " << mass;
      // The carry is not all of it. (Nor, with the load fed forward, always the harder part: the
      // 1 kg stockpot carries at 0.0019 m against 0.0021 m over the whole episode.)
      EXPECT_LT(m.carry_error(), 1.8 * m.tracking_error()) << object;
      EXPECT_FALSE(m.dropped()) << object << " " << mass;
      EXPECT_TRUE(m.success()) << object << " " << mass;
      EXPECT_GT(m.carry_ticks(), 5000);
    }
}

TEST_F(Episodes, IcBaselineRunsEveryEpisodeToItsEnd) {
  FixedStiffness K(default_stiffness());
  for (const auto& object : runner_->grasps().objects())
    for (double mass : {1.0, 5.0}) {
      EpisodeConfig c = config(object, mass, "ic");
      EpisodeResult r = runner_->run(c, K);
      std::printf("IC %-8s %.1f kg: tracking %.4f m, %s\n", object.c_str(), mass, r.metrics.tracking_error(),
                  r.metrics.dropped() ? "dropped" : (r.metrics.success() ? "placed" : "not placed"));
      EXPECT_TRUE(r.metrics.finished());
      expect_near_measured(r.metrics.tracking_error(), kMeasured.at(object)[mass > 1 ? 3 : 2], object + " IC " + std::to_string(mass));
      EXPECT_EQ(r.metrics.infeasible_ticks(), 0);  // no QP: never infeasible
      EXPECT_EQ(r.ticks, int64_t(std::llround(make_plan(c.task, runner_->grasps(), {}, c.timing).duration() / 0.001)));
    }
}

constexpr double kPandaPayload = 3.0;              // kg, datasheet
constexpr double kHandWeight = (0.73 + 0.03) * 9.81;  // N: the hand and fingers on the wrist sensor

// Object pose in a hand's tool frame.
Pose object_in_hand(const Scene& s, int arm) {
  SimState st = s.state();
  return Pose::from7(st.tool_pose[arm].data()).inverse() * Pose::from7(st.object_pose.data());
}

TEST_F(Episodes, FiveKgGraspsDoNotSlipAndNeedBothHands) {
  FixedStiffness K(default_stiffness());
  for (const auto& object : runner_->grasps().objects()) {
    // Both hands: relative pose 1 s into the pick (lifted clear, load taken up) and 0.5 s
    // before the end of the place (not yet set down), and each wrist's load while carried.
    EpisodeConfig c = config(object, 5.0);
    Plan plan = make_plan(c.task, runner_->grasps(), {}, c.timing);
    const int64_t t0 = std::llround((plan.phases[3].t_start + 1.0) / 0.001);
    const int64_t t1 = std::llround((plan.phases[plan.phases.size() - 2].t_end - 0.5) / 0.001);  // the place's end
    std::array<Pose, 2> rel0, rel1;
    std::array<double, 2> load{0, 0};
    auto carry_load = [&](int64_t tick, const Scene& s, std::array<double, 2>& sum) {
      if (tick < t0 || tick >= t1) return;
      // Vertical force on the wrist, world frame (the sensor frame is the hand's, as the tool's).
      SimState st = s.state();
      for (int a = 0; a < 2; ++a) sum[a] += std::abs((Pose::from7(st.tool_pose[a].data()).q * st.wrench[a].head<3>()).z());
    };
    c.on_tick = [&](int64_t tick, const PlanSample&, const Scene& s) {
      for (int a = 0; a < 2; ++a) {
        if (tick == t0) rel0[a] = object_in_hand(s, a);
        if (tick == t1) rel1[a] = object_in_hand(s, a);
      }
      carry_load(tick, s, load);
    };
    EpisodeResult r = runner_->run(c, K);
    double seconds = double(t1 - t0) * 0.001;
    for (int a = 0; a < 2; ++a) {
      double rate = (rel1[a].p - rel0[a].p).norm() / seconds;
      double payload = (load[a] / double(t1 - t0) - kHandWeight) / 9.81;
      std::printf("%-8s 5 kg, arm %d: slip %.3f mm/s, wrist load %.2f kg\n", object.c_str(), a, 1000 * rate, payload);
      EXPECT_LT(rate, 0.001) << object << " arm " << a;
      EXPECT_LT(payload, kPandaPayload) << object << " arm " << a;
    }
    EXPECT_TRUE(r.metrics.success()) << object;

    // The same carry with the right hand opened once the pick starts fails.
    // The right hand lets go once the pick starts: it opens and backs off 10 cm along its own
    // axis (an open hand under a seat would still hold the seat up).
    EpisodeConfig one = config(object, 5.0);
    one.on_command = [](int64_t, const PlanSample& ref, ControlOutput& cmd) {
      if (ref.stage >= kPick) cmd.finger_width[1] = 0.08;
    };
    one.input_hook = [](ControlInput& in) {
      if (in.ref.stage < kPick) return;
      Motion& m = in.ref.ee[1];
      m.pose.p -= 0.10 * (m.pose.q * Eigen::Vector3d::UnitZ());
    };
    std::array<double, 2> load1{0, 0};
    one.on_tick = [&](int64_t tick, const PlanSample&, const Scene& s) { carry_load(tick, s, load1); };
    EpisodeResult r1 = runner_->run(one, K);
    double lone_payload = (load1[0] / double(t1 - t0) - kHandWeight) / 9.81;
    std::printf("%-8s 5 kg, one hand: tracking %.3f m, max %.3f m, %s, left wrist load %.2f kg\n", object.c_str(),
                r1.metrics.tracking_error(), r1.metrics.max_object_error(), r1.metrics.dropped() ? "dropped" : "held",
                lone_payload);
    // Fails: the object is lost or badly off its path, or the lone arm carries more than a
    // Panda's rated payload (the simulator itself has no payload limit).
    EXPECT_TRUE(r1.metrics.dropped() || r1.metrics.tracking_error() > 0.05 || lone_payload > kPandaPayload) << object;
  }
}

TEST_F(Episodes, EachArmGetsItsOwnReferenceAndStiffness) {
  // Before the hands touch the object the arms are independent: a change for the left arm
  // must move the left arm and leave the right arm's motion bit-for-bit alone.
  const int64_t probe = 1400;  // within the move-to-pre-grasp phase
  auto run = [&](std::function<void(ControlInput&)> hook, const StiffnessPair& k) {
    std::array<Pose, 2> at{};
    EpisodeConfig c = config("crate", 1.0);
    c.on_tick = [&](int64_t tick, const PlanSample&, const Scene& s) {
      if (tick == probe)
        for (int a = 0; a < 2; ++a) at[a] = Pose::from7(s.state().tool_pose[a].data());
    };
    c.controller.law = "qp";
    struct Src : StiffnessSource {
      StiffnessPair k;
      void reset(uint64_t) override {}
      StiffnessPair at(int64_t) override { return k; }
    } src;
    src.k = k;
    c.input_hook = hook;
    runner_->run(c, src);
    return at;
  };
  StiffnessPair k{default_stiffness(), default_stiffness()};
  auto base = run(nullptr, k);
  auto moved = run([](ControlInput& in) { in.ref.ee[0].pose.p.z() += 0.05; }, k);
  EXPECT_GT((moved[0].p - base[0].p).norm(), 0.03);
  EXPECT_LT((moved[1].p - base[1].p).norm(), 1e-9);
  auto moved_right = run([](ControlInput& in) { in.ref.ee[1].pose.p.x() -= 0.05; }, k);
  EXPECT_GT((moved_right[1].p - base[1].p).norm(), 0.03);
  EXPECT_LT((moved_right[0].p - base[0].p).norm(), 1e-9);
  StiffnessPair soft_left{default_stiffness() * 0.1, default_stiffness()};
  auto soft = run(nullptr, soft_left);
  EXPECT_GT((soft[0].p - base[0].p).norm(), 1e-3);  // a softer left arm lags its reference more
  EXPECT_LT((soft[1].p - base[1].p).norm(), 1e-9);
}

}  // namespace
}  // namespace davil
