// Every object at every mass loads and rests stably on the table; unknown objects and masses
// and broken model files are clear errors; every object has grasp pairs that straddle a part
// of it narrow enough for the open hand.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sim_server/scene.h"
#include "trajectory/grasp_table.h"

namespace davil {
namespace {

const std::vector<std::string> kObjects{"chair", "crate", "laptop", "monitor", "stockpot", "stool"};

TEST(Objects, AllSixHaveSceneFiles) { EXPECT_EQ(object_names(default_models_dir()), kObjects); }

TEST(Objects, EveryObjectAtEveryMassSteps1000TicksWithoutNaN) {
  for (const auto& name : kObjects) {
    for (double mass : object_masses()) {
      Scene scene({default_models_dir(), name, mass});
      EXPECT_NEAR(scene.model()->body_mass[scene.object_body()], mass, 1e-9) << name;
      Eigen::Vector3d p0 = scene.state().object_pose.head<3>();
      for (int t = 0; t < 1000; ++t) {
        SimInput in;
        in.tau = scene.bias();  // hold the arms so only the object's own settling moves things
        scene.step(in);
      }
      const mjModel* m = scene.model();
      const mjData* d = scene.data();
      for (int i = 0; i < m->nq; ++i) ASSERT_TRUE(std::isfinite(d->qpos[i])) << name << " " << mass;
      for (int i = 0; i < m->nv; ++i) ASSERT_TRUE(std::isfinite(d->qvel[i])) << name << " " << mass;
      // Resting on the table: it neither sinks nor slides nor jumps.
      EXPECT_LT((scene.state().object_pose.head<3>() - p0).norm(), 0.005) << name << " " << mass;
    }
  }
}

TEST(Objects, InertiaScalesWithMass) {
  Scene a({default_models_dir(), "monitor", 0.5}), b({default_models_dir(), "monitor", 5.0});
  int body = a.object_body();
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(b.model()->body_inertia[3 * body + k], 10 * a.model()->body_inertia[3 * body + k], 1e-12);
}

TEST(Objects, UnknownObjectOrMassNamesTheValidChoices) {
  try {
    Scene s({default_models_dir(), "sofa", 1.0});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'sofa'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("chair, crate, laptop, monitor, stockpot, stool"), std::string::npos) << e.what();
  }
  try {
    Scene s({default_models_dir(), "chair", 3.0});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("0.5, 1, 2.5, 5"), std::string::npos) << e.what();
  }
}

TEST(Objects, MissingOrBrokenModelFileIsAClearError) {
  try {
    Scene s({"/nonexistent/models", "chair", 1.0});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/models"), std::string::npos) << e.what();
  }
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("davil_broken_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "scene_chair.xml") << "<mujoco><worldbody><geom type='box' size='1'/></worldbody>";
  try {
    Scene s({dir.string(), "chair", 1.0});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("scene_chair.xml"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

// Distance along a ray to the object's geoms (group 2), or -1.
double ray_to_object(const Scene& s, const Eigen::Vector3d& from, const Eigen::Vector3d& dir) {
  mjtByte groups[6] = {0, 0, 1, 0, 0, 0};
  int geom = -1;
  return mj_ray(s.model(), s.data(), from.data(), dir.data(), groups, 1, -1, &geom);
}

TEST(Objects, GraspPairsStraddleAPartThatFitsTheOpenHand) {
  GraspTable grasps = GraspTable::load(GraspTable::default_path());
  EXPECT_EQ(grasps.objects(), kObjects);
  for (const auto& name : kObjects) {
    Scene scene({default_models_dir(), name, 1.0});
    Pose object = Pose::from7(scene.state().object_pose.data());
    const auto& pairs = grasps.pairs(name);
    ASSERT_GE(pairs.size(), 2u) << name;
    for (size_t i = 0; i < pairs.size(); ++i) {
      EXPECT_GT(pairs[i].width(), 0.2) << name << ": hands too close for two arms";
      for (const Pose& g : {pairs[i].left, pairs[i].right}) {
        Pose hand = object * g;
        Eigen::Vector3d y = hand.q * Eigen::Vector3d::UnitY();  // finger closing axis
        const double reach = 0.04;  // half the open hand
        double d1 = ray_to_object(scene, hand.p + reach * y, -y);
        double d2 = ray_to_object(scene, hand.p - reach * y, y);
        ASSERT_GT(d1, 0) << name << " pair " << i;
        ASSERT_GT(d2, 0) << name << " pair " << i;
        double thickness = 2 * reach - d1 - d2;
        EXPECT_GT(thickness, 0.004) << name << " pair " << i << ": nothing between the pads";
        EXPECT_LT(thickness, 0.075) << name << " pair " << i << ": wider than the open hand";
        EXPECT_LT(std::abs(d1 - d2), 0.004) << name << " pair " << i << ": grasp not centred on the part";
      }
    }
  }
}

TEST(Objects, MalformedGraspTableNamesFileAndLine) {
  std::string path = std::filesystem::temp_directory_path() / ("grasps_bad_" + std::to_string(::getpid()) + ".txt");
  std::ofstream(path) << "# header\nchair 0 left 0 0 0 1 0 0 0\nchair 0 right 0 0 zero 1 0 0 0\n";
  try {
    GraspTable::load(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":3"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
  GraspTable t = GraspTable::load(GraspTable::default_path());
  EXPECT_THROW(t.pairs("sofa"), std::invalid_argument);
  EXPECT_THROW(t.pair("chair", 99), std::invalid_argument);
}

}  // namespace
}  // namespace davil
