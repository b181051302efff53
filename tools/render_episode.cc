// render_episode: runs one in-process pick-and-place episode and writes PNG frames of it
// (SceneView off screen: run under xvfb-run where there is no display; tools/render.sh does
// that).
#include <mujoco/mujoco.h>

#include <cstdio>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include "env/episode_runner.h"
#include "env/policy_stiffness.h"
#include "env/stiffness_choice.h"
#include "env/workspace.h"
#include "node/flags.h"
#include "view/png_file.h"
#include "view/scene_view.h"

using namespace davil;

int main(int argc, char** argv) {
  Flags flags("render_episode", "Runs one in-process episode and writes PNG frames of it.");
  flags.add("object", "chair", "object");
  flags.add("mass", "1", "kg");
  flags.add("seed", "1", "task seed");
  flags.add("grasp", "0", "grasp pair");
  flags.add("law", "qp", "qp | ic");
  flags.add("ticks", "1,2500,3400,4700,6300,9600", "comma-separated ticks to render (from 1: the state after each physics step)");
  flags.add("every", "0", "render every N-th tick instead of --ticks (40: 25 frames per simulated second, a video)");
  flags.add("policy", "", "a trained policy file: K from the policy (greedy), instead of the default fixed K");
  flags.add("condition", "ideal", "ideal | real");
  flags.add("out", "frames", "output directory (must exist)");
  flags.add("width", "800", "pixels");
  flags.add("height", "600", "pixels");
  flags.add("azimuth", "150", "camera azimuth, degrees");
  flags.add("elevation", "-25", "camera elevation, degrees");
  flags.add("distance", "1.9", "camera distance, m");
  flags.add_bool("bare", "the scene alone, no text (to compare with the viewer's --bare frames)");
  int code = 0;
  if (!flags.parse(argc, argv, &code)) return code;
  try {
    std::set<int64_t> ticks;
    std::stringstream ss(flags.str("ticks"));
    for (std::string t; std::getline(ss, t, ',');) ticks.insert(std::stoll(t));
    const int W = int(flags.integer("width", 16, 8192)), H = int(flags.integer("height", 16, 8192));

    SceneView view(W, H, false);
    const bool bare = flags.on("bare");

    EpisodeRunner runner;
    const ArmCondition condition = ArmCondition::by_name(flags.str("condition"));
    Scene& scene = runner.scene(flags.str("object"), flags.num("mass"), condition.joint_friction);
    std::optional<Policy> policy;
    if (!flags.str("policy").empty()) policy = Policy::load(flags.str("policy"));
    StiffnessSources sources;
    StiffnessSource& K = sources.get(policy ? StiffnessChoice::learned(*policy) : StiffnessChoice::fixed(default_stiffness()));
    view.camera().distance = flags.num("distance");
    view.camera().azimuth = flags.num("azimuth");
    view.camera().elevation = flags.num("elevation");
    view.use_model(scene.model());

    EpisodeConfig c;
    c.task = make_task(scene.config().object, scene.config().mass, flags.integer("seed"), int(flags.integer("grasp")));
    c.controller.law = flags.str("law");
    c.condition = condition;
    const int64_t every = flags.integer("every", 0, 1000000);
    int written = 0;
    c.on_tick = [&](int64_t tick, const PlanSample& ref, const Scene& s) {
      if (every > 0 ? (tick - 1) % every != 0 : !ticks.count(tick)) return;
      char label[128];
      std::snprintf(label, sizeof label, "%s %.1f kg  t = %.2f s  %s  %s", s.config().object.c_str(), s.config().mass,
                    double(tick) * 0.001, stage_name(ref.stage), policy ? "K: policy" : "K: fixed");
      view.draw(s.model(), const_cast<mjData*>(s.data()), {}, bare ? "" : label, "");
      const std::vector<unsigned char> rgb = view.pixels();
      char path[512];
      std::snprintf(path, sizeof path, "%s/%s_%06lld.png", flags.str("out").c_str(), s.config().object.c_str(), (long long)tick);
      if (!write_png(path, view.width(), view.height(), rgb))
        throw std::runtime_error(std::string("cannot write ") + path);
      std::printf("%s\n", path);
      ++written;
    };
    EpisodeResult r = runner.run(c, K);
    std::printf("tracking error: %.6f (%d frames)\n", r.metrics.tracking_error(), written);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_episode: %s\n", e.what());
    return 2;
  }
  return 0;
}
