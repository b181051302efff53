#include "policy/train_config.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "robot/stiffness_bins.h"

namespace davil {

namespace {

struct Field {
  std::function<std::string(const TrainConfig&)> get;
  std::function<void(TrainConfig&, const std::string&)> set;  // throws std::invalid_argument
  // Keys added after the committed policies were trained: may be missing (then their default,
  // the old behaviour), and the canonical text leaves them out while they hold it - so an old
  // policy file's config, and its hash, read and re-run unchanged.
  std::function<bool(const TrainConfig&)> at_old_default = nullptr;
};

// An optional key (see Field::at_old_default).
Field optional(Field f, std::function<bool(const TrainConfig&)> at_default) {
  f.at_old_default = std::move(at_default);
  return f;
}

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

double to_num(const std::string& s) {
  size_t used = 0;
  double v = std::stod(s, &used);
  if (used != s.size() || !std::isfinite(v)) throw std::invalid_argument("not a finite number");
  return v;
}

std::vector<int> to_widths(const std::string& s) {
  std::vector<int> w;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) {
    double v = to_num(item);
    if (v < 1 || v > 4096 || v != std::floor(v)) throw std::invalid_argument("widths are integers in 1..4096");
    w.push_back(int(v));
  }
  if (w.empty()) throw std::invalid_argument("no widths");
  return w;
}

std::string widths(const std::vector<int>& w) {
  std::string s;
  for (size_t i = 0; i < w.size(); ++i) s += (i ? "," : "") + std::to_string(w[i]);
  return s;
}

Field real(double TrainConfig::*m, double lo, double hi) {
  return {[m](const TrainConfig& c) { return num(c.*m); },
          [m, lo, hi](TrainConfig& c, const std::string& s) {
            double v = to_num(s);
            if (v < lo || v > hi) throw std::invalid_argument("must be in [" + num(lo) + ", " + num(hi) + "]");
            c.*m = v;
          }};
}

template <class S>
Field sub(S TrainConfig::*part, double S::*m, double lo, double hi) {
  return {[part, m](const TrainConfig& c) { return num(c.*part.*m); },
          [part, m, lo, hi](TrainConfig& c, const std::string& s) {
            double v = to_num(s);
            if (v < lo || v > hi) throw std::invalid_argument("must be in [" + num(lo) + ", " + num(hi) + "]");
            c.*part.*m = v;
          }};
}

template <class S>
Field sub_int(S TrainConfig::*part, int S::*m, int lo, int hi) {
  return {[part, m](const TrainConfig& c) { return std::to_string(c.*part.*m); },
          [part, m, lo, hi](TrainConfig& c, const std::string& s) {
            double v = to_num(s);
            if (v < lo || v > hi || v != std::floor(v))
              throw std::invalid_argument("must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
            c.*part.*m = int(v);
          }};
}

Field int_field(int TrainConfig::*m, int lo, int hi) {
  return {[m](const TrainConfig& c) { return std::to_string(c.*m); },
          [m, lo, hi](TrainConfig& c, const std::string& s) {
            double v = to_num(s);
            if (v < lo || v > hi || v != std::floor(v))
              throw std::invalid_argument("must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
            c.*m = int(v);
          }};
}

const std::map<std::string, Field>& fields() {
  using R = RewardConfig;
  using P = rl::PpoConfig;
  static const std::map<std::string, Field> f = {
      {"extractor", {[](const TrainConfig& c) { return widths(c.extractor); },
                     [](TrainConfig& c, const std::string& s) { c.extractor = to_widths(s); }}},
      {"head", {[](const TrainConfig& c) { return widths(c.head); },
                [](TrainConfig& c, const std::string& s) { c.head = to_widths(s); }}},
      {"policy_rate_hz", real(&TrainConfig::policy_rate_hz, 20, 50)},
      {"episodes_per_update", {[](const TrainConfig& c) { return std::to_string(c.episodes_per_update); },
                               [](TrainConfig& c, const std::string& s) {
                                 double v = to_num(s);
                                 if (v < 1 || v > 1000 || v != std::floor(v)) throw std::invalid_argument("must be an integer in [1, 1000]");
                                 c.episodes_per_update = int(v);
                               }}},
      {"obs_clip", real(&TrainConfig::obs_clip, 1, 1e3)},
      {"init_bin_spread", real(&TrainConfig::init_bin_spread, 0, 100)},
      {"init_bin_center", optional({[](const TrainConfig& c) { return num(c.init_bin_center); },
                                    [](TrainConfig& c, const std::string& s) {
                                      const double v = to_num(s);
                                      const auto& b = StiffnessBins::policy().values;
                                      if (std::find(b[0].begin(), b[0].end(), v) == b[0].end() ||
                                          std::find(b[3].begin(), b[3].end(), v / 5) == b[3].end())
                                        throw std::invalid_argument("must be a translational stiffness bin whose fifth is a rotational one (1600, 3200, 6400, ...)");
                                      c.init_bin_center = v;
                                    }},
                                   [](const TrainConfig& c) { return c.init_bin_center == 1600; })},
      {"stiffness_bins", optional({[](const TrainConfig& c) { return c.stiffness_bins; },
                                   [](TrainConfig& c, const std::string& v) {
                                     if (v != "first" && v != "extended")
                                       throw std::invalid_argument("must be first (to 25600 N/m) or extended (to 100000 N/m)");
                                     c.stiffness_bins = v;
                                   }},
                                  [](const TrainConfig& c) { return c.stiffness_bins == "first"; })},
      {"stiffness_step_bins", optional({[](const TrainConfig& c) { return std::to_string(c.stiffness_step_bins); },
                                        [](TrainConfig& c, const std::string& s) {
                                          const double v = to_num(s);
                                          if (v < 0 || v > 20 || v != std::floor(v)) throw std::invalid_argument("must be an integer in [0, 20]");
                                          c.stiffness_step_bins = int(v);
                                        }},
                                       [](const TrainConfig& c) { return c.stiffness_step_bins == 0; })},
      {"observe_goal", optional(int_field(&TrainConfig::observe_goal, 0, 1),
                                [](const TrainConfig& c) { return c.observe_goal == 0; })},
      {"validation_goals", optional(int_field(&TrainConfig::validation_goals, 1, 10000),
                                    [](const TrainConfig& c) { return c.validation_goals == 8; })},
      {"plateau_window", optional(int_field(&TrainConfig::plateau_window, 0, 1000),
                                  [](const TrainConfig& c) { return c.plateau_window == 0; })},
      {"plateau_min_points", optional(int_field(&TrainConfig::plateau_min_points, 2, 100000),
                                      [](const TrainConfig& c) { return c.plateau_min_points == 16; })},
      {"learning_rate", sub(&TrainConfig::ppo, &P::learning_rate, 1e-7, 1)},
      {"epochs", sub_int(&TrainConfig::ppo, &P::epochs, 1, 100)},
      {"minibatch", sub_int(&TrainConfig::ppo, &P::minibatch, 2, 100000)},
      {"gamma", sub(&TrainConfig::ppo, &P::gamma, 0, 1)},
      {"lambda", sub(&TrainConfig::ppo, &P::lambda, 0, 1)},
      {"clip", sub(&TrainConfig::ppo, &P::clip, 0, 1)},
      {"value_coef", sub(&TrainConfig::ppo, &P::value_coef, 0, 100)},
      {"entropy_coef", sub(&TrainConfig::ppo, &P::entropy_coef, 0, 1)},
      {"max_grad_norm", sub(&TrainConfig::ppo, &P::max_grad_norm, 0, 1e6)},
      {"learning_rate_final", optional(sub(&TrainConfig::ppo, &P::learning_rate_final, 0, 1),
                                       [](const TrainConfig& c) { return c.ppo.learning_rate_final < 0; })},
      {"target_kl", optional(sub(&TrainConfig::ppo, &P::target_kl, 0, 10),
                             [](const TrainConfig& c) { return c.ppo.target_kl == 0; })},
      {"w_object", sub(&TrainConfig::reward, &R::w_object, 0, 1e3)},
      {"object_scale", sub(&TrainConfig::reward, &R::object_scale, 1e-6, 10)},
      {"tracking_log_scale", optional(sub(&TrainConfig::reward, &R::tracking_log_scale, 0, 10),
                                      [](const TrainConfig& c) { return c.reward.tracking_log_scale == 0; })},
      {"w_ee", sub(&TrainConfig::reward, &R::w_ee, 0, 1e3)},
      {"ee_scale", sub(&TrainConfig::reward, &R::ee_scale, 1e-6, 10)},
      {"w_progress", sub(&TrainConfig::reward, &R::w_progress, 0, 1e3)},
      {"w_infeasible", sub(&TrainConfig::reward, &R::w_infeasible, 0, 1e3)},
      {"w_internal", sub(&TrainConfig::reward, &R::w_internal, 0, 1e3)},
      {"internal_scale", sub(&TrainConfig::reward, &R::internal_scale, 1e-3, 1e6)},
      {"w_ema", sub(&TrainConfig::reward, &R::w_ema, 0, 1e3)},
      {"ema_alpha", sub(&TrainConfig::reward, &R::ema_alpha, 0, 1)},
      {"ema_threshold", sub(&TrainConfig::reward, &R::ema_threshold, 0, 100)},
      {"w_goal", sub(&TrainConfig::reward, &R::w_goal, 0, 1e4)},
      {"w_drop", sub(&TrainConfig::reward, &R::w_drop, 0, 1e4)},
  };
  return f;
}

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

}  // namespace

TrainConfig TrainConfig::parse(const std::string& text, const std::string& origin) {
  TrainConfig c;
  std::set<std::string> seen;
  std::istringstream in(text);
  std::string line;
  int no = 0;
  while (std::getline(in, line)) {
    ++no;
    std::string body = trim(line.substr(0, line.find('#')));
    if (body.empty()) continue;
    auto where = [&] { return origin + ":" + std::to_string(no) + ": "; };
    size_t eq = body.find('=');
    if (eq == std::string::npos) throw std::runtime_error(where() + "expected 'key = value', got '" + body + "'");
    std::string key = trim(body.substr(0, eq)), value = trim(body.substr(eq + 1));
    auto it = fields().find(key);
    if (it == fields().end()) {
      std::string known;
      for (const auto& [k, f] : fields()) known += (known.empty() ? "" : ", ") + k;
      throw std::runtime_error(where() + "unknown key '" + key + "' (known: " + known + ")");
    }
    if (!seen.insert(key).second) throw std::runtime_error(where() + "'" + key + "' given twice");
    try {
      it->second.set(c, value);
    } catch (const std::exception& e) {
      throw std::runtime_error(where() + key + " = '" + value + "': " + e.what());
    }
  }
  for (const auto& [k, f] : fields())
    if (!seen.count(k) && !f.at_old_default) throw std::runtime_error(origin + ": '" + k + "' is missing");
  return c;
}

TrainConfig TrainConfig::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open training config '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path);
}

std::string TrainConfig::canonical() const {
  std::string s;
  for (const auto& [k, f] : fields())
    if (!f.at_old_default || !f.at_old_default(*this)) s += k + " = " + f.get(*this) + "\n";
  return s;
}

std::string default_train_config_path() { return DAVIL_SOURCE_DIR "/policies/ppo.conf"; }

}  // namespace davil
