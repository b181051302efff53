#include "rl/ppo.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace davil::rl {

void Rollout::clear() { *this = Rollout(); }

void Rollout::append(const Rollout& o) {
  obs.insert(obs.end(), o.obs.begin(), o.obs.end());
  action.insert(action.end(), o.action.begin(), o.action.end());
  log_prob.insert(log_prob.end(), o.log_prob.begin(), o.log_prob.end());
  value.insert(value.end(), o.value.begin(), o.value.end());
  reward.insert(reward.end(), o.reward.begin(), o.reward.end());
  last.insert(last.end(), o.last.begin(), o.last.end());
}

void gae(const Rollout& r, double gamma, double lambda, std::vector<double>* adv, std::vector<double>* ret) {
  const size_t n = r.size();
  adv->assign(n, 0);
  ret->assign(n, 0);
  double next_adv = 0, next_value = 0;
  for (size_t k = n; k-- > 0;) {
    if (r.last[k]) next_adv = next_value = 0;  // terminal: nothing after it
    double delta = r.reward[k] + gamma * next_value - r.value[k];
    next_adv = delta + gamma * lambda * next_adv;
    (*adv)[k] = next_adv;
    (*ret)[k] = next_adv + r.value[k];
    next_value = r.value[k];
  }
}

LossTerms ppo_loss(ActorCritic& net, const MatrixXd& obs, const std::vector<std::vector<int>>& action,
                   const VectorXd& old_log_prob, const VectorXd& adv, const VectorXd& ret, const PpoConfig& cfg,
                   bool backward) {
  const int B = int(obs.cols());
  MatrixXd logits;
  Eigen::RowVectorXd values;
  net.forward(obs, &logits, &values);
  const MultiCategorical& dist = net.dist();
  MatrixXd d_logits = MatrixXd::Zero(logits.rows(), B);
  Eigen::RowVectorXd d_values(B);
  LossTerms L;
  for (int i = 0; i < B; ++i) {
    double lp = dist.log_prob(logits.col(i), action[i]);
    double h = dist.entropy(logits.col(i));
    double log_ratio = lp - old_log_prob[i];
    double ratio = std::exp(log_ratio);
    double unclipped = ratio * adv[i];
    double clipped = std::clamp(ratio, 1 - cfg.clip, 1 + cfg.clip) * adv[i];
    L.policy -= std::min(unclipped, clipped) / B;
    // The min takes the unclipped branch (gradient ratio * A) unless clipping bounds it.
    bool flat = clipped < unclipped && (ratio < 1 - cfg.clip || ratio > 1 + cfg.clip);
    double dlp = flat ? 0.0 : -ratio * adv[i] / B;
    double err = values[i] - ret[i];
    L.value += err * err / B;
    L.entropy += h / B;
    L.approx_kl += ((ratio - 1) - log_ratio) / B;
    L.clip_fraction += (std::abs(ratio - 1) > cfg.clip ? 1.0 : 0.0) / B;
    if (backward) {
      // total = policy + c_v value - c_e entropy
      dist.grad(logits.col(i), action[i], dlp, -cfg.entropy_coef / B, d_logits.col(i));
      d_values[i] = cfg.value_coef * 2 * err / B;
    }
  }
  L.total = L.policy + cfg.value_coef * L.value - cfg.entropy_coef * L.entropy;
  if (backward) net.backward(d_logits, d_values);
  return L;
}

double learning_rate_at(const PpoConfig& cfg, double progress) {
  if (cfg.learning_rate_final < 0) return cfg.learning_rate;
  const double p = std::clamp(progress, 0.0, 1.0);
  return cfg.learning_rate + (cfg.learning_rate_final - cfg.learning_rate) * p;
}

