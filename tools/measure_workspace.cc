// measure_workspace: measures each object's goal workspace (env/workspace.h) and writes it to
// models/workspace.txt; with --points DIR also writes, per object, the reachable candidates and
// 100 goals sampled from the new box (CSV: kind,x,y,z,yaw_deg) for tools/analysis/plot_workspace.py.
#include <cmath>
#include <cstdio>
#include <fstream>

#include "env/workspace.h"
#include "node/flags.h"

using namespace davil;

int main(int argc, char** argv) {
  Flags flags("measure_workspace", "Measures the region of reachable object goal poses per object.");
  flags.add("object", "all", "object, or 'all'");
  flags.add("samples", "6000", "candidate poses per object");
  flags.add("seed", "1", "candidate draw seed");
  flags.add("out", default_workspace_path(), "workspace file to write");
  flags.add("points", "", "directory for per-object point CSVs (reachable candidates, 100 sampled goals)");
  flags.add("draws", "0", "N > 0: measure nothing; draw N goals per object (seeds --seed ...) from the workspace file --out and report the share of candidates rejected, and why");
  int code = 0;
  if (!flags.parse(argc, argv, &code)) return code;
  try {
    Workspace ws;
    std::vector<std::string> objects =
        flags.str("object") == "all" ? ws.grasps().objects() : std::vector<std::string>{flags.str("object")};
    if (const int64_t draws = flags.integer("draws", 0, 1000000); draws > 0) {
      const auto boxes = load_workspace(flags.str("out"));
      for (const auto& o : objects) {
        auto box = boxes.find(o);
        if (box == boxes.end()) throw std::invalid_argument("object '" + o + "' has no workspace in " + flags.str("out"));
        long long tried = 0;
        std::map<std::string, int> why;
        for (int64_t i = 0; i < draws; ++i) {
          const GoalDraw d = ws.sample(o, 0, box->second, uint64_t(flags.integer("seed") + i));
          tried += d.tries;
          for (const auto& [reason, n] : d.rejected) why[reason] += n;
        }
        std::printf("%-8s %lld goals from %lld candidates: %.1f %% rejected\n", o.c_str(), (long long)draws, tried,
                    100.0 * double(tried - draws) / double(tried));
        for (const auto& [reason, n] : why) std::printf("  %5.1f %%  %s\n", 100.0 * n / double(tried), reason.c_str());
        std::fflush(stdout);
      }
      return 0;
    }
    std::map<std::string, WorkspaceBox> boxes;
    // Measuring one object keeps the others' lines of an existing file.
    if (flags.str("object") != "all" && std::ifstream(flags.str("out")).good()) boxes = load_workspace(flags.str("out"));
    for (const auto& o : objects) {
      std::vector<Pose> hits;
      WorkspaceBox b = ws.measure(o, int(flags.integer("samples", 1, 100000000)), uint64_t(flags.integer("seed")), &hits);
      boxes[o] = b;
      std::printf("%-8s x [%.3f, %.3f] y [%.3f, %.3f] rise [%.3f, %.3f] m, yaw [%.1f, %.1f] deg: %zu of %lld reachable\n",
                  o.c_str(), b.x[0], b.x[1], b.y[0], b.y[1], b.z[0], b.z[1], b.yaw[0] * 180 / M_PI, b.yaw[1] * 180 / M_PI,
                  hits.size(), (long long)flags.integer("samples"));
      std::fflush(stdout);
      if (!flags.str("points").empty()) {
        std::string path = flags.str("points") + "/workspace_" + o + ".csv";
        std::ofstream f(path);
        if (!f) throw std::runtime_error("cannot write '" + path + "'");
        f << "kind,x,y,z,yaw_deg\n";
        Pose start = ws.start(o);
        auto yaw = [&](const Pose& p) { return yaw_about(start, p) * 180 / M_PI; };
        for (const Pose& p : hits) f << "reachable," << p.p.x() << "," << p.p.y() << "," << p.p.z() - start.p.z() << "," << yaw(p) << "\n";
        for (int i = 0; i < 100; ++i) {
          GoalDraw d = ws.sample(o, 0, b, uint64_t(1000 + i));
          f << "goal," << d.goal.p.x() << "," << d.goal.p.y() << "," << d.goal.p.z() - start.p.z() << "," << yaw(d.goal) << "\n";
        }
      }
    }
    char header[300];
    std::snprintf(header, sizeof header,
                  "# Goal workspace per object, measured by build/tools/measure_workspace --samples %lld --seed %lld\n"
                  "# (IK within %.2f rad of every joint limit, no arm/hand collision, object not below its rest height).\n",
                  (long long)flags.integer("samples"), (long long)flags.integer("seed"), Workspace::kJointMargin);
    save_workspace(flags.str("out"), boxes, header);
    std::printf("wrote %s\n", flags.str("out").c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "measure_workspace: %s\n", e.what());
    return 2;
  }
  return 0;
}
