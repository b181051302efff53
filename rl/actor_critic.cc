#include "rl/actor_critic.h"

#include <cmath>
#include <stdexcept>

namespace davil::rl {

namespace {
std::vector<int> chain(int in, const std::vector<int>& hidden, int out) {
  std::vector<int> s{in};
  s.insert(s.end(), hidden.begin(), hidden.end());
  if (out > 0) s.push_back(out);
  return s;
}
}  // namespace

ActorCritic::ActorCritic(const NetShape& shape, uint64_t seed) : shape_(shape), dist_(shape.bins) {
  if (shape.obs_dim <= 0 || shape.extractor.empty() || shape.head.empty() || shape.bins.empty())
    throw std::invalid_argument("network shape needs an observation size, extractor and head widths and bins");
  extractor_ = Mlp(chain(shape.obs_dim, shape.extractor, 0), true);
  policy_ = Mlp(chain(shape.extractor.back(), shape.head, dist_.total()), false);
  value_ = Mlp(chain(shape.extractor.back(), shape.head, 1), false);
  std::mt19937_64 rng(seed);
  extractor_.init(rng, std::sqrt(2.0), std::sqrt(2.0));
  policy_.init(rng, std::sqrt(2.0), 0.01);
  value_.init(rng, std::sqrt(2.0), 1.0);
}

void ActorCritic::forward(const MatrixXd& obs, MatrixXd* logits, Eigen::RowVectorXd* values) {
  const MatrixXd& f = extractor_.forward(obs);
  *logits = policy_.forward(f);
  *values = value_.forward(f);
}

void ActorCritic::backward(const MatrixXd& d_logits, const Eigen::RowVectorXd& d_values) {
  MatrixXd df = policy_.backward(d_logits);
  df += value_.backward(d_values);
  extractor_.backward(df);
}

void ActorCritic::zero_grad() {
  for (Mlp* m : mlps()) m->zero_grad();
}

std::vector<ParamRef> ActorCritic::params() {
  std::vector<ParamRef> p;
  for (Mlp* m : mlps()) m->params(&p);
  return p;
}

int64_t ActorCritic::num_params() {
  int64_t n = 0;
  for (const ParamRef& p : params()) n += p.size;
  return n;
}

void ActorCritic::logits(const VectorXd& obs, VectorXd* logits) const {
  extractor_.infer(obs, &f_);
  policy_.infer(f_, logits);
}

Decision ActorCritic::act(const VectorXd& obs, std::mt19937_64& rng, bool greedy, bool with_value) const {
  extractor_.infer(obs, &f_);
  policy_.infer(f_, &z_);
  Decision d;
  if (with_value) {
    value_.infer(f_, &v_);
    d.value = v_[0];
  }
  dist_.sample(z_, rng, greedy, &d.action);
  d.log_prob = dist_.log_prob(z_, d.action);
  return d;
}

}  // namespace davil::rl
