// train: PPO for the stiffness policy (env/trainer.h), with a progress bar, a checkpoint after
// every update that --resume continues from, and a CSV learning log.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "policy/stiffness_source.h"
#include "env/trainer.h"
#include "node/flags.h"

using namespace davil;

int main(int argc, char** argv) {
  Flags flags("train", "Trains a stiffness policy with PPO in one process (no LCM).");
  flags.add("object", "chair", "object, or 'all' (then the mass is 1 kg unless --mass says otherwise)");
  flags.add("mass", "", "training masses, kg, comma list (default 0.5,1,2.5,5; 'all' objects: 1)");
  flags.add("law", "qp", "control law in the loop: qp (Ours) | ic (RL+IC)");
  flags.add("condition", "ideal", "ideal | real");
  flags.add("steps", "100000", "policy decisions to train for");
  flags.add("seed", "1", "seed of the whole run");
  flags.add("out", "", "the policy file to write (required); the checkpoint, log and manifest go next to it");
  flags.add_bool("no-ema", "the ablation: train without the EMA term");
  flags.add("resume", "", "continue the run this checkpoint belongs to");
  flags.add("config", "", "training config (default policies/ppo.conf)");
  flags.add("jobs", "2", "episodes at a time");
  flags.add("eval-every", "10", "updates between validation scores (0: never)");
  flags.add("validate-k", "", "instead of training: print the mean tracking error of this fixed K (kx,ky,kz,kphi,ktheta,kpsi) on the run's validation goals (the config's validation_goals), the goals the log's eval_tracking scores, and exit");
  flags.add("until-plateau", "0", "stop before --steps once validation tracking has not improved by this fraction (env/plateau.h: the config's plateau_window; 0: off)");
  int code = 0;
  if (!flags.parse(argc, argv, &code)) return code;
  try {
    TrainOptions o;
    o.object = flags.str("object");
    std::stringstream ms(flags.str("mass"));
    for (std::string c; std::getline(ms, c, ',');) {
      char* end = nullptr;
      double m = std::strtod(c.c_str(), &end);
      if (c.empty() || *end || !(m > 0)) throw std::invalid_argument("--mass: '" + c + "' is not a positive number");
      o.masses.push_back(m);
    }
    o.law = flags.str("law");
    o.condition = flags.str("condition");
    o.steps = flags.integer("steps", 1, int64_t(1) << 40);
    o.seed = uint64_t(flags.integer("seed"));
    o.no_ema = flags.on("no-ema");
    o.jobs = int(flags.integer("jobs", 1, 256));
    o.eval_every = int(flags.integer("eval-every"));
    o.until_plateau = flags.num("until-plateau", 0, 1);
    o.config_path = flags.str("config");
    if (!flags.str("validate-k").empty()) {
      // The same options as a training run, so the same goals; nothing is written.
      Trainer trainer(o, TrainPaths{}, "");
      const Vector6d k = parse_stiffness(flags.str("validate-k"));
      std::printf("validation tracking: %.6f m (%s %s, K %s, %d goals)\n",
                  trainer.validation_tracking(StiffnessChoice::fixed(k)), o.object.c_str(), o.condition.c_str(),
                  flags.str("validate-k").c_str(), trainer.validation_goals());
      return 0;
    }
    if (flags.str("out").empty()) throw std::invalid_argument("--out FILE is required");
    // The command that makes this policy from scratch: a resumed run is the same run, so the
    // recorded command leaves --resume out.
    o.command = "build/tools/train";
    for (int i = 1; i < argc; ++i) {
      std::string a = argv[i];
      if (a == "--resume") {
        ++i;
        continue;
      }
      if (a.rfind("--resume=", 0) == 0) continue;
      o.command += " " + a;
    }
    TrainPaths paths = TrainPaths::for_output(flags.str("out"));
    Trainer trainer(o, paths, flags.str("resume"));
    const bool tty = isatty(2);
    UpdateRow last = trainer.run([&](const UpdateRow& r) {
      double frac = std::min(1.0, double(r.env_steps) / double(o.steps));
      double left = r.steps_per_s > 0 ? double(o.steps - r.env_steps) / r.steps_per_s : 0;
      char bar[21];
      for (int i = 0; i < 20; ++i) bar[i] = i < int(frac * 20) ? '#' : '.';
      bar[20] = 0;
      char eval[80] = "";
      if (!std::isnan(r.eval_tracking))
        std::snprintf(eval, sizeof eval, "  validation %.4f m (OIC %.4f m)", r.eval_tracking, r.oic_tracking);
      std::fprintf(stderr, "%s[%s] %lld/%lld steps  %.0f steps/s  return %.1f  tracking %.4f m  %lldm%02llds left%s%s",
                   tty ? "\r" : "", bar, (long long)r.env_steps, (long long)o.steps, r.steps_per_s, r.mean_return,
                   r.tracking_error, (long long)(left / 60), (long long)std::fmod(left, 60), eval, tty ? "   " : "\n");
    });
    if (tty) std::fprintf(stderr, "\n");
    std::printf("trained %lld updates, %lld steps in %.0f s: %s (checkpoint %s, log %s)\n", (long long)last.update,
                (long long)last.env_steps, last.wall_s, paths.policy.c_str(), paths.checkpoint.c_str(), paths.log.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "train: %s\n", e.what());
    return 2;
  }
}
