// run_episodes: in-process pick-and-place episodes (no LCM), one line per episode.
#include <cstdio>

#include "controller/episode_runner.h"
#include "node/flags.h"

using namespace davil;

int main(int argc, char** argv) {
  Flags flags("run_episodes", "Runs pick-and-place episodes in one process and prints their metrics.");
  flags.add("object", "chair", "object, or 'all'");
  flags.add("mass", "1", "kg: 0.5, 1, 2.5, 5, or 'all'");
  flags.add("law", "qp", "control law: qp | ic");
  flags.add("solver", "dual", "QP solver: dual | slsqp");
  flags.add("k", "", "fixed stiffness kx,ky,kz,kphi,ktheta,kpsi (default: the controller default)");
  flags.add("k-source", "fixed", "fixed (--k) or uniform (OIC: each axis drawn per episode from 20..2x default in steps of 20)");
  flags.add("episodes", "1", "episodes per object and mass (goal i from seed + i)");
  flags.add("seed", "1", "first seed");
  flags.add("grasp", "0", "grasp pair");
  int code = 0;
  if (!flags.parse(argc, argv, &code)) return code;
  try {
    EpisodeRunner runner;
    std::vector<std::string> objects = flags.str("object") == "all" ? runner.grasps().objects()
                                                                     : std::vector<std::string>{flags.str("object")};
    std::vector<double> masses = flags.str("mass") == "all" ? object_masses() : std::vector<double>{flags.num("mass")};
    FixedStiffness fixed(flags.str("k").empty() ? default_stiffness() : parse_stiffness(flags.str("k")));
    UniformStiffness uniform = oic_stiffness();
    if (flags.str("k-source") != "fixed" && flags.str("k-source") != "uniform")
      throw std::invalid_argument("--k-source must be fixed or uniform, not '" + flags.str("k-source") + "'");
    StiffnessSource& K = flags.str("k-source") == "fixed" ? static_cast<StiffnessSource&>(fixed) : uniform;
    for (const auto& o : objects)
      for (double m : masses)
        for (int64_t i = 0; i < flags.integer("episodes"); ++i) {
          EpisodeConfig c;
          c.task = make_task(runner.scene(o, m), flags.integer("seed") + i, int(flags.integer("grasp")));
          c.controller.law = flags.str("law");
          c.controller.solver = flags.str("solver");
          EpisodeResult r = runner.run(c, K);
          std::printf("%-8s %3.1f kg seed %3lld: tracking %.4f m, ee %.4f/%.4f m, max %.4f m, goal %.4f m, %s%s, infeasible %lld, qp %.1f/%.1f us, %.2f s wall\n",
                      o.c_str(), m, (long long)c.task.seed, r.metrics.tracking_error(), r.metrics.ee_error(0),
                      r.metrics.ee_error(1), r.metrics.max_object_error(), r.metrics.final_goal_error(),
                      r.metrics.success() ? "success" : "FAIL", r.metrics.dropped() ? " dropped" : "",
                      (long long)r.metrics.infeasible_ticks(), r.qp_solve_us_mean, r.qp_solve_us_max, r.wall_s);
          std::fflush(stdout);
        }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "run_episodes: %s\n", e.what());
    return 2;
  }
  return 0;
}
