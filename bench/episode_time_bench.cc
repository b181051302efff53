// Where an evaluation episode's time goes inside MuJoCo (its own stage timers, mjcb_time) and
// around it (control law, the rest), for the chair at 5 kg with a fixed K; plus the solver's
// iterations and contacts per step, which set the constraint stage's cost.
// usage: episode_time_bench [episodes] [object] [mass]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <utility>

#include "env/episode_runner.h"
#include "env/workspace.h"

using namespace davil;
using Clock = std::chrono::steady_clock;

static mjtNum now_us() {
  return mjtNum(std::chrono::duration<double, std::micro>(Clock::now().time_since_epoch()).count());
}

int main(int argc, char** argv) {
  const int episodes = argc > 1 ? std::atoi(argv[1]) : 3;
  const std::string object = argc > 2 ? argv[2] : "chair";
  const double mass = argc > 3 ? std::atof(argv[3]) : 5.0;
  mjcb_time = now_us;
  EpisodeRunner runner;
  double wall_us = 0, law_us = 0, iters = 0, contacts = 0;
  int64_t ticks = 0;
  double stage[mjNTIMER] = {0};
  std::map<std::pair<std::string, std::string>, double> pairs;
  for (int e = 0; e < episodes; ++e) {
    EpisodeConfig c;
    c.task = make_task(object, mass, 100 + e);
    Clock::time_point law0;
    c.input_hook = [&](ControlInput&) { law0 = Clock::now(); };
    c.on_controller = [&](TaskController&) {
      law_us += std::chrono::duration<double, std::micro>(Clock::now() - law0).count();
    };
    c.on_tick = [&](int64_t, const PlanSample&, const Scene& s) {
      iters += s.data()->solver_iter;
      contacts += s.data()->ncon;
      // Which bodies touch, to tell the contacts the task needs from ones it pays for in vain.
      for (int i = 0; i < s.data()->ncon; ++i) {
        const mjModel* m = s.model();
        const int b1 = m->geom_bodyid[s.data()->contact[i].geom1], b2 = m->geom_bodyid[s.data()->contact[i].geom2];
        ++pairs[{mj_id2name(m, mjOBJ_BODY, std::min(b1, b2)) ?: "world", mj_id2name(m, mjOBJ_BODY, std::max(b1, b2)) ?: "world"}];
      }
    };
    FixedStiffness k(default_stiffness());
    Scene& scene = runner.scene(object, mass);
    for (int t = 0; t < mjNTIMER; ++t) scene.data()->timer[t].duration = 0, scene.data()->timer[t].number = 0;
    auto t0 = Clock::now();
    EpisodeResult r = runner.run(c, k);
    wall_us += std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
    ticks += r.ticks;
    for (int t = 0; t < mjNTIMER; ++t) stage[t] += runner.scene(object, mass).data()->timer[t].duration;
  }
  const char* names[mjNTIMER] = {"step", "forward", "inverse", "position", "velocity", "actuation", "acceleration",
                                 "constraint", "pos_kinematics", "pos_inertia", "pos_collision", "pos_make", "pos_project"};
  std::printf("%s %.1f kg, %d episodes, %.3f s wall per episode, %lld ticks each\n", object.c_str(), mass, episodes,
              wall_us / episodes / 1e6, (long long)(ticks / episodes));
  std::printf("  control law            %6.1f %%  %7.1f us per tick\n", 100 * law_us / wall_us, law_us / ticks);
  for (int t = 0; t < mjNTIMER; ++t)
    if (stage[t] > 0)
      std::printf("  mujoco %-15s %6.1f %%  %7.1f us per tick\n", names[t], 100 * stage[t] / wall_us, stage[t] / ticks);
  std::printf("  solver iterations %.1f, contacts %.1f per step\n", iters / ticks, contacts / ticks);
  std::printf("  contacts per step by body pair:\n");
  for (const auto& [bodies, n] : pairs)
    std::printf("    %-14s %-14s %6.2f\n", bodies.first.c_str(), bodies.second.c_str(), n / ticks);
  return 0;
}
