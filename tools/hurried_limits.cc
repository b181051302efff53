// hurried_limits: a plan made faster than the arms can follow, at a stiff K, per object and goal,
// with the paper's joint limit rows and with the braking bounds: each episode's worst joint
// position, velocity and torque against the limits (docs/controller.md).
#include <cstdio>

#include "env/limit_probe.h"
#include "env/workspace.h"
#include "trajectory/grasp_table.h"
#include "node/flags.h"

using namespace davil;

int main(int argc, char** argv) {
  Flags flags("hurried_limits", "Runs hurried stiff episodes with both joint limit rows and prints how close each came to the limits.");
  flags.add("object", "all", "object, or 'all'");
  flags.add("mass", "5", "kg");
  flags.add("seeds", "4", "goals 1..N per object");
  flags.add("hurry", "1.5", "every stage of the plan in 1/this of its time");
  flags.add("condition", "ideal", "ideal | real (friction, state noise, one tick of delay)");
  flags.add("k", "100000,100000,100000,10000,10000,10000", "fixed stiffness kx,ky,kz,kphi,ktheta,kpsi");
  int code = 0;
  if (!flags.parse(argc, argv, &code)) return code;
  try {
    const std::vector<std::string> objects =
        flags.str("object") == "all" ? GraspTable::load(GraspTable::default_path()).objects() : std::vector<std::string>{flags.str("object")};
    const double mass = flags.num("mass", 0.01, 20), f = flags.num("hurry", 0.1, 10);
    const int seeds = int(flags.integer("seeds", 1, 1000));
    FixedStiffness K(parse_stiffness(flags.str("k")));
    const ArmCondition condition = ArmCondition::by_name(flags.str("condition"));
    EpisodeRunner runner;
    int kept[2] = {0, 0}, n = 0;
    std::printf("%-9s %4s | %-7s %10s %9s %9s %6s | %-7s %10s %9s %9s %6s\n", "object", "seed", "rows", "q past", "qd over",
                "tau over", "drop", "rows", "q past", "qd over", "tau over", "drop");
    for (const std::string& o : objects) {
      for (int s = 1; s <= seeds; ++s) {
        std::printf("%-9s %4d", o.c_str(), s);
        for (int r = 0; r < 2; ++r) {
          EpisodeConfig c;
          c.task = make_task(o, mass, s);
          c.condition = condition;
          c.controller.qp.limit_rows = r == 0 ? JointLimitRows::kPaper : JointLimitRows::kBraking;
          hurry(&c.timing, f);
          LimitProbe probe(runner.model(), &c);
          const LimitReport& l = probe.finish(runner.run(c, K));
          const bool within = l.worst_q < 1e-6 && l.worst_qd < 1e-6 && l.worst_tau < 1e-9;
          kept[r] += within;
          std::printf(" | %-7s %10.2e %9.2e %9.2e %6s", r == 0 ? "paper" : "braking", l.worst_q, l.worst_qd, l.worst_tau,
                      l.dropped ? "yes" : "no");
        }
        std::printf("\n");
        ++n;
      }
    }
    std::printf("every limit kept (q, qd within 1e-6, tau within 1e-9) in %d of %d episodes with the paper's rows, %d of %d "
                "with the braking bounds\n", kept[0], n, kept[1], n);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hurried_limits: %s\n", e.what());
    return 2;
  }
  return 0;
}
