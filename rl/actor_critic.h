// ActorCritic: the paper's network. A shared feature extractor (an MLP of 4 Linear layers, tanh
// after each) feeds a policy head and a value head (5 Linear layers each, tanh between them,
// linear output): the policy head's output is the logits of the multi-categorical action, the
// value head's the state value. Observations arrive already normalised (RunningNorm).
#pragma once
#include <cstdint>
#include <vector>

#include "rl/mlp.h"
#include "rl/multi_categorical.h"

namespace davil::rl {

struct NetShape {
  int obs_dim = 0;
  std::vector<int> extractor;  // widths of the extractor's layers (4 in the paper)
  std::vector<int> head;       // hidden widths of each head (4 hidden + the output = 5 layers)
  std::vector<int> bins;       // bins per action axis
};

struct Decision {
  std::vector<int> action;
  double log_prob = 0, value = 0;
};

class ActorCritic {
 public:
  ActorCritic() = default;
  // Orthogonal initialisation from `seed`: gain sqrt(2) in hidden layers, 0.01 on the policy
  // output (near-uniform first actions), 1 on the value output.
  ActorCritic(const NetShape& shape, uint64_t seed);
  const NetShape& shape() const { return shape_; }
  const MultiCategorical& dist() const { return dist_; }

  // Training: a batch of observations (one per column) -> logits (Σ bins x B) and values (1 x B).
  void forward(const MatrixXd& obs, MatrixXd* logits, Eigen::RowVectorXd* values);
  void backward(const MatrixXd& d_logits, const Eigen::RowVectorXd& d_values);
  void zero_grad();
  std::vector<ParamRef> params();
  int64_t num_params();

  // One decision (batch 1). Not thread-safe (scratch buffers): one copy per thread. The value
  // head runs only when asked (training needs it, serving does not).
  Decision act(const VectorXd& obs, std::mt19937_64& rng, bool greedy, bool with_value = true) const;
  void logits(const VectorXd& obs, VectorXd* logits) const;

  // The three MLPs in file order: extractor, policy head, value head.
  std::vector<Mlp*> mlps() { return {&extractor_, &policy_, &value_}; }
  std::vector<const Mlp*> mlps() const { return {&extractor_, &policy_, &value_}; }

 private:
  NetShape shape_;
  Mlp extractor_, policy_, value_;
  MultiCategorical dist_;
  mutable VectorXd f_, z_, v_;
};

}  // namespace davil::rl
