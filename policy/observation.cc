#include "policy/observation.h"

#include <cmath>

namespace davil {

namespace {
void put_quat(Eigen::Quaterniond q, double* o) {
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // one sign for one rotation
  o[0] = q.w();
  o[1] = q.x();
  o[2] = q.y();
  o[3] = q.z();
}
}  // namespace

void sinusoidal_embedding(double pos, double* out8) {
  for (int i = 0; i < 4; ++i) {
    double w = pos / std::pow(10000.0, 2.0 * i / 8.0);
    out8[2 * i] = std::sin(w);
    out8[2 * i + 1] = std::cos(w);
  }
}

void build_observation(const ArmStateView& s, const Plan& plan, double dt, const Vector6d& k_prev, int64_t decision,
                       Eigen::VectorXd* obs, bool with_goal) {
  obs->resize(observation_size(with_goal));
  double* o = obs->data();
  PlanSample ref;
  plan.sample(double(s.tick) * dt, &ref);
  for (int a = 0; a < 2; ++a) {
    const Pose& r = ref.ee[a].pose;
    Eigen::Vector3d dp = r.p - s.tool[a].p;
    for (int k = 0; k < 3; ++k) o[7 * a + k] = dp[k];
    put_quat(r.q.conjugate() * s.tool[a].q, o + 7 * a + 3);
  }
  for (int k = 0; k < 3; ++k) o[14 + k] = s.object.p[k];
  put_quat(s.object.q, o + 17);
  for (int i = 0; i < 14; ++i) o[21 + i] = s.q[i];
  for (int a = 0; a < 2; ++a)
    for (int k = 0; k < 6; ++k) o[35 + 6 * a + k] = s.wrench[a][k];
  for (int k = 0; k < 6; ++k) o[47 + k] = std::log(k_prev[k]);
  sinusoidal_embedding(double(decision), o + 53);
  sinusoidal_embedding(plan.mass, o + 61);
  if (!with_goal) return;
  const Pose goal = plan.phases.empty() ? s.object : plan.phases.back().end;
  for (int k = 0; k < 3; ++k) o[kObsDim + k] = goal.p[k] - s.object.p[k];
  put_quat(s.object.q.conjugate() * goal.q, o + kObsDim + 3);
}

}  // namespace davil
