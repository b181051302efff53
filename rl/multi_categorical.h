// MultiCategorical: the paper's action distribution - one linear head whose Σ n_i logits are
// split into independent categoricals, one per stiffness axis; the log-probability and the
// entropy of a joint action are the sums over the axes.
#pragma once
#include <Eigen/Dense>
#include <random>
#include <vector>

namespace davil::rl {

class MultiCategorical {
 public:
  MultiCategorical() = default;
  explicit MultiCategorical(std::vector<int> sizes);
  int dims() const { return int(sizes_.size()); }
  int total() const { return total_; }
  const std::vector<int>& sizes() const { return sizes_; }

  // For one column of logits:
  double log_prob(const Eigen::Ref<const Eigen::VectorXd>& logits, const std::vector<int>& action) const;
  double entropy(const Eigen::Ref<const Eigen::VectorXd>& logits) const;
  // Samples each axis (or takes its most likely bin when greedy).
  void sample(const Eigen::Ref<const Eigen::VectorXd>& logits, std::mt19937_64& rng, bool greedy,
              std::vector<int>* action) const;
  // Gradient of a * log_prob(action) + e * entropy with respect to the logits, added to g.
  void grad(const Eigen::Ref<const Eigen::VectorXd>& logits, const std::vector<int>& action, double a, double e,
            Eigen::Ref<Eigen::VectorXd> g) const;

 private:
  std::vector<int> sizes_, offset_;
  int total_ = 0;
};

}  // namespace davil::rl
