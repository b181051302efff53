// Where a training episode's time goes, and what one policy decision costs.
//   decision : Policy::decide (observation + normalise + network + bins), batch 1, p50/p99
//   episode  : one training episode (sampled K, the QP in the loop), split into the control
//              law, the policy's decisions and the rest (simulator step, driver guard, plan)
//   update   : one PPO update (epochs x minibatches) on a batch of the config's size
// and the training throughput those imply on `jobs` cores. usage: learning_bench [episodes] [jobs]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "env/rollout_recorder.h"
#include "env/policy_stiffness.h"
#include "env/trainer.h"
#include "env/workspace.h"

using namespace davil;
using Clock = std::chrono::steady_clock;

static double us_since(Clock::time_point t) { return std::chrono::duration<double, std::micro>(Clock::now() - t).count(); }

int main(int argc, char** argv) {
  const int episodes = argc > 1 ? std::atoi(argv[1]) : 3;
  const int jobs = argc > 2 ? std::atoi(argv[2]) : 2;
  TrainConfig cfg = TrainConfig::load(default_train_config_path());
  rl::PolicyFile f = new_policy_file(cfg, 1);
  f.kind = "policy";
  Policy policy(f);

  // A real state and plan to decide from.
  EpisodeRunner runner;
  Task task = make_task("chair", 5.0, 3);
  ArmStateView state;
  const TaskController* ctl_seen = nullptr;
  struct Grab : StiffnessSource {
    ArmStateView* s;
    const TaskController** c;
    Plan plan;
    void reset(uint64_t) override {}
    StiffnessPair at(int64_t) override { return {default_stiffness(), default_stiffness()}; }
    StiffnessPair decide(const ArmStateView& v, const TaskController& ctl) override {
      if (v.tick == 4000) {
        *s = v;
        plan = ctl.plan();
      }
      *c = &ctl;
      return at(0);
    }
  } grab;
  grab.s = &state;
  grab.c = &ctl_seen;
  EpisodeConfig ec;
  ec.task = task;
  runner.run(ec, grab);

  std::mt19937_64 rng(1);
  Eigen::VectorXd obs;
  std::vector<double> t;
  Vector6d kp = policy.initial_k();
  for (int i = 0; i < 20000; ++i) {
    auto t0 = Clock::now();
    PolicyDecision d = policy.decide(state, grab.plan, kp, i % 194, rng, i % 2, &obs);
    t.push_back(us_since(t0));
    kp = d.k;
  }
  std::sort(t.begin(), t.end());
  std::printf("decision (Policy::decide, batch 1): p50 %.1f us, p99 %.1f us, max %.1f us over %zu\n", t[t.size() / 2],
              t[t.size() * 99 / 100], t.back(), t.size());

  // Training episodes, profiled.
  double law_us = 0, decide_us = 0, wall_us = 0;
  int64_t ticks = 0, decisions = 0;
  rl::Rollout rollout;
  std::vector<Eigen::VectorXd> raw;
  for (int e = 0; e < episodes; ++e) {
    PolicyStiffness src(policy, false);
    RolloutRecorder recorder(cfg.reward, policy.period_ticks(), &rollout, &raw);
    src.observe(&recorder);
    EpisodeConfig c;
    c.task = make_task("chair", 5.0, 100 + e);
    c.stop_when_dropped = true;
    Clock::time_point law0;
    c.input_hook = [&](ControlInput&) { law0 = Clock::now(); };
    c.on_controller = [&](TaskController&) { law_us += us_since(law0); };
    struct Timed : StiffnessSource {
      PolicyStiffness* inner;
      double* us;
      int64_t* n;
      void reset(uint64_t s) override { inner->reset(s); }
      StiffnessPair at(int64_t k) override { return inner->at(k); }
      StiffnessPair decide(const ArmStateView& v, const TaskController& ctl) override {
        auto t0 = Clock::now();
        StiffnessPair k = inner->decide(v, ctl);
        if (v.tick % 50 == 0) {
          *us += us_since(t0);
          ++*n;
        }
        return k;
      }
    } timed;
    timed.inner = &src;
    timed.us = &decide_us;
    timed.n = &decisions;
    auto t0 = Clock::now();
    EpisodeResult r = runner.run(c, timed);
    wall_us += us_since(t0);
    ticks += r.ticks;
  }
  const double rest = wall_us - law_us - decide_us;
  std::printf("episode (chair 5 kg, training): %.3f s wall per episode, %lld ticks, %lld decisions\n", wall_us / episodes / 1e6,
              (long long)(ticks / episodes), (long long)(decisions / episodes));
  std::printf("  control law (QP)          %6.1f %%  %.1f us per tick\n", 100 * law_us / wall_us, law_us / double(ticks));
  std::printf("  policy decisions          %6.1f %%  %.1f us per decision\n", 100 * decide_us / wall_us, decide_us / double(decisions));
  std::printf("  simulator, guard, plan    %6.1f %%  %.1f us per tick\n", 100 * rest / wall_us, rest / double(ticks));

  // One PPO update on a batch of the config's size, from the rollout's observations.
  rl::Rollout batch;
  const size_t want = size_t(cfg.episodes_per_update) * 194;
  while (batch.size() < want) batch.append(rollout);
  rl::Adam adam;
  auto t1 = Clock::now();
  rl::ppo_update(f.net, adam, batch, cfg.ppo, 5);
  const double update_us = us_since(t1);
  const double per_decision_episode = wall_us / double(decisions);
  std::printf("update (PPO, %zu samples, %d epochs, minibatch %d): %.0f ms, %.1f us per sample\n", batch.size(), cfg.ppo.epochs,
              cfg.ppo.minibatch, update_us / 1e3, update_us / double(batch.size()));
  const double per_step = per_decision_episode / jobs + update_us / double(batch.size());
  std::printf("training on %d cores: %.0f decisions/s (rollouts %.0f %%, update %.0f %% of the time)\n", jobs, 1e6 / per_step,
              100 * per_decision_episode / jobs / per_step, 100 * (update_us / double(batch.size())) / per_step);
  return 0;
}
