// Gravity compensation from the controller's robot model, applied in the simulator, holds
// both arms at their start posture: joint drift under 1e-3 rad over 5 s.
#include <gtest/gtest.h>

#include "controller/dual_arm_model.h"
#include "sim_server/scene.h"

namespace davil {
namespace {

TEST(GravityHold, ArmsStayStillForFiveSeconds) {
  Scene scene({default_models_dir(), "stool", 2.5});
  DualArmModel model;
  SimState s0 = scene.state();
  SimState s = s0;
  double worst = 0;
  for (int tick = 0; tick < 5000; ++tick) {
    SimInput in;
    in.tau = model.bias(s.q, s.qd, s.finger_width);
    in.finger_width = s0.finger_width;
    scene.step(in);
    s = scene.state();
    worst = std::max(worst, (s.q - s0.q).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-3);
  std::printf("max joint drift over 5 s: %.3e rad\n", worst);
  // Without compensation the arms fall: the test can tell the difference.
  scene.reset();
  for (int tick = 0; tick < 500; ++tick) scene.step(SimInput{});
  EXPECT_GT((scene.state().q - s0.q).cwiseAbs().maxCoeff(), 1e-2);
}

}  // namespace
}  // namespace davil
