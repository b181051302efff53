// Mlp: a multilayer perceptron on batches (one sample per column): Linear layers with tanh
// between them (and optionally after the last), orthogonally initialised as in the PPO
// literature. forward() keeps what backward() needs; backward() accumulates parameter
// gradients and returns the gradient with respect to the input. infer() is the batch-1 path
// for decisions, with no caches and no allocation after the first call.
#pragma once
#include <Eigen/Dense>
#include <cstdint>
#include <random>
#include <vector>

namespace davil::rl {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// A parameter block and its gradient, for the optimiser and gradient-norm clipping.
struct ParamRef {
  double* value;
  double* grad;
  Eigen::Index size;
};

struct Linear {
  MatrixXd W, gW;  // out x in
  VectorXd b, gb;
  MatrixXd x;      // input of the last forward()

  Linear() = default;
  Linear(int in, int out);
  void forward(const MatrixXd& X, MatrixXd* Y);
  // dY: gradient w.r.t. the output; accumulates gW, gb; writes dX unless null.
  void backward(const MatrixXd& dY, MatrixXd* dX);
  int in() const { return int(W.cols()); }
  int out() const { return int(W.rows()); }
};

// Element-wise tanh; backward from the cached output.
struct Tanh {
  MatrixXd y;
  void forward(const MatrixXd& X, MatrixXd* Y);
  void backward(const MatrixXd& dY, MatrixXd* dX) const;
};

class Mlp {
 public:
  Mlp() = default;
  // sizes = {in, hidden..., out}: sizes.size() - 1 Linear layers, tanh after each but the last
  // unless activate_last.
  Mlp(const std::vector<int>& sizes, bool activate_last);
  // Orthogonal weights (rows or columns orthonormal) scaled by gain, zero biases.
  void init(std::mt19937_64& rng, double hidden_gain, double last_gain);
  const MatrixXd& forward(const MatrixXd& X);
  MatrixXd backward(const MatrixXd& dY);
  void infer(const VectorXd& x, VectorXd* y) const;
  void zero_grad();
  void params(std::vector<ParamRef>* out);
  std::vector<Linear>& layers() { return layers_; }
  const std::vector<Linear>& layers() const { return layers_; }
  bool activate_last() const { return activate_last_; }
  int in() const { return layers_.front().in(); }
  int out() const { return layers_.back().out(); }

 private:
  std::vector<Linear> layers_;
  std::vector<Tanh> acts_;
  std::vector<MatrixXd> h_;  // outputs, per layer
  bool activate_last_ = false;
  mutable std::vector<VectorXd> scratch_;
};

// Orthogonal matrix rows x cols times gain, from standard normal draws (Saxe et al.).
MatrixXd orthogonal(int rows, int cols, double gain, std::mt19937_64& rng);
// A standard normal draw that is the same on every platform (Box-Muller on the raw engine).
double normal(std::mt19937_64& rng);
double uniform01(std::mt19937_64& rng);

}  // namespace davil::rl
