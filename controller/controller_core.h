// ControllerCore: one controller tick with no LCM, what the controller process wraps and the
// in-process EpisodeRunner wires directly. It holds
//  - the control mode (ControlMode) and, for the three laws, the TaskController;
//  - the episodes' plans, one per episode, the first that is offered;
//  - the stiffness in force, and the rule for replacing it (offer_stiffness, the one door for
//    K, in-process and over the bus): in range, and newer by episode, state tick and sender
//    time than the one it replaces;
//  - the running episode and tick: a new episode starts its plan at its first state; states
//    missed for longer than the driver's staleness limit mean the driver held the arms, so the
//    plan waits for them (TaskController::resume_after_outage);
//  - the hold: gravity compensation at the current posture, and what it measured (drift).
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "controller/control_mode.h"
#include "trajectory/plan_book.h"
#include "node/state_stream.h"
#include "robot/stiffness.h"
#include "controller/task_controller.h"

namespace davil {

struct ControllerCoreConfig {
  ControlMode mode = ControlMode::kQp;
  TaskControllerConfig controller;  // its law is set from mode
  Vector6d default_k = default_stiffness();  // K until the first decision
  double hold_duration_s = 0;  // hold: finished() after this much simulated time (0: never)
};

// What the driver reported with a state, besides the arms (ARM_STATE's driver fields).
struct DriverReport {
  double sim_time = 0;
  bool fallback = false;  // the driver applied its own hold this tick
  int64_t commands_applied = 0, commands_rejected = 0;
};

// A decision of the policy: K for both arms, decided from the state (episode, state_tick),
// stamped with its sender's clock (utime).
struct StiffnessDecision {
  StiffnessPair k{};
  int64_t episode = 0, state_tick = 0, utime = 0;
};

enum class StiffnessVerdict {
  kApplied,
  kOutOfRange,  // an axis not finite or outside [0, kMaxStiffness] (stiffness_fault says which)
  kLate,        // for an episode already over
  kNotNewer,    // not newer than the decision in force (a replay, a copy)
  kAhead,       // from a state far ahead of any published (a corrupted copy would lock out the real ones)
};

class ControllerCore {
 public:
  ControllerCore(const DualArmModel& model, const ControllerCoreConfig& config);

  // The plan of `episode`, sent at sender time `sent_utime` (the in-process wiring's plans are
  // trusted: kTrusted). False: not taken - a repeat, a copy, one of an episode before the running
  // one (the rules against corrupted copies: trajectory/plan_book.h).
  static constexpr int64_t kTrusted = PlanBook::kTrusted;
  bool add_plan(int64_t episode, Plan plan, int64_t sent_utime = kTrusted) {
    return plans_.add(episode, std::move(plan), sent_utime, started_ ? episode_ : -1);
  }
  // Whether a state of `episode` can be answered now (the hold needs no plan).
  bool ready_for(int64_t episode) const { return hold() || plans_.find(episode) != nullptr; }
  // The first state of an episode not yet started arrived, sent at state_utime: a plan held for
  // it that was sent well before is a copy, dropped (true); the episode waits for its real one.
  bool drop_plan_older_than(int64_t episode, int64_t state_utime) {
    return plans_.drop_older_than(episode, state_utime, started_ ? episode_ : -1);
  }

  // A decision replaces the K in force if it is in range and newer (see StiffnessVerdict). head:
  // the newest state published so far, if any (the in-process wiring: null, its states are its own).
  StiffnessVerdict offer_stiffness(const StiffnessDecision& d, const StateKey* head);
  // Whether the K in force was decided from this very state (lockstep waits for it).
  bool has_decision_for(int64_t episode, int64_t state_tick) const { return k_episode_ == episode && k_tick_ >= state_tick; }
  const StiffnessPair& stiffness() const { return k_; }

  // The command for state v of `episode`: starts the episode at its first state (its plan must
  // be known: ready_for), resumes the plan after an outage, then runs the law (or the hold).
  void tick(int64_t episode, const ArmStateView& v, const DriverReport& driver, ControlOutput* out);
  // Starts `episode` at state v unless it is the running one; tick() does it too. The
  // in-process runner calls it before its first decision, which reads the started plan.
  void begin(int64_t episode, const ArmStateView& v);

  ControlMode mode() const { return cfg_.mode; }
  bool hold() const { return cfg_.mode == ControlMode::kHold; }
  bool started() const { return started_; }
  int64_t episode() const { return episode_; }  // the running episode (-1 before the first)
  int64_t last_tick() const { return tick_; }   // the last state answered
  // The laws' episode: reference, plan, metrics (null in hold mode).
  const TaskController* task() const { return ctl_ ? &*ctl_ : nullptr; }
  TaskController* task() { return ctl_ ? &*ctl_ : nullptr; }

  // Hold mode: the largest joint drift from the first state held, over how long, and what the
  // driver did with the commands (a hold that the driver's own fallback did would drift as little).
  struct HoldReport {
    bool held = false;
    double drift_rad = 0, seconds = 0;
    int64_t ticks = 0, applied = 0, rejected = 0, fallback_ticks = 0;
  };
  HoldReport hold_report() const;
  bool finished() const { return finished_; }  // hold: its duration is over

  // A decision may come from a state this far ahead of the newest we have seen.
  static constexpr int64_t kAheadTicks = 100;

 private:
  void hold_tick(const ArmStateView& v, const DriverReport& d, ControlOutput* out);

  const DualArmModel& model_;
  ControllerCoreConfig cfg_;
  std::optional<TaskController> ctl_;
  PlanBook plans_;
  StiffnessPair k_;
  int64_t k_episode_ = -1, k_tick_ = -1, k_utime_ = 0;
  bool started_ = false, finished_ = false;
  int64_t episode_ = -1, tick_ = -1;
  // Hold mode.
  bool have_first_ = false;
  Vector14d q0_ = Vector14d::Zero(), last_q_ = Vector14d::Zero();
  double t0_ = 0, last_time_ = 0;
  int64_t hold_applied_ = 0, hold_rejected_ = 0, hold_ticks_ = 0, hold_fallback_ticks_ = 0;
};

}  // namespace davil