LossTerms minibatch_gradient(ActorCritic& net, const Rollout& r, const std::vector<double>& adv,
                             const std::vector<double>& ret, const std::vector<int>& idx, const PpoConfig& cfg) {
  const int b = int(idx.size());
  const int dim = int(r.obs[size_t(idx[0])].size());
  MatrixXd obs(dim, b);
  std::vector<std::vector<int>> act(static_cast<size_t>(b));
  VectorXd olp(b), a(b), rt(b);
  for (int j = 0; j < b; ++j) {
    const size_t k = size_t(idx[size_t(j)]);
    obs.col(j) = r.obs[k];
    act[size_t(j)] = r.action[k];
    olp[j] = r.log_prob[k];
    a[j] = adv[k];
    rt[j] = ret[k];
  }
  double mean = a.mean(), sd = std::sqrt((a.array() - mean).square().sum() / (b - 1));
  a = (a.array() - mean) / (sd + 1e-8);
  net.zero_grad();
  return ppo_loss(net, obs, act, olp, a, rt, cfg, true);
}

namespace {
void add(LossTerms* sum, const LossTerms& L) {
  sum->total += L.total;
  sum->policy += L.policy;
  sum->value += L.value;
  sum->entropy += L.entropy;
  sum->approx_kl += L.approx_kl;
  sum->clip_fraction += L.clip_fraction;
}
LossTerms mean_of(const LossTerms& s, int n) {
  if (n == 0) return s;
  return {s.total / n, s.policy / n, s.value / n, s.entropy / n, s.approx_kl / n, s.clip_fraction / n};
}
}  // namespace

UpdateStats ppo_update(ActorCritic& net, Adam& adam, const Rollout& r, const PpoConfig& cfg, uint64_t seed,
                       double progress) {
  std::vector<double> adv, ret;
  gae(r, cfg.gamma, cfg.lambda, &adv, &ret);
  const int n = int(r.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(seed);
  std::vector<ParamRef> params = net.params();
  UpdateStats st;
  st.learning_rate = learning_rate_at(cfg, progress);
  LossTerms all;
  for (int epoch = 0; epoch < cfg.epochs && !st.stopped_early; ++epoch) {
    // Fisher-Yates with our own uniform draw: the same order on every platform.
    for (int i = n - 1; i > 0; --i) std::swap(order[i], order[int(uniform01(rng) * (i + 1))]);
    LossTerms sum;
    double gn = 0;
    int batches = 0;
    for (int s = 0; s < n; s += cfg.minibatch) {
      const int b = std::min(cfg.minibatch, n - s);
      if (b < 2) continue;  // a lone sample has no advantage spread to normalise
      std::vector<int> idx(order.begin() + s, order.begin() + s + b);
      LossTerms L = minibatch_gradient(net, r, adv, ret, idx, cfg);
      // The policy has moved too far from the one that collected the rollout: stop before this step.
      if (cfg.target_kl > 0 && L.approx_kl > 1.5 * cfg.target_kl) {
        st.stopped_early = true;
        break;
      }
      const double g = Adam::clip_grad_norm(params, cfg.max_grad_norm);
      adam.step(params, st.learning_rate);
      gn += g;
      add(&sum, L);
      ++batches;
    }
    if (batches) {
      st.loss = mean_of(sum, batches);
      st.grad_norm = gn / batches;
      st.epochs_run = epoch + 1;
      add(&all, sum);
      st.minibatches += batches;
    }
  }
  st.loss_mean = mean_of(all, st.minibatches);  // SB3's figures: every minibatch stepped, all epochs
  // How much of the returns' variance the value function (before the update) explains.
  double mr = 0, vr = 0, ve = 0;
  for (int k = 0; k < n; ++k) mr += ret[k] / n;
  for (int k = 0; k < n; ++k) {
    vr += (ret[k] - mr) * (ret[k] - mr);
    ve += (ret[k] - r.value[k]) * (ret[k] - r.value[k]);
  }
  st.explained_variance = vr > 0 ? 1 - ve / vr : 0;
  return st;
}

}  // namespace davil::rl
