// SimCore, the sim step both wirings share: an episode start puts the object where asked and
// seeds the condition's noise; bad starts are refused naming the fault and change nothing; the
// scene is reloaded only when object, mass or friction change; the guard stands between the
// commands and the physics.
#include <gtest/gtest.h>

#include "sim_server/sim_core.h"

namespace davil {
namespace {

Eigen::Matrix<double, 7, 1> pose(double x, double y, double z) {
  Eigen::Matrix<double, 7, 1> p;
  p << x, y, z, 1, 0, 0, 0;
  return p;
}

TEST(SimCore, StartPutsTheObjectWhereAskedAtTickZero) {
  SimCore sim({default_models_dir(), "crate", 1.0}, ArmCondition::by_name("ideal"));
  sim.step();
  sim.step();
  EXPECT_EQ(sim.state().tick, 2);
  const Eigen::Matrix<double, 7, 1> p = sim.scene().standard_start().object_pose;
  Eigen::Matrix<double, 7, 1> moved = p;
  moved[1] += 0.05;
  sim.start("crate", 1.0, moved, 7);
  EXPECT_EQ(sim.state().tick, 0);
  EXPECT_NEAR(sim.state().object_pose[1], moved[1], 1e-9);
  EXPECT_TRUE(sim.guard().fallback());  // no command yet: the guard holds
}

TEST(SimCore, BadStartsAreNamedAndChangeNothing) {
  SimCore sim({default_models_dir(), "chair", 2.5}, ArmCondition::by_name("ideal"));
  const Scene* before = &sim.scene();
  sim.step();
  const double y = sim.state().object_pose[1];
  auto refused = [&](const std::string& object, double mass, const Eigen::Matrix<double, 7, 1>& p, const std::string& says) {
    try {
      sim.start(object, mass, p, 1);
      ADD_FAILURE() << "accepted " << object << " at " << mass;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
    EXPECT_EQ(&sim.scene(), before);
    EXPECT_EQ(sim.scene().config().object, "chair");
    EXPECT_EQ(sim.state().tick, 1);
    EXPECT_EQ(sim.state().object_pose[1], y);
  };
  refused("sofa", 2.5, pose(0.5, 0, 0.1), "sofa");
  refused("chair", 3.0, pose(0.5, 0, 0.1), "3");
  Eigen::Matrix<double, 7, 1> nan = pose(0.5, 0, 0.1);
  nan[2] = std::nan("");
  refused("chair", 2.5, nan, "finite");
  Eigen::Matrix<double, 7, 1> zero_q = pose(0.5, 0, 0.1);
  zero_q[3] = 0;
  refused("crate", 1.0, zero_q, "quaternion");
}

TEST(SimCore, TheSceneIsReloadedOnlyWhenObjectMassOrFrictionChange) {
  SimCore sim({default_models_dir(), "stool", 1.0}, ArmCondition::by_name("ideal"));
  const Eigen::Matrix<double, 7, 1> p = sim.scene().standard_start().object_pose;
  const mjModel* m = sim.scene().model();
  sim.start("stool", 1.0, p, 1);
  EXPECT_EQ(sim.scene().model(), m);
  sim.set_condition(ArmCondition::by_name("real"));
  EXPECT_NE(sim.scene().model(), m);
  EXPECT_TRUE(sim.scene().config().joint_friction);
  EXPECT_EQ(sim.guard().limits().delay_ticks, 1);
  m = sim.scene().model();
  sim.start("stool", 5.0, p, 1);
  EXPECT_NE(sim.scene().model(), m);
  EXPECT_NEAR(sim.scene().model()->body_mass[sim.scene().object_body()], 5.0, 1e-9);
}

TEST(SimCore, TheRealConditionsNoiseIsSeededPerEpisode) {
  SimCore sim({default_models_dir(), "laptop", 0.5}, ArmCondition::by_name("real"));
  const Eigen::Matrix<double, 7, 1> p = sim.scene().standard_start().object_pose;
  auto first_q = [&](uint64_t seed) {
    sim.start("laptop", 0.5, p, seed);
    sim.step();
    return sim.state().q;
  };
  const Vector14d a = first_q(3), b = first_q(3), c = first_q(4);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_NE(a, sim.scene().joint_positions());  // reported with noise, not the true posture
}

TEST(SimCore, ACommandReachesThePhysicsOnlyThroughTheGuard) {
  SimCore sim({default_models_dir(), "crate", 1.0}, ArmCondition::by_name("ideal"));
  Vector14d tau = sim.scene().bias();
  tau[0] = std::nan("");
  TorqueCommand c;
  c.state_tick = sim.state().tick;
  c.num_joints = kDof;
  c.tau = tau.data();
  EXPECT_NE(sim.submit(c), Verdict::kAccepted);
  EXPECT_EQ(sim.guard().rejected(), 1);
  sim.step();
  EXPECT_TRUE(sim.state().q.allFinite());
  EXPECT_TRUE(sim.guard().fallback());
  tau[0] = 0;
  c.state_tick = sim.state().tick;
  EXPECT_EQ(sim.submit(c), Verdict::kAccepted);
  sim.step();
  EXPECT_FALSE(sim.guard().fallback());
  EXPECT_EQ(sim.guard().applied(), 1);
}

}  // namespace
}  // namespace davil
