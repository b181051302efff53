// TrainConfig: everything a training run's result depends on besides the command line - the
// network widths, the policy rate, PPO's hyper-parameters and the reward terms - read from a
// `key = value` file ('#' comments; every key known, every value a finite number, none
// missing). Its canonical text (sorted keys, exact numbers) is what the weights file stores and
// hashes, so a policy names the config that trained it.
#pragma once
#include <string>
#include <vector>

#include "rl/ppo.h"

namespace davil {

struct RewardConfig {
  // Dense terms of one stretch between decisions, scaled by its share of a full stretch:
  double w_object = 1.0, object_scale = 0.01;  // w exp(-e/scale), e = mean object position error, m
  double w_ee = 0.5, ee_scale = 0.01;          // the same for the mean tool position error
  // > 0: the two tracking terms are w ln(tracking_log_scale / max(e, 1e-4)) instead, which pays
  // a relative improvement alike at 1 and at 8 mm (exp(-e/0.01) barely tells 7.0 from 7.6 mm).
  double tracking_log_scale = 0;
  double w_progress = 0.2;                     // per 0.1 m the object came closer to the goal
  double w_infeasible = 1.0;                   // times the fraction of QP-infeasible ticks
  double w_internal = 0.0;                     // times mean |internal force| / internal_scale
  double internal_scale = 100.0;               // N
  // Per decision: when ln K leaves its EMA by more than ema_threshold on an axis, -w_ema/6 per
  // such axis; the EMA then moves: ema = alpha ema + (1 - alpha) ln K.
  double w_ema = 0.3, ema_alpha = 0.9, ema_threshold = 0.7;
  // At the end: placed within the success distance, or dropped (which ends the episode).
  double w_goal = 5.0, w_drop = 10.0;
};

struct TrainConfig {
  std::vector<int> extractor{64, 64, 64, 64};
  std::vector<int> head{64, 64, 64, 64};
  double policy_rate_hz = 20;
  int episodes_per_update = 10;
  double obs_clip = 10;
  // The first policy's preference for each axis' middle bin: logit bias -(i - mid)^2 / (2 s^2)
  // with s = init_bin_spread bins (0: uniform). Uniform first draws re-pick K from 100 to
  // 25600 N/m every decision, and those jumps make the QP infeasible and drop nearly every
  // object, so nothing is learned; starting near the middle explores by neighbouring bins.
  double init_bin_spread = 1.5;
  // That middle bin, translational N/m (rotational: a fifth of it). Absent from a config: 1600,
  // the middle of the first set; policies/ppo.conf centres on the extended set's middle.
  double init_bin_center = 1600;
  // The stiffness bins the policy acts in (robot/stiffness_bins.h): "first" (100 ... 25600
  // N/m; the committed policies' configs, which do not name it) or "extended" (to 100000 N/m).
  std::string stiffness_bins = "first";
  // How far the K in force may move per decision, in bins per axis (0: anywhere, the first
  // policies'). A drawn bin further away moves K that many bins toward it. Jumps of two bins or
  // more at stiff K make the QP infeasible and drop the object, so a policy exploring near the
  // stiff end drops nearly everything without the limit (docs/learning.md, "Stiffness steps").
  int stiffness_step_bins = 0;
  // "Ours + goal" (issue 29; our extension beyond the paper): the observation adds the plan's
  // goal relative to the object (policy/observation.h). Absent: 0, the paper's observation.
  int observe_goal = 0;
  // Validation: this many fixed goals (seeds 900000+, the masses in turn), the same at every
  // validation, so successive scores are paired. Absent: 8 (the v4 runs').
  int validation_goals = 8;
  // The plateau rule's (env/plateau.h) window of validations, 0: the last quarter (the v4
  // runs'), and the fewest validations before it may stop a run (absent: 16).
  int plateau_window = 0;
  int plateau_min_points = 16;
  rl::PpoConfig ppo;
  RewardConfig reward;

  // Throws std::runtime_error naming the file, the line and the problem.
  static TrainConfig load(const std::string& path);
  static TrainConfig parse(const std::string& text, const std::string& origin);
  std::string canonical() const;  // parse(canonical()) == *this
};

std::string default_train_config_path();  // <source>/policies/ppo.conf

}  // namespace davil
