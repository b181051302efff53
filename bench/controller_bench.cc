// Controller benchmarks, all measured in one run on the same episode (chair, 5 kg, QP controller):
//  1. controller tick (robot model + QP + command) p50 / p99 / max
//  2. the fast QP (Goldfarb-Idnani) against NLopt SLSQP on the same recorded problems: medians
//     and their ratio, and how often the two agree
//  3. the in-process closed-loop tick (sim + guard + controller) against a bare simulator step
//     (Scene::step alone on the same scene): ratio, and the real-time factor
//  4. the same controller ticks replayed back to back and paced at 1 kHz (sleeping to each
//     deadline, as the live controller does): what idling between ticks costs the next one
//  5. the same states through the paper's joint limit rows and through the braking bounds
//     (--limit-rows braking), back to back, alternating: the bounds' cost as a ratio
// usage: controller_bench [every-nth-problem-for-slsqp]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

#include "controller/dual_active_set_solver.h"
#include "env/episode_runner.h"
#include "env/workspace.h"
#include "controller/slsqp_solver.h"

using namespace davil;
using Clock = std::chrono::steady_clock;

static double pct(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  size_t k = std::min(v.size() - 1, size_t(q * double(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

int main(int argc, char** argv) {
  int every = argc > 1 ? std::atoi(argv[1]) : 5;
  EpisodeRunner runner;
  FixedStiffness K(default_stiffness());

  // 1 + record QPs: time each controller tick from the runner's own loop.
  std::vector<double> tick_us;
  std::vector<QpProblem> problems;
  EpisodeConfig c;
  c.task = make_task("chair", 5.0, 1);
  int64_t n = 0;
  Clock::time_point last;
  c.input_hook = [&](ControlInput&) { last = Clock::now(); };  // just before the law runs
  c.on_controller = [&](TaskController& ctl) {
    tick_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - last).count());
    if (n++ % every == 0) problems.push_back(static_cast<QpController&>(ctl.law()).last_problem());
  };
  EpisodeResult r = runner.run(c, K);
  std::printf("controller tick (model + QP + command), %zu ticks: p50 %.1f us, p99 %.1f us, max %.1f us (aim p99 <= 100 us)\n",
              tick_us.size(), pct(tick_us, 0.5), pct(tick_us, 0.99), pct(tick_us, 1.0));

  // 2. Both solvers on the recorded problems.
  DualActiveSetSolver fast;
  SlsqpSolver ref;
  std::vector<double> t_fast, t_ref;
  int agree = 0, solved = 0;
  for (const QpProblem& p : problems) {
    QpResult a, b;
    auto t0 = Clock::now();
    QpStatus sa = fast.solve(p, &a);
    auto t1 = Clock::now();
    QpStatus sb = ref.solve(p, &b);
    auto t2 = Clock::now();
    t_fast.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    t_ref.push_back(std::chrono::duration<double, std::micro>(t2 - t1).count());
    if (sa == QpStatus::kSolved && sb == QpStatus::kSolved) {
      ++solved;
      if ((a.x - b.x).norm() <= 1e-6 * (1 + b.x.norm())) ++agree;
    }
  }
  double mf = pct(t_fast, 0.5), ms = pct(t_ref, 0.5);
  std::printf("QP on %zu recorded problems: fast p50 %.1f us (p99 %.1f), SLSQP p50 %.1f us (p99 %.1f): %.0fx faster at the median "
              "(aim >= 10x); %d of %d solved by both agree to 1e-6\n",
              problems.size(), mf, pct(t_fast, 0.99), ms, pct(t_ref, 0.99), ms / mf, agree, solved);

  // 3. Closed loop without any benchmark hooks, then the bare simulator replaying the same
  //    applied inputs from the same reset (identical states and contacts, no controller).
  EpisodeConfig plain;
  plain.task = c.task;
  std::vector<SimInput> inputs;
  plain.on_command = nullptr;
  EpisodeResult clean = runner.run(plain, K);
  Scene& sc = runner.scene("chair", 5.0);
  {
    // Record what the guard applied, by running the episode once more with a tick hook.
    EpisodeConfig rec = plain;
    rec.on_tick = [&](int64_t, const PlanSample&, const Scene& s) {
      SimInput in;
      in.tau = s.state().tau;
      const mjData* d = s.data();
      for (int a = 0; a < 2; ++a) {
        in.finger_width[a] = 2 * d->ctrl[s.model()->nu - 4 + 2 * a];
        in.finger_force[a] = s.model()->actuator_forcerange[2 * (s.model()->nu - 4 + 2 * a) + 1];
      }
      inputs.push_back(in);
    };
    runner.run(rec, K);
  }
  StartState start = sc.standard_start();
  c.task.start.to7(start.object_pose.data());
  sc.reset(start);
  auto t0 = Clock::now();
  for (const SimInput& in : inputs) sc.step(in);
  double bare_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / double(inputs.size());
  double loop_us = clean.wall_s * 1e6 / double(clean.ticks);
  std::printf("closed-loop tick %.1f us vs bare simulator step %.1f us on the same episode: ratio %.2f (aim <= 2); "
              "closed loop %.1fx faster than real time\n",
              loop_us, bare_us, loop_us / bare_us, 1000.0 / loop_us);

  // 4. Replay the episode's states through a fresh controller twice: back to back (caches and
  //    branch predictors warm, the CPU busy) and once per millisecond with the thread asleep in
  //    between (the live controller's pattern: its data leaves the caches while it waits).
  std::vector<ArmStateView> states;
  EpisodeConfig st = plain;
  st.on_tick = [&](int64_t, const PlanSample&, const Scene& s) { states.push_back(view_of(s.state())); };
  sc.reset(start);
  ArmStateView first = view_of(sc.state());
  Plan plan = make_plan(c.task, runner.grasps(), tool_poses(sc.state()), c.timing);
  runner.run(st, K);
  StiffnessPair k{default_stiffness(), default_stiffness()};
  auto replay_with = [&](bool paced, const TaskControllerConfig& cfg) {
    TaskController ctl(runner.model(), cfg);
    ctl.start(plan, first);
    ControlOutput out;
    std::vector<double> us;
    us.reserve(states.size());
    timespec next;
    clock_gettime(CLOCK_MONOTONIC, &next);
    for (const ArmStateView& v : states) {
      if (paced) {
        next.tv_nsec += 1000000;
        if (next.tv_nsec >= 1000000000) next.tv_nsec -= 1000000000, ++next.tv_sec;
        clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
      }
      auto a = Clock::now();
      ctl.step(v, k, &out);
      us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - a).count());
    }
    return us;
  };
  auto replay = [&](bool paced, JointLimitRows rows = JointLimitRows::kPaper) {
    TaskControllerConfig cfg;
    cfg.qp.limit_rows = rows;
    return replay_with(paced, cfg);
  };
  std::vector<double> hot = replay(false), paced = replay(true);
  std::printf("controller tick replayed over %zu states: back to back p50 %.1f us, p99 %.1f us; paced at 1 kHz "
              "(sleeping between ticks) p50 %.1f us, p99 %.1f us: %.2fx at the median, %.2fx at p99\n",
              states.size(), pct(hot, 0.5), pct(hot, 0.99), pct(paced, 0.5), pct(paced, 0.99),
              pct(paced, 0.5) / pct(hot, 0.5), pct(paced, 0.99) / pct(hot, 0.99));

  // 5. Three rounds each, alternating, so a busy neighbour weighs on both alike.
  std::vector<double> paper, braking;
  for (int round = 0; round < 3; ++round) {
    for (double u : replay(false, JointLimitRows::kPaper)) paper.push_back(u);
    for (double u : replay(false, JointLimitRows::kBraking)) braking.push_back(u);
  }
  std::printf("controller tick with the paper's limit rows p50 %.1f us (p99 %.1f), with the braking bounds p50 %.1f us "
              "(p99 %.1f): %.2fx at the median\n",
              pct(paper, 0.5), pct(paper, 0.99), pct(braking, 0.5), pct(braking, 0.99), pct(braking, 0.5) / pct(paper, 0.5));

  // 6. The paper's controller as printed (its rows, one impedance per hand, no stiffness tank)
  //    against the default (braking rows, the cooperative task, the tank, the load fed forward),
  //    alternating rounds.
  //    Issue 28's aim: the default's p99 at most 1.2x the paper controller's.
  TaskControllerConfig as_printed;
  as_printed.qp.limit_rows = JointLimitRows::kPaper;
  as_printed.qp.task_space = TaskSpace::kPerHand;
  as_printed.tank.enabled = false;
  as_printed.load_feedforward = false;
  TaskControllerConfig delayed;  // the default on a loop with a tick of delay: the bandwidth cap on
  delayed.loop_delay_ticks = 1;
  std::vector<double> printed, now, capped;
  for (int round = 0; round < 3; ++round) {
    for (double u : replay_with(false, as_printed)) printed.push_back(u);
    for (double u : replay_with(false, TaskControllerConfig{})) now.push_back(u);
    for (double u : replay_with(false, delayed)) capped.push_back(u);
  }
  std::printf("controller tick, the paper's controller p50 %.1f us (p99 %.1f), the default (braking, cooperative, tank, load) "
              "p50 %.1f us (p99 %.1f): %.2fx at the median, %.2fx at p99 (aim <= 1.2x)\n",
              pct(printed, 0.5), pct(printed, 0.99), pct(now, 0.5), pct(now, 0.99), pct(now, 0.5) / pct(printed, 0.5),
              pct(now, 0.99) / pct(printed, 0.99));
  std::printf("controller tick, the default with a tick of loop delay (its bandwidth cap on) p50 %.1f us (p99 %.1f): "
              "%.2fx the paper's controller at the median, %.2fx at p99 (aim <= 1.2x)\n",
              pct(capped, 0.5), pct(capped, 0.99), pct(capped, 0.5) / pct(printed, 0.5), pct(capped, 0.99) / pct(printed, 0.99));

  // 7. The posture reference's IK, once per episode at the plan's start (grasp_posture.h).
  std::vector<double> ik_us;
  for (int i = 0; i < 20; ++i) {
    auto a = Clock::now();
    const Vector14d q = grasp_posture(runner.model(), plan, first.q);
    ik_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - a).count());
    if (!q.allFinite()) return 1;
  }
  std::printf("grasp posture (IK of both hands' grasp, once per episode): p50 %.0f us, max %.0f us\n", pct(ik_us, 0.5),
              pct(ik_us, 1.0));
  // 8. The carry's posture path, once per episode too (carry_posture.h): 25 knots, both arms.
  const Vector14d grasp = grasp_posture(runner.model(), plan, first.q);
  std::vector<double> carry_us;
  for (int i = 0; i < 20; ++i) {
    CarryPosture carry;
    auto a = Clock::now();
    carry.solve(runner.model(), plan, grasp);
    carry_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - a).count());
    if (carry.empty()) return 1;
  }
  std::printf("carry posture (IK at %d knots of the pick and place, both arms, once per episode): p50 %.0f us, max %.0f us\n",
              CarryPosture::kKnots, pct(carry_us, 0.5), pct(carry_us, 1.0));
  // 9. One knot, as the 1 kHz loop solves them (one a tick over the approach's first ticks), on
  // plans whose path holds a joint on its margin (the monitor, the stockpot) or ends at a knot
  // that is not found (the stool, goal 102): the worst knot bounds those ticks.
  std::vector<double> knot_us;
  const std::pair<const char*, int> hard[] = {{"chair", 1}, {"monitor", 103}, {"stockpot", 102}, {"stool", 102}};
  for (const auto& [object, seed] : hard) {
    Scene& hs = runner.scene(object, 1.0);
    const Plan hp = make_plan(make_task(object, 1.0, seed), runner.grasps(), {}, c.timing);  // the carry needs no start pose
    const Vector14d hg = grasp_posture(runner.model(), hp, hs.standard_start().q);
    for (int i = 0; i < 5; ++i) {
      CarryPosture carry;
      carry.begin(runner.model(), hp, hg);
      while (!carry.complete()) {
        auto a = Clock::now();
        carry.solve_next();
        knot_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - a).count());
      }
    }
  }
  std::printf("carry knot (one a tick; chair 1, monitor 103, stockpot 102, stool 102): p50 %.0f us, p99 %.0f us, max %.0f us\n",
              pct(knot_us, 0.5), pct(knot_us, 0.99), pct(knot_us, 1.0));
  return 0;
}
