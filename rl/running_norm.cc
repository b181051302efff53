#include "rl/running_norm.h"

namespace davil::rl {

RunningNorm::RunningNorm(int dim, double c) : mean(Eigen::VectorXd::Zero(dim)), var(Eigen::VectorXd::Ones(dim)), clip(c) {}

void RunningNorm::update(const Eigen::MatrixXd& batch) {
  const double n = double(batch.cols());
  if (n == 0) return;
  Eigen::VectorXd bm = batch.rowwise().mean();
  Eigen::VectorXd bv = (batch.colwise() - bm).array().square().rowwise().sum() / n;
  Eigen::VectorXd delta = bm - mean;
  double tot = count + n;
  mean += delta * (n / tot);
  var = (var * count + bv * n + delta.array().square().matrix() * (count * n / tot)) / tot;
  count = tot;
}

void RunningNorm::normalize(const Eigen::VectorXd& x, Eigen::VectorXd* out) const {
  out->resize(x.size());
  out->array() = ((x - mean).array() / (var.array() + 1e-8).sqrt()).cwiseMax(-clip).cwiseMin(clip);
}

}  // namespace davil::rl
