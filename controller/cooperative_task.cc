#include "controller/cooperative_task.h"

#include <algorithm>

namespace davil {

Matrix6d grasp_block(const Eigen::Vector3d& r) {
  Matrix6d g = Matrix6d::Identity();
  g(3, 1) = -r.z();  // the lower left block is [r]x: r x f
  g(3, 2) = r.y();
  g(4, 0) = r.z();
  g(4, 2) = -r.x();
  g(5, 0) = -r.y();
  g(5, 1) = r.x();
  return g;
}

namespace {

// The part of both hands' 6-vectors a rigid motion of the object explains (least squares).
void rigid_part(const std::array<Matrix6d, 2>& G, const Eigen::LDLT<Matrix6d>& GGt, const std::array<Vector6d, 2>& v,
                std::array<Vector6d, 2>* rigid) {
  const Vector6d x = GGt.solve(G[0] * v[0] + G[1] * v[1]);
  for (int a = 0; a < 2; ++a) (*rigid)[a] = G[a].transpose() * x;
}

// Clips the force and the torque of a wrench to their norms' caps, keeping their directions.
void cap(Vector6d* w, double f_max, double tau_max) {
  const double f = w->head<3>().norm(), t = w->tail<3>().norm();
  if (f > f_max) w->head<3>() *= f_max / f;
  if (t > tau_max) w->tail<3>() *= tau_max / t;
}

}  // namespace

void cooperative_accelerations(const std::array<Eigen::Vector3d, 2>& p, const std::array<ImpedanceTerms, 2>& terms,
                               const std::array<Vector6d, 2>& K, const CooperativeConfig& cfg, double dt,
                               CooperativeTerms* out) {
  const Eigen::Vector3d c = 0.5 * (p[0] + p[1]);
  const std::array<Matrix6d, 2> G{grasp_block(p[0] - c), grasp_block(p[1] - c)};
  const Matrix6d GGt = G[0] * G[0].transpose() + G[1] * G[1].transpose();
  const Eigen::LDLT<Matrix6d> GGt_ldlt(GGt);
  std::array<Vector6d, 2> e_r, ed_r;
  rigid_part(G, GGt_ldlt, {terms[0].e, terms[1].e}, &e_r);
  rigid_part(G, GGt_ldlt, {terms[0].ed, terms[1].ed}, &ed_r);
  Vector6d w = Vector6d::Zero();
  Matrix6d lambda_o = Matrix6d::Zero();
  for (int a = 0; a < 2; ++a) {
    const ImpedanceTerms& t = terms[a];
    w += G[a] * (K[a].cwiseProduct(e_r[a]) + t.D * ed_r[a]);
    lambda_o += G[a] * t.Lambda * G[a].transpose();
  }
  if (!out->load_started) {
    out->load = w;
    out->load_started = true;
  } else {
    out->load += std::min(dt / cfg.load_filter_s, 1.0) * (w - out->load);
  }
  const Vector6d share = GGt_ldlt.solve(out->load);  // hand a's load wrench: G_a' share
  out->object_acceleration = lambda_o.ldlt().solve(w - out->load);
  for (int a = 0; a < 2; ++a) {
    const ImpedanceTerms& t = terms[a];
    const Vector6d k_i = K[a].cwiseMin(cfg.k_internal_max).cwiseMax(0.0);
    const Vector6d sqrt_k = k_i.cwiseSqrt();
    const Matrix6d d_i = t.sqrt_Lambda * sqrt_k.asDiagonal() + sqrt_k.asDiagonal() * t.sqrt_Lambda;
    Vector6d f_i = k_i.cwiseProduct(t.e - e_r[a]) + d_i * (t.ed - ed_r[a]);
    cap(&f_i, cfg.f_internal_max, cfg.tau_internal_max);
    out->internal[a] = f_i;
    out->xdd[a] = G[a].transpose() * out->object_acceleration + t.Lambda_inv * (G[a].transpose() * share + f_i);
  }
}

}  // namespace davil
