#include "rl/adam.h"

#include <cmath>

namespace davil::rl {

double Adam::clip_grad_norm(const std::vector<ParamRef>& params, double max_norm) {
  double s = 0;
  for (const ParamRef& p : params) s += Eigen::Map<const Eigen::VectorXd>(p.grad, p.size).squaredNorm();
  double norm = std::sqrt(s);
  if (max_norm > 0 && norm > max_norm) {
    double f = max_norm / (norm + 1e-6);
    for (const ParamRef& p : params) Eigen::Map<Eigen::VectorXd>(p.grad, p.size) *= f;
  }
  return norm;
}

void Adam::step(const std::vector<ParamRef>& params, double lr) {
  Eigen::Index n = 0;
  for (const ParamRef& p : params) n += p.size;
  if (m.size() != n) {
    m = Eigen::VectorXd::Zero(n);
    v = Eigen::VectorXd::Zero(n);
    t = 0;
  }
  ++t;
  const double c1 = 1 - std::pow(beta1, double(t)), c2 = 1 - std::pow(beta2, double(t));
  Eigen::Index o = 0;
  for (const ParamRef& p : params) {
    Eigen::Map<Eigen::VectorXd> w(p.value, p.size);
    Eigen::Map<const Eigen::VectorXd> g(p.grad, p.size);
    auto mb = m.segment(o, p.size);
    auto vb = v.segment(o, p.size);
    mb = beta1 * mb + (1 - beta1) * g;
    vb = beta2 * vb + (1 - beta2) * g.cwiseProduct(g);
    w.array() -= lr * (mb.array() / c1) / ((vb.array() / c2).sqrt() + eps);
    o += p.size;
  }
}

}  // namespace davil::rl
