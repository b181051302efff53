// run_episodes: in-process pick-and-place episodes (no LCM), one line per episode, in order,
// then a summary; --csv appends one row per episode (env/episode_csv.h) and --resume skips the
// episodes a CSV already holds, so a killed sweep continues where it stopped. --jobs N runs N
// episodes at a time, each worker with its own scene and model (episodes are independent and
// deterministic, so the lines and rows do not depend on N).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>

#include "env/episode_csv.h"
#include "env/episode_runner.h"
#include "env/ordered_pool.h"
#include "env/policy_stiffness.h"
#include "env/stiffness_choice.h"
#include "env/tick_trace.h"
#include "env/workspace.h"
#include "node/flags.h"

using namespace davil;

namespace {
struct Job {
  std::string object;
  double mass;
  int64_t seed;
};

std::vector<double> parse_masses(const std::string& text) {
  if (text == "all") return object_masses();
  std::vector<double> out;
  std::stringstream ss(text);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    char* end = nullptr;
    double v = std::strtod(cell.c_str(), &end);
    if (cell.empty() || *end != '\0') throw std::invalid_argument("--mass: '" + cell + "' is not a number");
    out.push_back(v);
  }
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  Flags flags("run_episodes", "Runs pick-and-place episodes in one process and prints their metrics.");
  flags.add("object", "chair", "object, or 'all'");
  flags.add("mass", "1", "kg: 0.5, 1, 2.5, 5, a comma list, or 'all'");
  flags.add("law", "qp", "control law: qp | ic (conventional impedance) | ic-osc (impedance with operational-space damping)");
  flags.add("solver", "dual", "QP solver: dual | slsqp");
  flags.add("task-space", "cooperative", "QP impedance task while the object is held: per-hand (the paper's, one impedance per hand) | cooperative (K on the object's motion, a soft capped impedance between the hands: docs/controller.md)");
  flags.add("load-feedforward", "on", "every law: on feeds the plan's object weight forward while it is carried, half at each hand (a payload in the gravity model, as libfranka's setLoad; docs/controller.md) | off (the paper's: the impedance carries it by deflection)");
  flags.add("posture", "plan", "QP law's posture reference: plan (the grasp's posture on the approach, 0.05 rad inside the joint limits, then the postures along the plan's path to the goal's: docs/controller.md) | grasp (the grasp's, then the posture at contact held) | start (the episode's first posture, then the contact's)");
  flags.add("stiffness-tank", "on", "on: K changes are paid from an energy tank per arm, so no K stream injects energy beyond its budget (docs/controller.md) | off (the paper's controller)");
  flags.add("bandwidth", "auto", "rad/s: the QP law scales K down until the impedance's fastest mode is at most this (docs/controller.md) | auto (160 with the real condition's tick of delay, none in the ideal one) | off");
  flags.add("limit-rows", "braking", "QP joint limit rows: paper (one step/horizon ahead) | braking (plus each joint's braking bounds and the torque rate: docs/controller.md)");
  flags.add("condition", "ideal", "ideal (the paper's simulation) | real (friction, state noise, one tick of delay)");
  flags.add("k", "", "fixed stiffness kx,ky,kz,kphi,ktheta,kpsi (default: the controller default)");
  flags.add("k-source", "fixed", "fixed (--k) or uniform (OIC: each axis drawn per episode, uniformly over the policy's bins: 100..25600 N/m, 20..2560 Nm/rad)");
  flags.add("policy", "", "a trained policy file: K from the learned policy (greedy: each axis' most likely bin), instead of --k-source");
  flags.add("k-trace", "", "with --policy: append every decision (object, mass, seed, tick, stage, K) to this CSV");
  flags.add("trace", "", "append every tick of every episode (stage, K, torques, object error: env/tick_trace.h) to this CSV");
  flags.add("episodes", "1", "episodes per object and mass (goal i from seed + i)");
  flags.add("seed", "1", "first seed");
  flags.add("grasp", "0", "grasp pair");
  flags.add("jobs", "1", "episodes run at the same time (threads)");
  flags.add("csv", "", "append one row per episode to this CSV (header written when new)");
  flags.add_bool("resume", "skip the episodes the --csv file already holds");
  flags.add("method", "", "method column of the CSV (default: qp, oic, ic or ic-osc)");
  flags.add("workspace", default_workspace_path(), "measured goal workspace (build/tools/measure_workspace)");
  int code = 0;
  if (!flags.parse(argc, argv, &code)) return code;
  try {
    const std::string law = flags.str("law");
    const StiffnessChoice::Kind ksrc = StiffnessChoice::parse_kind(flags.str("k-source"));
    const Vector6d k = flags.str("k").empty() ? default_stiffness() : parse_stiffness(flags.str("k"));
    const ArmCondition condition = ArmCondition::by_name(flags.str("condition"));
    const int jobs = int(flags.integer("jobs", 1, 256));
    const int64_t episodes = flags.integer("episodes", 1, 1000000);
    const std::string policy_path = flags.str("policy");
    std::unique_ptr<Policy> policy;
    if (!policy_path.empty()) policy = std::make_unique<Policy>(Policy::load(policy_path));  // refused here, naming the mismatch
    const std::string method = !flags.str("method").empty() ? flags.str("method")
                               : policy                     ? (law == "qp" ? "ours" : "rl+" + law)
                               : ksrc == StiffnessChoice::Kind::kUniform ? "oic"
                                                            : law;
    // A CSV cell: a comma or a line break would shift every later column of the row.
    if (method.find_first_of(",\n\r\"") != std::string::npos)
      throw std::invalid_argument("--method '" + method + "': a method name may not hold a comma, quote or line break (it is a CSV cell)");
    const auto boxes = load_workspace(flags.str("workspace"));
    std::vector<std::string> objects = flags.str("object") == "all" ? GraspTable::load(GraspTable::default_path()).objects()
                                                                     : std::vector<std::string>{flags.str("object")};
    std::vector<double> masses = parse_masses(flags.str("mass"));
    for (const auto& o : objects) {
      if (!boxes.count(o)) throw std::invalid_argument("object '" + o + "' has no workspace in " + flags.str("workspace"));
      for (double m : masses) Scene({default_models_dir(), o, m});  // bad object or mass: fail before any thread
    }
    {
      TaskControllerConfig probe;
      probe.law = law;
      probe.solver = flags.str("solver");
      probe.qp.limit_rows = parse_limit_rows(flags.str("limit-rows"));
      probe.qp.task_space = parse_task_space(flags.str("task-space"));
      flags.on_off("stiffness-tank");
      parse_posture(flags.str("posture"));
      flags.on_off("load-feedforward");
      parse_bandwidth(flags.str("bandwidth"));
      DualArmModel model;
      make_control_law(model, probe);  // bad law or solver: fail now
    }
    const std::string csv = flags.str("csv");
    // An existing file must be an episode CSV of this version (read_episode_csv throws
    // otherwise), whether or not it is resumed from.
    const bool fresh = csv.empty() || !std::ifstream(csv).good();
    std::set<std::string> done;
    if (!fresh)
      for (const auto& r : read_episode_csv(csv))
        if (flags.on("resume")) done.insert(r.key());
    std::vector<Job> list;
    size_t skipped = 0;
    for (const auto& o : objects)
      for (double m : masses)
        for (int64_t i = 0; i < episodes; ++i) {
          EpisodeRow key;
          key.method = method;
          key.object = o;
          key.mass = m;
          key.condition = condition.name;
          key.seed = flags.integer("seed") + i;
          key.grasp = int(flags.integer("grasp"));
          if (done.count(key.key())) ++skipped;
          else list.push_back({o, m, flags.integer("seed") + i});
        }
    std::FILE* out = nullptr;
    if (!csv.empty()) {
      if (!fresh) drop_partial_line(csv);  // a run killed mid-write: append after whole rows only
      out = std::fopen(csv.c_str(), "a");
      if (!out) throw std::runtime_error("cannot open --csv '" + csv + "' for appending");
      if (fresh) std::fprintf(out, "%s\n", episode_csv_header().c_str());
      std::fflush(out);
    }
    if (skipped) std::printf("resume: %zu episodes already in %s\n", skipped, csv.c_str());

    std::FILE* trace_out = nullptr;
    if (!flags.str("k-trace").empty()) {
      if (!policy) throw std::invalid_argument("--k-trace needs --policy");
      const bool new_trace = !std::ifstream(flags.str("k-trace")).good();
      trace_out = std::fopen(flags.str("k-trace").c_str(), "a");
      if (!trace_out) throw std::runtime_error("cannot open --k-trace '" + flags.str("k-trace") + "'");
      if (new_trace) std::fprintf(trace_out, "object,mass,seed,tick,stage,k_x,k_y,k_z,k_phi,k_theta,k_psi\n");
    }
    std::FILE* tick_out = nullptr;
    if (!flags.str("trace").empty() && !flags.str("k-trace").empty())
      throw std::invalid_argument("--trace and --k-trace: choose one (--trace holds K at every tick)");
    if (!flags.str("trace").empty()) {
      std::ifstream existing(flags.str("trace"));
      const bool new_trace = !existing.good();
      std::string first;
      if (!new_trace && std::getline(existing, first) && first != trace_csv_header())
        throw std::runtime_error("--trace '" + flags.str("trace") + "' holds something else than a trace CSV (its first line differs)");
      tick_out = std::fopen(flags.str("trace").c_str(), "a");
      if (!tick_out) throw std::runtime_error("cannot open --trace '" + flags.str("trace") + "'");
      if (new_trace) std::fprintf(tick_out, "%s\n", trace_csv_header().c_str());
    }
    // One episode's output, written in episode order (run_in_order), so --jobs N prints what
    // --jobs 1 does.
    struct Done {
      std::string line, k_trace, tick_trace, row;
      EpisodeMetrics metrics;
    };
    struct Worker {  // a thread's simulator and stiffness sources
      EpisodeRunner runner;
      Workspace ws;
      StiffnessSources sources;
    };
    const StiffnessChoice choice = policy ? StiffnessChoice::learned(*policy)
                                   : ksrc == StiffnessChoice::Kind::kUniform ? StiffnessChoice::uniform()
                                                                             : StiffnessChoice::fixed(k);
    std::vector<EpisodeMetrics> results;
    run_in_order(
        list.size(), jobs,
        [&] { return std::make_unique<Worker>(); },
        [&](std::unique_ptr<Worker>& w, size_t j) {
          EpisodeRunner& runner = w->runner;
          StiffnessSource& K = w->sources.get(choice);
          PolicyStiffness* learned = policy ? w->sources.learned() : nullptr;
          EpisodeConfig c;
          const Job& job = list[j];
          c.task = make_task(w->ws, boxes.at(job.object), job.object, job.mass, job.seed, int(flags.integer("grasp")));
          c.condition = condition;
          c.controller.law = law;
          c.controller.solver = flags.str("solver");
          c.controller.qp.limit_rows = parse_limit_rows(flags.str("limit-rows"));
          c.controller.qp.task_space = parse_task_space(flags.str("task-space"));
          c.controller.tank.enabled = flags.on_off("stiffness-tank");
          c.controller.posture = parse_posture(flags.str("posture"));
          c.controller.load_feedforward = flags.on_off("load-feedforward");
          c.controller.bandwidth_max = parse_bandwidth(flags.str("bandwidth"));
          std::vector<int> stages;  // the plan stage at each tick, for the K trace
          if (learned && !flags.str("k-trace").empty())
            c.on_command = [&](int64_t, const PlanSample& ref, ControlOutput&) { stages.push_back(ref.stage); };
          std::vector<TraceRow> ticks;
          if (tick_out) record_trace(c, runner.scene(job.object, job.mass, condition.joint_friction), &ticks);
          EpisodeResult r = runner.run(c, K);
          std::string tick_trace;
          for (const auto& t : ticks) tick_trace += to_csv(t) + "\n";
          std::string trace;
          if (learned && !flags.str("k-trace").empty())
            for (size_t d = 0; d < learned->k_trace().size(); ++d) {
              const int64_t t = learned->decision_ticks()[d];
              const Vector6d& kd = learned->k_trace()[d];
              char b[300];
              std::snprintf(b, sizeof b, "%s,%g,%lld,%lld,%d,%g,%g,%g,%g,%g,%g\n", c.task.object.c_str(), c.task.mass,
                            (long long)c.task.seed, (long long)t, t < int64_t(stages.size()) ? stages[size_t(t)] : 4, kd[0],
                            kd[1], kd[2], kd[3], kd[4], kd[5]);
              trace += b;
            }
          const EpisodeMetrics& m = r.metrics;
          char line[500];
          std::snprintf(line, sizeof line,
                        "%-8s %3.1f kg seed %3lld: tracking %.4f m, carry %.4f m, ee %.4f/%.4f m, max %.4f m, goal %.4f m, "
                        "%s%s, infeasible %lld, internal %.1f N, tank held %lld ticks, net %.3f J, qp %.1f/%.1f us, torque digest %016llx, %.2f s wall\n",
                        c.task.object.c_str(), c.task.mass, (long long)c.task.seed, m.tracking_error(), m.carry_error(),
                        m.ee_error(0), m.ee_error(1), m.max_object_error(), m.final_goal_error(),
                        m.success() ? "success" : "FAIL", m.dropped() ? " dropped" : "", (long long)m.infeasible_ticks(),
                        m.max_internal_force(), (long long)r.stiffness_held_ticks, r.stiffness_net_j, r.qp_solve_us_mean, r.qp_solve_us_max, (unsigned long long)m.torque_digest(), r.wall_s);
          const EpisodeRow row = episode_row(method, condition.name, c.task, r);
          return Done{line, trace, std::move(tick_trace), to_csv(row), m};
        },
        [&](size_t, const Done& d) {
          std::fputs(d.line.c_str(), stdout);
          if (out) std::fprintf(out, "%s\n", d.row.c_str());
          if (trace_out) std::fputs(d.k_trace.c_str(), trace_out);
          if (tick_out) std::fputs(d.tick_trace.c_str(), tick_out), std::fflush(tick_out);
          results.push_back(d.metrics);
          std::fflush(stdout);
          if (out) std::fflush(out);
        });
    if (out) std::fclose(out);
    if (trace_out) std::fclose(trace_out);
    if (tick_out) std::fclose(tick_out);
    double sum = 0, carry = 0;
    int placed = 0, dropped = 0;
    for (const auto& m : results) {
      sum += m.tracking_error();
      carry += m.carry_error();
      placed += m.success();
      dropped += m.dropped();
    }
    double n = results.empty() ? 1.0 : double(results.size());
    std::printf("summary: %zu episodes, mean tracking error %.4f m (carry %.4f m), %d placed, %d dropped\n",
                results.size(), sum / n, carry / n, placed, dropped);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "run_episodes: %s\n", e.what());
    return 2;
  }
  return 0;
}
