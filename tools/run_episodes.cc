// run_episodes: in-process pick-and-place episodes (no LCM), one line per episode, in order,
// then a summary. --jobs N runs N episodes at a time, each worker with its own scene and model
// (episodes are independent and deterministic, so the lines do not depend on N).
#include <atomic>
#include <cstdio>
#include <memory>
#include <mutex>
#include <thread>

#include "controller/episode_runner.h"
#include "node/flags.h"

using namespace davil;

namespace {
struct Job {
  std::string object;
  double mass;
  int64_t seed;
};
}  // namespace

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
  flags.add("jobs", "1", "episodes run at the same time (threads)");
  int code = 0;
  if (!flags.parse(argc, argv, &code)) return code;
  try {
    const std::string ksrc = flags.str("k-source");
    if (ksrc != "fixed" && ksrc != "uniform") throw std::invalid_argument("--k-source must be fixed or uniform, not '" + ksrc + "'");
    const Vector6d k = flags.str("k").empty() ? default_stiffness() : parse_stiffness(flags.str("k"));
    const int jobs = int(std::max<int64_t>(1, flags.integer("jobs")));
    std::vector<std::string> objects = flags.str("object") == "all" ? GraspTable::load(GraspTable::default_path()).objects()
                                                                     : std::vector<std::string>{flags.str("object")};
    std::vector<double> masses = flags.str("mass") == "all" ? object_masses() : std::vector<double>{flags.num("mass")};
    Scene({default_models_dir(), objects.front(), masses.front()});  // bad object or mass: fail before any thread
    std::vector<Job> list;
    for (const auto& o : objects)
      for (double m : masses)
        for (int64_t i = 0; i < flags.integer("episodes"); ++i) list.push_back({o, m, flags.integer("seed") + i});

    std::vector<std::string> lines(list.size());
    std::vector<EpisodeMetrics> results(list.size());
    std::vector<char> ready(list.size(), 0);
    std::atomic<size_t> next{0};
    std::mutex mu;
    size_t printed = 0;
    std::string error;
    auto worker = [&] {
      try {
        EpisodeRunner runner;
        FixedStiffness fixed(k);
        UniformStiffness uniform = oic_stiffness();
        StiffnessSource& K = ksrc == "fixed" ? static_cast<StiffnessSource&>(fixed) : uniform;
        for (size_t j = next++; j < list.size(); j = next++) {
          EpisodeConfig c;
          c.task = make_task(runner.scene(list[j].object, list[j].mass), list[j].seed, int(flags.integer("grasp")));
          c.controller.law = flags.str("law");
          c.controller.solver = flags.str("solver");
          EpisodeResult r = runner.run(c, K);
          char line[400];
          std::snprintf(line, sizeof line,
                        "%-8s %3.1f kg seed %3lld: tracking %.4f m, ee %.4f/%.4f m, max %.4f m, goal %.4f m, %s%s, "
                        "infeasible %lld, qp %.1f/%.1f us, %.2f s wall\n",
                        c.task.object.c_str(), c.task.mass, (long long)c.task.seed, r.metrics.tracking_error(),
                        r.metrics.ee_error(0), r.metrics.ee_error(1), r.metrics.max_object_error(),
                        r.metrics.final_goal_error(), r.metrics.success() ? "success" : "FAIL",
                        r.metrics.dropped() ? " dropped" : "", (long long)r.metrics.infeasible_ticks(),
                        r.qp_solve_us_mean, r.qp_solve_us_max, r.wall_s);
          std::lock_guard<std::mutex> lock(mu);
          lines[j] = line;
          results[j] = r.metrics;
          ready[j] = 1;
          while (printed < list.size() && ready[printed]) std::fputs(lines[printed++].c_str(), stdout);
          std::fflush(stdout);
        }
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mu);
        error = e.what();
        next = list.size();
      }
    };
    std::vector<std::thread> threads;
    for (int t = 0; t < jobs; ++t) threads.emplace_back(worker);
    for (auto& t : threads) t.join();
    if (!error.empty()) throw std::runtime_error(error);
    double sum = 0;
    int placed = 0;
    for (const auto& m : results) {
      sum += m.tracking_error();
      placed += m.success();
    }
    std::printf("summary: %zu episodes, mean tracking error %.4f m, %d placed\n", results.size(),
                results.empty() ? 0.0 : sum / double(results.size()), placed);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "run_episodes: %s\n", e.what());
    return 2;
  }
  return 0;
}
