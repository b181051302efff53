// Trainer: PPO on the DA-VIL environment (paper §III-A). Each update runs a batch of whole
// episodes with the current policy on `jobs` threads - each its own EpisodeRunner and
// Workspace, the results joined in episode order, so the run is the same for any number of
// threads - then updates the observation statistics and the network. Every random choice
// (task, goal, mass, grasp pair, noise, sampled K, minibatch order) comes from the seed and
// the update number, so a run resumed from a checkpoint continues exactly as if it had never
// stopped. After each update it appends a row to the learning log and rewrites the checkpoint
// (atomically); every eval_every updates it scores the greedy policy on a fixed validation
// set of goals that training never draws (nor does the held-out evaluation). Under the plateau
// rule the policy file is the network exported_index() picks (env/plateau.h), written when it
// is scored; otherwise the last.
#pragma once
#include <cmath>
#include <cstdint>
#include <memory>
#include <functional>
#include <string>
#include <vector>

#include "env/episode_runner.h"
#include "policy/policy.h"
#include "env/plateau.h"
#include "env/stiffness_choice.h"
#include "policy/train_config.h"

namespace davil {

struct TrainOptions {
  std::string object = "chair";  // an object, or "all"
  std::vector<double> masses;    // empty: {0.5, 1, 2.5, 5} for one object, {1} for all
  std::string law = "qp";        // qp | ic (RL+IC)
  std::string condition = "ideal";
  int64_t steps = 100000;        // policy decisions to train for
  uint64_t seed = 1;
  bool no_ema = false;           // the ablation: the EMA term's weight set to 0
  int jobs = 2;
  int eval_every = 10;           // updates between validation scores (0: never)
  int eval_episodes = 0;         // validation episodes; 0: the config's validation_goals
  // > 0: stop before --steps once validation has plateaued (env/plateau.h, this fraction);
  // the cap stays --steps. 0: run to --steps.
  double until_plateau = 0;
  std::string config_path;       // empty: default_train_config_path()
  std::string command;           // the command line, kept in the files
  // > 0: stop after this update, export nothing and write no manifest (regenerating the network
  // of an earlier update: the run is deterministic). Not part of the run's identity.
  int64_t halt_after_update = 0;
};

// Where a run keeps its files, derived from --out FILE (e.g. policies/ideal/ours_chair.bin).
struct TrainPaths {
  std::string policy, checkpoint, log, manifest;
  static TrainPaths for_output(const std::string& out);
};

struct UpdateRow {
  int64_t update = 0, env_steps = 0, episodes = 0;
  double wall_s = 0, steps_per_s = 0, mean_return = 0, tracking_error = 0, carry_error = 0;
  double success_rate = 0, drop_rate = 0, infeasible_fraction = 0, mean_k_trans = 0, mean_k_rot = 0;
  rl::UpdateStats stats;
  double eval_tracking = NAN, oic_tracking = NAN;  // validation set, when scored this update
};

class Trainer {
 public:
  // A fresh run, or (resume non-empty) the run a checkpoint belongs to: its options must match.
  Trainer(const TrainOptions& options, const TrainPaths& paths, const std::string& resume);
  ~Trainer();
  // Runs until options.steps decisions; calls progress after each update. Returns the last row.
  UpdateRow run(const std::function<void(const UpdateRow&)>& progress);
  const TrainConfig& config() const { return cfg_; }
  // Mean tracking error of a stiffness source on the run's validation goals (what the log's
  // eval_tracking scores for the greedy policy, and oic_tracking for OIC). Writes nothing.
  double validation_tracking(const StiffnessChoice& choice);
  int64_t update() const { return update_; }
  int validation_goals() const { return opt_.eval_episodes > 0 ? opt_.eval_episodes : cfg_.validation_goals; }

 private:
  struct Slot;
  void write_checkpoint(const UpdateRow& row);
  void write_policy();
  void write_manifest(const UpdateRow& last);
  void keep_exported();             // the policy file holds the exported network
  void regenerate(int64_t update);  // ... by running the run again up to `update`
  void parallel_episodes(int n, const std::function<void(Slot&, int)>& episode);
  std::vector<std::string> objects() const;  // the run's objects
  Task draw_task(int64_t update, int episode, Slot& slot) const;

  TrainOptions opt_;
  TrainPaths paths_;
  TrainConfig cfg_;
  rl::PolicyFile file_;  // network + normaliser + optimiser state
  int64_t update_ = 0, env_steps_ = 0, episodes_ = 0;
  std::vector<double> validation_;  // the run's validation scores so far (the plateau rule)
  std::vector<int64_t> validation_updates_;  // the update of each
  std::string stopped_by_;          // why the run ended before --steps, if it did
  double wall_before_ = 0, prev_wall_ = 0, oic_tracking_ = NAN;
  std::vector<std::unique_ptr<Slot>> slots_;
  bool fresh_ = false;  // a new run: run() starts its log
};

// Validation goals (seeds) and held-out evaluation goals never collide with training draws:
// training task seeds are >= 2^40.
constexpr int64_t kTrainSeedBase = int64_t(1) << 40;
constexpr int64_t kValidationSeedBase = 900000;

std::vector<std::string> all_objects();

// A new (untrained) checkpoint for this build: network from `seed`, the first policy's
// preference for the middle bins (init_bin_spread), an empty normaliser.
rl::PolicyFile new_policy_file(const TrainConfig& cfg, uint64_t seed);

}  // namespace davil
