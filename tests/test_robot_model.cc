// Robot model on its own: forward kinematics against the Panda's known zero pose, and the
// Jacobian and Jdot*qdot against finite differences of the model's own kinematics.
#include <gtest/gtest.h>

#include <random>

#include "controller/robot_model.h"

namespace davil {
namespace {


Vector7d random_q(std::mt19937& rng, const ArmLimits& l) {
  Vector7d q;
  for (int i = 0; i < 7; ++i) q[i] = std::uniform_real_distribution<double>(l.q_min[i], l.q_max[i])(rng);
  return q;
}

// Small-angle rotation vector taking rotation a to b (world frame).
Eigen::Vector3d rotation_delta(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  Eigen::AngleAxisd aa(b * a.transpose());
  return aa.angle() * aa.axis();
}

TEST(RobotModel, FlangeAtZeroPosture) {
  RobotModel m(default_urdf_path(), Eigen::Isometry3d::Identity());
  Eigen::Isometry3d flange = m.link_pose(Vector7d::Zero(), "panda_link8");
  EXPECT_NEAR(flange.translation().x(), 0.088, 1e-6);
  EXPECT_NEAR(flange.translation().y(), 0.0, 1e-6);
  EXPECT_NEAR(flange.translation().z(), 0.926, 1e-6);
  // The tool point is 0.1034 m further along the flange's z axis, which points down at q = 0.
  Eigen::Vector3d tcp = m.tool_pose(Vector7d::Zero()).translation();
  EXPECT_NEAR((tcp - Eigen::Vector3d(0.088, 0, 0.926 - 0.1034)).norm(), 0.0, 1e-6);
}

TEST(RobotModel, LimitsFromUrdfMatchDatasheet) {
  RobotModel m(default_urdf_path(), Eigen::Isometry3d::Identity());
  const ArmLimits& l = m.limits();
  EXPECT_DOUBLE_EQ(l.q_min[3], -3.0718);
  EXPECT_DOUBLE_EQ(l.q_max[3], -0.0698);
  EXPECT_DOUBLE_EQ(l.q_min[5], -0.0175);
  EXPECT_DOUBLE_EQ(l.q_max[5], 3.7525);
  EXPECT_DOUBLE_EQ(l.qd_max[0], 2.175);
  EXPECT_DOUBLE_EQ(l.qd_max[6], 2.61);
  EXPECT_DOUBLE_EQ(l.tau_max[3], 87);
  EXPECT_DOUBLE_EQ(l.tau_max[4], 12);
}

TEST(RobotModel, JacobianMatchesFiniteDifferences) {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() << 0.1, -0.45, 0.02;
  base.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  RobotModel m(default_urdf_path(), base);
  std::mt19937 rng(7);
  const double eps = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    Vector7d q = random_q(rng, m.limits());
    ArmDynamics d;
    m.compute(q, Vector7d::Zero(), 0.04, &d);
    for (int c = 0; c < 7; ++c) {
      Vector7d dq = Vector7d::Zero();
      dq[c] = eps;
      Eigen::Isometry3d tp = m.tool_pose(q + dq), tm = m.tool_pose(q - dq);
      Eigen::Vector3d v = (tp.translation() - tm.translation()) / (2 * eps);
      Eigen::Vector3d w = rotation_delta(tm.linear(), tp.linear()) / (2 * eps);
      EXPECT_LT((v - d.J.block<3, 1>(0, c)).norm(), 1e-6) << "trial " << trial << " column " << c;
      EXPECT_LT((w - d.J.block<3, 1>(3, c)).norm(), 1e-6) << "trial " << trial << " column " << c;
    }
  }
}

TEST(RobotModel, JdotQdotMatchesFiniteDifferenceOfJacobian) {
  RobotModel m(default_urdf_path(), default_base(0));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  const double eps = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    Vector7d q = random_q(rng, m.limits()), qd;
    for (int i = 0; i < 7; ++i) qd[i] = u(rng);
    ArmDynamics d, dp, dm;
    m.compute(q, qd, 0.0, &d);
    m.compute(q + eps * qd, qd, 0.0, &dp);
    m.compute(q - eps * qd, qd, 0.0, &dm);
    Eigen::Matrix<double, 6, 1> fd = (dp.J - dm.J) / (2 * eps) * qd;
    EXPECT_LT((fd - d.Jdqd).norm(), 1e-5 * (1 + fd.norm())) << "trial " << trial;
  }
}

TEST(RobotModel, MassMatrixSymmetricPositiveDefinite) {
  RobotModel m(default_urdf_path(), default_base(1));
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    ArmDynamics d;
    m.compute(random_q(rng, m.limits()), Vector7d::Zero(), 0.02, &d);
    EXPECT_LT((d.M - d.M.transpose()).norm(), 1e-12);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 7, 7>> eig(d.M);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  }
}

TEST(RobotModel, MissingOrBrokenUrdfIsAClearError) {
  try {
    RobotModel m("/nonexistent/panda.urdf", Eigen::Isometry3d::Identity());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/panda.urdf"), std::string::npos) << e.what();
  }
  try {
    RobotModel m(default_urdf_path(), Eigen::Isometry3d::Identity(), "panda_link0", "no_such_link");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_link"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace davil
