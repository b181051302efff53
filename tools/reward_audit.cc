// reward_audit: would PPO's own objective prefer a constant K to the trained policy? Each source
// - the policy greedy (as evaluated), the policy sampled (as trained), and each --k - runs the
// same goals under training's rules (the episode ends at a drop) and is scored with the
// policy's own reward config, term by term (env/scored_stiffness.h). If a constant scores a
// higher return than the policy, PPO stopped short of it (the prior, the exploration); if lower,
// the reward itself prefers what the policy learned, whatever the tracking says.
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "env/episode_runner.h"
#include "env/ordered_pool.h"
#include "env/policy_stiffness.h"
#include "env/scored_stiffness.h"
#include "env/trainer.h"
#include "env/workspace.h"
#include "node/flags.h"
#include "policy/train_config.h"

using namespace davil;

namespace {

struct Source {
  std::string name;
  bool policy = false, greedy = true;
  Vector6d k = Vector6d::Zero();
};

struct Score {
  RewardTerms terms;
  double ret = 0, tracking = 0;
  bool dropped = false;
  int64_t infeasible = 0, ticks = 0;
};

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string cell;
  while (std::getline(ss, cell, sep))
    if (!cell.empty()) out.push_back(cell);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  Flags flags("reward_audit", "Scores a trained policy and constant K values with the policy's own training reward on the same goals.");
  flags.add("policy", "", "the trained policy file (its config gives the reward, the rate and the law's K bins)");
  flags.add("prior", "", "instead of --policy: the untrained first policy of this training config (seed 1), as a run starts");
  flags.add("step-bins", "", "what if: the policy's stiffness_step_bins replaced by this (0: no limit)");
  flags.add("object", "chair", "object");
  flags.add("condition", "ideal", "ideal | real");
  flags.add("law", "qp", "control law the policy was trained with: qp | ic");
  flags.add("k", "", "constant K values to score, ';'-separated, each kx,ky,kz,kphi,ktheta,kpsi");
  flags.add("mass", "0.5,1,2.5,5", "kg, a comma list (training's masses by default)");
  flags.add("episodes", "13", "goals per mass (goal i from seed + i)");
  flags.add("seed", "5001", "first seed (5001: the held-out goals)");
  flags.add("jobs", "1", "episodes run at the same time (threads)");
  flags.add("csv", "", "also append one row per source to this CSV (header written when new)");
  int code = 0;
  if (!flags.parse(argc, argv, &code)) return code;
  try {
    if (flags.str("policy").empty() == flags.str("prior").empty())
      throw std::invalid_argument("give --policy FILE or --prior CONFIG: its config is the reward to score with");
    const std::string what = flags.str("policy").empty() ? flags.str("prior") + " (untrained, seed 1)" : flags.str("policy");
    Policy policy = flags.str("policy").empty() ? Policy(new_policy_file(TrainConfig::load(flags.str("prior")), 1)) : Policy::load(flags.str("policy"));
    if (!flags.str("step-bins").empty()) policy.set_step_bins(int(flags.integer("step-bins", 0, 20)));
    const TrainConfig cfg = TrainConfig::parse(policy.file().config_text, what + " (its config)");
    const ArmCondition condition = ArmCondition::by_name(flags.str("condition"));
    const std::string object = flags.str("object"), law = flags.str("law");
    const auto boxes = load_workspace(default_workspace_path());
    if (!boxes.count(object)) throw std::invalid_argument("object '" + object + "' has no workspace");
    std::vector<double> masses;
    for (const std::string& m : split(flags.str("mass"), ',')) masses.push_back(std::stod(m));
    if (masses.empty()) throw std::invalid_argument("--mass: no mass given");
    for (double m : masses) Scene({default_models_dir(), object, m});  // bad object or mass: fail before any thread
    std::vector<Source> sources = {{"policy greedy", true, true, {}}, {"policy sampled", true, false, {}}};
    for (const std::string& k : split(flags.str("k"), ';')) {
      std::string name = "K " + k;
      std::replace(name.begin(), name.end(), ',', '/');  // a CSV cell
      sources.push_back({name, false, true, parse_stiffness(k)});
    }
    const int64_t goals = flags.integer("episodes", 1, 100000), seed0 = flags.integer("seed");
    struct Job {
      size_t source;
      double mass;
      int64_t seed;
    };
    std::vector<Job> jobs;
    for (size_t s = 0; s < sources.size(); ++s)
      for (double m : masses)
        for (int64_t g = 0; g < goals; ++g) jobs.push_back({s, m, seed0 + g});
    struct Worker {
      EpisodeRunner runner;
      Workspace ws;
    };
    std::vector<Score> scores(jobs.size());
    run_in_order(
        jobs.size(), int(flags.integer("jobs", 1, 256)), [] { return std::make_unique<Worker>(); },
        [&](std::unique_ptr<Worker>& w, size_t j) {
          const Job& job = jobs[j];
          const Source& src = sources[job.source];
          EpisodeConfig c;
          c.task = make_task(w->ws, boxes.at(object), object, job.mass, job.seed, 0);
          c.condition = condition;
          c.controller.law = law;
          c.stop_when_dropped = true;  // training's rule
          std::unique_ptr<StiffnessSource> inner;
          if (src.policy) inner = std::make_unique<PolicyStiffness>(policy, src.greedy);
          else inner = std::make_unique<FixedStiffness>(src.k);
          ScoredStiffness scored(*inner, cfg.reward, policy.clock());
          EpisodeResult r = w->runner.run(c, scored);
          scored.finish(r.metrics);
          Score s;
          s.terms = scored.reward();
          s.ret = s.terms.total();
          s.tracking = r.metrics.tracking_error();
          s.dropped = r.metrics.dropped();
          s.infeasible = r.metrics.infeasible_ticks();
          s.ticks = r.metrics.ticks();
          return s;
        },
        [&](size_t j, const Score& s) { scores[j] = s; });
    const size_t per = masses.size() * size_t(goals);
    std::printf("%s, %s, %s condition, %zu goals (%zu masses x %lld from seed %lld); reward of %s\n", object.c_str(), law.c_str(),
                condition.name.c_str(), per, masses.size(), (long long)goals, (long long)seed0, what.c_str());
    std::printf("step limit: %d bins per decision (0: none)\n", policy.step_bins());
    std::printf("%-44s %8s %7s %7s %8s %7s %7s %6s %6s %6s | %9s %5s %7s %s\n", "source", "return", "object", "ee", "progress",
                "infeas", "intern", "ema", "goal", "drop", "tracking", "drops", "infeas%", "return > greedy policy's on");
    std::FILE* csv = nullptr;
    if (!flags.str("csv").empty()) {
      const bool fresh = !std::ifstream(flags.str("csv")).good();
      csv = std::fopen(flags.str("csv").c_str(), "a");
      if (!csv) throw std::runtime_error("cannot open --csv '" + flags.str("csv") + "' for appending");
      if (fresh)
        std::fprintf(csv, "object,condition,law,policy,step_bins,source,goals,return,r_object,r_ee,r_progress,r_infeasible,r_internal,"
                          "r_ema,r_goal,r_drop,tracking_error,drops,infeasible_fraction,return_above_greedy\n");
    }
    for (size_t s = 0; s < sources.size(); ++s) {
      RewardTerms t;
      double ret = 0, tracking = 0, infeas = 0;
      int drops = 0, above = 0;
      for (size_t i = 0; i < per; ++i) {
        const Score& x = scores[s * per + i];
        t += x.terms;
        ret += x.ret;
        tracking += x.tracking;
        infeas += double(x.infeasible) / double(std::max<int64_t>(1, x.ticks));
        drops += x.dropped;
        above += x.ret > scores[i].ret;
      }
      const double n = double(per);
      std::printf("%-44s %8.2f %7.2f %7.2f %8.2f %7.2f %7.2f %6.2f %6.2f %6.2f | %9.5f %5d %6.2f%% %d of %zu\n", sources[s].name.c_str(),
                  ret / n, t.object / n, t.ee / n, t.progress / n, t.infeasible / n, t.internal / n, t.ema / n, t.goal / n, t.drop / n,
                  tracking / n, drops, 100 * infeas / n, above, per);
      if (csv)
        std::fprintf(csv, "%s,%s,%s,%s,%d,%s,%zu,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.6f,%d,%.6f,%d\n", object.c_str(),
                     condition.name.c_str(), law.c_str(), what.c_str(), policy.step_bins(), sources[s].name.c_str(), per, ret / n, t.object / n,
                     t.ee / n, t.progress / n, t.infeasible / n, t.internal / n, t.ema / n, t.goal / n, t.drop / n, tracking / n, drops,
                     infeas / n, above);
    }
    if (csv) std::fclose(csv);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "reward_audit: %s\n", e.what());
    return 2;
  }
}
