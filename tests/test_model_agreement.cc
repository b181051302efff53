// The controller's KDL model and the simulator's MuJoCo model must describe the same robot:
// tool pose, Jacobian, mass matrix (armature included on both sides) and bias forces agree to
// 1e-6 at random states of both arms, with the fingers at random openings.
#include <gtest/gtest.h>

#include <random>

#include "controller/dual_arm_model.h"
#include "sim_server/scene.h"

namespace davil {
namespace {

TEST(ModelAgreement, KdlMatchesMujocoAtRandomStates) {
  Scene scene({default_models_dir(), "crate", 1.0});
  DualArmModel model;
  const mjModel* m = scene.model();
  mjData* d = scene.data();
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u01(0, 1), uv(-2.0, 2.0);
  std::vector<mjtNum> jacp(3 * m->nv), jacr(3 * m->nv), M(m->nv * m->nv);
  double worst_pose = 0, worst_J = 0, worst_M = 0, worst_h = 0;
  for (int trial = 0; trial < 100; ++trial) {
    Vector14d q, qd;
    for (int a = 0; a < 2; ++a) {
      const ArmLimits& l = model.arm(a).limits();
      for (int j = 0; j < 7; ++j) {
        q[7 * a + j] = l.q_min[j] + u01(rng) * (l.q_max[j] - l.q_min[j]);
        qd[7 * a + j] = uv(rng);
      }
    }
    std::array<double, 2> width{0.08 * u01(rng), 0.08 * u01(rng)};
    scene.set_arm_state(q, qd, width);
    std::array<ArmDynamics, 2> dyn;
    model.compute(q, qd, width, &dyn);
    mj_fullM(m, M.data(), d->qM);
    for (int a = 0; a < 2; ++a) {
      const ArmDynamics& k = dyn[a];
      int site = scene.tcp_site(a);
      Eigen::Vector3d p(d->site_xpos[3 * site], d->site_xpos[3 * site + 1], d->site_xpos[3 * site + 2]);
      Eigen::Matrix3d R;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) R(r, c) = d->site_xmat[9 * site + 3 * r + c];
      worst_pose = std::max(worst_pose, (p - k.tool.translation()).norm());
      worst_pose = std::max(worst_pose, (R - k.tool.linear()).norm());
      mj_jacSite(m, d, jacp.data(), jacr.data(), site);
      for (int j = 0; j < 7; ++j) {
        int col = scene.arm_dof(a, j);
        for (int r = 0; r < 3; ++r) {
          worst_J = std::max(worst_J, std::abs(jacp[r * m->nv + col] - k.J(r, j)));
          worst_J = std::max(worst_J, std::abs(jacr[r * m->nv + col] - k.J(3 + r, j)));
        }
        for (int i = 0; i < 7; ++i)
          worst_M = std::max(worst_M, std::abs(M[scene.arm_dof(a, i) * m->nv + col] - k.M(i, j)));
        worst_h = std::max(worst_h, std::abs(d->qfrc_bias[col] - k.h[j]));
      }
    }
  }
  EXPECT_LT(worst_pose, 1e-6);
  EXPECT_LT(worst_J, 1e-6);
  EXPECT_LT(worst_M, 1e-6);
  EXPECT_LT(worst_h, 1e-6);
  std::printf("worst differences: pose %.2e, J %.2e, M %.2e, h %.2e\n", worst_pose, worst_J, worst_M, worst_h);
}

TEST(ModelAgreement, ArmatureLimitsAndBasesAgree) {
  Scene scene({default_models_dir(), "chair", 1.0});
  DualArmModel model;
  const mjModel* m = scene.model();
  for (int a = 0; a < 2; ++a) {
    const ArmLimits& l = model.arm(a).limits();
    std::string p = a == 0 ? "l" : "r";
    for (int j = 0; j < 7; ++j) {
      int jid = mj_name2id(m, mjOBJ_JOINT, (p + "_joint" + std::to_string(j + 1)).c_str());
      EXPECT_DOUBLE_EQ(m->dof_armature[m->jnt_dofadr[jid]], RobotModel::kArmature);
      EXPECT_DOUBLE_EQ(m->jnt_range[2 * jid], l.q_min[j]);
      EXPECT_DOUBLE_EQ(m->jnt_range[2 * jid + 1], l.q_max[j]);
      int act = mj_name2id(m, mjOBJ_ACTUATOR, (p + "_tau" + std::to_string(j + 1)).c_str());
      EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * act + 1], l.tau_max[j]);
    }
    int base = mj_name2id(m, mjOBJ_BODY, (p + "_link0").c_str());
    Eigen::Vector3d pos(m->body_pos[3 * base], m->body_pos[3 * base + 1], m->body_pos[3 * base + 2]);
    EXPECT_LT((pos - model.arm(a).base().translation()).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace davil
