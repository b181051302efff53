#include "rl/multi_categorical.h"

#include <cmath>
#include <stdexcept>

#include "rl/mlp.h"

namespace davil::rl {

namespace {
// log-softmax of one segment, stable.
void log_softmax(const Eigen::Ref<const Eigen::VectorXd>& z, Eigen::VectorXd* out) {
  double m = z.maxCoeff();
  double lse = m + std::log((z.array() - m).exp().sum());
  *out = z.array() - lse;
}
}  // namespace

MultiCategorical::MultiCategorical(std::vector<int> sizes) : sizes_(std::move(sizes)) {
  for (int n : sizes_) {
    if (n < 1) throw std::invalid_argument("a categorical needs at least one bin");
    offset_.push_back(total_);
    total_ += n;
  }
}

double MultiCategorical::log_prob(const Eigen::Ref<const Eigen::VectorXd>& logits, const std::vector<int>& action) const {
  double s = 0;
  Eigen::VectorXd lp;
  for (int d = 0; d < dims(); ++d) {
    log_softmax(logits.segment(offset_[d], sizes_[d]), &lp);
    s += lp[action[d]];
  }
  return s;
}

double MultiCategorical::entropy(const Eigen::Ref<const Eigen::VectorXd>& logits) const {
  double h = 0;
  Eigen::VectorXd lp;
  for (int d = 0; d < dims(); ++d) {
    log_softmax(logits.segment(offset_[d], sizes_[d]), &lp);
    h -= (lp.array().exp() * lp.array()).sum();
  }
  return h;
}

void MultiCategorical::sample(const Eigen::Ref<const Eigen::VectorXd>& logits, std::mt19937_64& rng, bool greedy,
                              std::vector<int>* action) const {
  action->resize(dims());
  Eigen::VectorXd lp;
  for (int d = 0; d < dims(); ++d) {
    log_softmax(logits.segment(offset_[d], sizes_[d]), &lp);
    int pick = 0;
    if (greedy) {
      lp.maxCoeff(&pick);
    } else {
      // Inverse CDF on one uniform draw per axis (the same on every platform).
      double u = uniform01(rng), c = 0;
      pick = sizes_[d] - 1;
      for (int i = 0; i < sizes_[d]; ++i) {
        c += std::exp(lp[i]);
        if (u < c) {
          pick = i;
          break;
        }
      }
    }
    (*action)[d] = pick;
  }
}

void MultiCategorical::grad(const Eigen::Ref<const Eigen::VectorXd>& logits, const std::vector<int>& action, double a,
                            double e, Eigen::Ref<Eigen::VectorXd> g) const {
  Eigen::VectorXd lp;
  for (int d = 0; d < dims(); ++d) {
    log_softmax(logits.segment(offset_[d], sizes_[d]), &lp);
    Eigen::ArrayXd p = lp.array().exp();
    double h = -(p * lp.array()).sum();
    auto gs = g.segment(offset_[d], sizes_[d]);
    // d log p_a / dz = onehot(a) - p;  d H / dz_j = -p_j (log p_j + H).
    gs.array() -= a * p;
    gs[action[d]] += a;
    gs.array() -= e * p * (lp.array() + h);
  }
}

}  // namespace davil::rl
