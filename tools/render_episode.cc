// render_episode: runs one in-process pick-and-place episode and writes PNG frames of it
// (off-screen OpenGL through an invisible GLFW window: run under xvfb-run where there is no
// display; tools/render.sh does that).
#include <GLFW/glfw3.h>
#include <mujoco/mujoco.h>

#include <cstdio>
#include <memory>
#include <set>
#include <sstream>

#include "env/episode_runner.h"
#include "env/policy_stiffness.h"
#include "env/workspace.h"
#include "node/flags.h"
#include "png_writer.h"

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
  int code = 0;
  if (!flags.parse(argc, argv, &code)) return code;
  try {
    std::set<int64_t> ticks;
    std::stringstream ss(flags.str("ticks"));
    for (std::string t; std::getline(ss, t, ',');) ticks.insert(std::stoll(t));
    const int W = int(flags.integer("width", 16, 8192)), H = int(flags.integer("height", 16, 8192));

    if (!glfwInit()) throw std::runtime_error("cannot initialise GLFW (no display? run under xvfb-run)");
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    GLFWwindow* window = glfwCreateWindow(W, H, "render", nullptr, nullptr);
    if (!window) throw std::runtime_error("cannot create an OpenGL context");
    glfwMakeContextCurrent(window);

    EpisodeRunner runner;
    const ArmCondition condition = ArmCondition::by_name(flags.str("condition"));
    Scene& scene = runner.scene(flags.str("object"), flags.num("mass"), condition.joint_friction);
    FixedStiffness fixed(default_stiffness());
    std::unique_ptr<PolicyStiffness> learned;
    if (!flags.str("policy").empty())
      learned = std::make_unique<PolicyStiffness>(Policy::load(flags.str("policy")), true, RewardConfig());
    StiffnessSource& K = learned ? static_cast<StiffnessSource&>(*learned) : fixed;
    mjvCamera cam;
    mjvOption opt;
    mjvScene scn;
    mjrContext con;
    mjv_defaultCamera(&cam);
    mjv_defaultOption(&opt);
    mjv_defaultScene(&scn);
    mjr_defaultContext(&con);
    mjv_makeScene(scene.model(), &scn, 2000);
    mjr_makeContext(scene.model(), &con, mjFONTSCALE_100);
    mjr_setBuffer(mjFB_OFFSCREEN, &con);
    cam.type = mjCAMERA_FREE;
    cam.lookat[0] = 0.45;
    cam.lookat[1] = 0.0;
    cam.lookat[2] = 0.35;
    cam.distance = flags.num("distance");
    cam.azimuth = flags.num("azimuth");
    cam.elevation = flags.num("elevation");
    mjrRect viewport{0, 0, std::min(W, con.offWidth), std::min(H, con.offHeight)};
    std::vector<unsigned char> rgb(size_t(viewport.width) * viewport.height * 3), flipped(rgb.size());

    EpisodeConfig c;
    c.task = make_task(scene.config().object, scene.config().mass, flags.integer("seed"), int(flags.integer("grasp")));
    c.controller.law = flags.str("law");
    c.condition = condition;
    const int64_t every = flags.integer("every", 0, 1000000);
    int written = 0;
    c.on_tick = [&](int64_t tick, const PlanSample& ref, const Scene& s) {
      if (every > 0 ? (tick - 1) % every != 0 : !ticks.count(tick)) return;
      mjv_updateScene(s.model(), const_cast<mjData*>(s.data()), &opt, nullptr, &cam, mjCAT_ALL, &scn);
      mjr_render(viewport, &scn, &con);
      char label[128];
      std::snprintf(label, sizeof label, "%s %.1f kg  t = %.2f s  %s  %s", s.config().object.c_str(), s.config().mass,
                    double(tick) * 0.001, stage_name(ref.stage), learned ? "K: policy" : "K: fixed");
      mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, label, nullptr, &con);
      mjr_readPixels(rgb.data(), nullptr, viewport, &con);
      const size_t row = size_t(viewport.width) * 3;
      for (int y = 0; y < viewport.height; ++y)  // OpenGL's first row is the bottom one
        std::copy(rgb.begin() + (viewport.height - 1 - y) * row, rgb.begin() + (viewport.height - y) * row,
                  flipped.begin() + y * row);
      char path[512];
      std::snprintf(path, sizeof path, "%s/%s_%06lld.png", flags.str("out").c_str(), s.config().object.c_str(), (long long)tick);
      if (!write_png(path, viewport.width, viewport.height, flipped))
        throw std::runtime_error(std::string("cannot write ") + path);
      std::printf("%s\n", path);
      ++written;
    };
    EpisodeResult r = runner.run(c, K);
    std::printf("tracking error: %.6f (%d frames)\n", r.metrics.tracking_error(), written);
    mjr_freeContext(&con);
    mjv_freeScene(&scn);
    glfwDestroyWindow(window);
    glfwTerminate();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_episode: %s\n", e.what());
    return 2;
  }
  return 0;
}
