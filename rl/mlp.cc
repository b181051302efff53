#include "rl/mlp.h"

#include <cmath>
#include <stdexcept>

namespace davil::rl {

double uniform01(std::mt19937_64& rng) { return double(rng() >> 11) * (1.0 / 9007199254740992.0); }

double normal(std::mt19937_64& rng) {
  double u1 = uniform01(rng), u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(6.283185307179586 * u2);
}

MatrixXd orthogonal(int rows, int cols, double gain, std::mt19937_64& rng) {
  int n = std::max(rows, cols), m = std::min(rows, cols);
  MatrixXd a(n, m);
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) a(i, j) = normal(rng);
  Eigen::HouseholderQR<MatrixXd> qr(a);
  MatrixXd q = qr.householderQ() * MatrixXd::Identity(n, m);
  // Sign fix so the result is uniformly distributed (and independent of the QR's sign choice).
  VectorXd d = qr.matrixQR().diagonal().head(m);
  for (int j = 0; j < m; ++j)
    if (d[j] < 0) q.col(j) = -q.col(j);
  return gain * (rows >= cols ? q : MatrixXd(q.transpose()));
}

Linear::Linear(int in, int out) : W(MatrixXd::Zero(out, in)), gW(MatrixXd::Zero(out, in)), b(VectorXd::Zero(out)), gb(VectorXd::Zero(out)) {}

void Linear::forward(const MatrixXd& X, MatrixXd* Y) {
  x = X;
  Y->noalias() = W * X;
  Y->colwise() += b;
}

void Linear::backward(const MatrixXd& dY, MatrixXd* dX) {
  gW.noalias() += dY * x.transpose();
  gb += dY.rowwise().sum();
  if (dX) dX->noalias() = W.transpose() * dY;
}

void Tanh::forward(const MatrixXd& X, MatrixXd* Y) {
  *Y = X.array().tanh();
  y = *Y;
}

void Tanh::backward(const MatrixXd& dY, MatrixXd* dX) const { *dX = dY.array() * (1.0 - y.array().square()); }

Mlp::Mlp(const std::vector<int>& sizes, bool activate_last) : activate_last_(activate_last) {
  if (sizes.size() < 2) throw std::invalid_argument("an MLP needs an input and an output size");
  for (size_t i = 0; i + 1 < sizes.size(); ++i) {
    if (sizes[i] <= 0 || sizes[i + 1] <= 0) throw std::invalid_argument("MLP layer sizes must be positive");
    layers_.emplace_back(sizes[i], sizes[i + 1]);
  }
  acts_.resize(layers_.size());
  h_.resize(layers_.size());
}

void Mlp::init(std::mt19937_64& rng, double hidden_gain, double last_gain) {
  for (size_t i = 0; i < layers_.size(); ++i) {
    Linear& l = layers_[i];
    l.W = orthogonal(l.out(), l.in(), i + 1 == layers_.size() ? last_gain : hidden_gain, rng);
    l.b.setZero();
  }
}

namespace {
bool activated(size_t i, size_t n, bool last) { return i + 1 < n || last; }
}  // namespace

const MatrixXd& Mlp::forward(const MatrixXd& X) {
  const MatrixXd* in = &X;
  MatrixXd pre;
  for (size_t i = 0; i < layers_.size(); ++i) {
    if (activated(i, layers_.size(), activate_last_)) {
      layers_[i].forward(*in, &pre);
      acts_[i].forward(pre, &h_[i]);
    } else {
      layers_[i].forward(*in, &h_[i]);
    }
    in = &h_[i];
  }
  return h_.back();
}

MatrixXd Mlp::backward(const MatrixXd& dY) {
  MatrixXd g = dY, tmp;
  for (size_t k = layers_.size(); k-- > 0;) {
    if (activated(k, layers_.size(), activate_last_)) {
      acts_[k].backward(g, &tmp);
      g.swap(tmp);
    }
    layers_[k].backward(g, &tmp);
    g.swap(tmp);
  }
  return g;
}

void Mlp::infer(const VectorXd& x, VectorXd* y) const {
  if (scratch_.size() != layers_.size()) {
    scratch_.resize(layers_.size());
    for (size_t i = 0; i < layers_.size(); ++i) scratch_[i].resize(layers_[i].out());
  }
  const VectorXd* in = &x;
  for (size_t i = 0; i < layers_.size(); ++i) {
    VectorXd& h = scratch_[i];
    h.noalias() = layers_[i].W * *in;
    h += layers_[i].b;
    if (activated(i, layers_.size(), activate_last_)) h.array() = h.array().tanh();
    in = &h;
  }
  y->resize(scratch_.back().size());
  *y = scratch_.back();
}

void Mlp::zero_grad() {
  for (Linear& l : layers_) {
    l.gW.setZero();
    l.gb.setZero();
  }
}

void Mlp::params(std::vector<ParamRef>* out) {
  for (Linear& l : layers_) {
    out->push_back({l.W.data(), l.gW.data(), l.W.size()});
    out->push_back({l.b.data(), l.gb.data(), l.b.size()});
  }
}

}  // namespace davil::rl
