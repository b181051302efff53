// Simulation time per step of each scene with its object at 5 kg, next to mujoco-testspeed on
// the same model (written out as .mjb with the 5 kg mass). Three figures per object:
//   scene   : Scene::step with both arms held by gravity compensation (the closed-loop case)
//   bare    : mj_step on the same model with zero controls (what mujoco-testspeed does)
//   testspeed: mujoco-testspeed's own "Time per step" in a child process
// usage: sim_step_bench [steps]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "sim_server/scene.h"

using namespace davil;

static double testspeed_us(const std::string& mjb, int steps) {
  std::string cmd = "mujoco-testspeed " + mjb + " " + std::to_string(steps) + " 1 0 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  if (!p) return -1;
  char line[512];
  double ms = -1;
  while (fgets(line, sizeof line, p.get()))
    if (std::sscanf(line, " Time per step : %lf ms", &ms) == 1) break;
  return ms * 1000.0;
}

int main(int argc, char** argv) {
  int steps = argc > 1 ? std::atoi(argv[1]) : 5000;
  std::printf("%-9s %12s %12s %12s %8s %9s\n", "object", "scene us", "bare us", "testspeed us", "ratio", "contacts");
  for (const auto& name : object_names(default_models_dir())) {
    Scene scene({default_models_dir(), name, 5.0});
    std::string mjb = "/tmp/davil_bench_" + name + ".mjb";
    mj_saveModel(scene.model(), mjb.c_str(), nullptr, 0);

    SimInput in;
    for (int i = 0; i < 200; ++i) {  // settle the object on the table
      in.tau = scene.bias();
      scene.step(in);
    }
    double contacts = 0;
    auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < steps; ++i) {
      in.tau = scene.bias();
      scene.step(in);
      contacts += scene.state().contacts;
    }
    double scene_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / steps;

    mjModel* m = mj_loadModel(mjb.c_str(), nullptr);
    mjData* d = mj_makeData(m);
    t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < steps; ++i) mj_step(m, d);
    double bare_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / steps;
    mj_deleteData(d);
    mj_deleteModel(m);

    double ts = testspeed_us(mjb, steps);
    std::printf("%-9s %12.1f %12.1f %12.1f %8.2f %9.1f\n", name.c_str(), scene_us, bare_us, ts, scene_us / ts,
                contacts / steps);
  }
  std::printf("ratio = scene / testspeed (same model file, same run); aim: scene <= 60 us a step\n");
  return 0;
}
