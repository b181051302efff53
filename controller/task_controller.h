// TaskController: one tick of the controller for an episode, shared by the controller process
// and the in-process episode runner so both compute bit-identical torques. It samples the plan
// at t = tick * dt, keeps the posture reference (start posture, then the posture at grasp
// contact, as in the paper), runs the control law and updates the episode metrics.
#pragma once
#include <functional>
#include <memory>
#include <string>

#include "controller/episode_metrics.h"
#include "controller/carry_posture.h"
#include "controller/grasp_posture.h"
#include "controller/ic_controller.h"
#include "controller/osc_ic_controller.h"
#include "controller/qp_controller.h"
#include "controller/stiffness_tank.h"
#include "robot/arm_state.h"

namespace davil {

constexpr double kBandwidthAuto = -1;
// rad/s: measured on 36 unseen goals a K, real condition: 175 drops 2 at 51200 N/m, 160 none up to
// 100000 N/m, and costs 2 % of tracking at 25600 (docs/controller.md).
constexpr double kDelayedLoopBandwidth = 160;

struct TaskControllerConfig {
  std::string law = "qp";        // qp | ic (conventional impedance) | ic-osc (operational-space IC)
  std::string solver = "dual";   // qp only: dual (Goldfarb-Idnani) | slsqp (NLopt reference)
  QpControllerConfig qp;
  IcControllerConfig ic;
  OscIcControllerConfig ic_osc;
  double dt = 0.001;
  StiffnessTankConfig tank;  // every law: K changes paid from an energy tank (stiffness_tank.h)
  // The QP law's posture reference (grasp_posture.h): until the close, moving smoothly from the
  // episode's first posture to the grasp's own (plan, grasp) or the first posture (start); from
  // the close on, the posture at contact moved along the plan's path to the goal's (plan:
  // carry_posture.h) or held (grasp, start). The IC laws always take start.
  PostureReference posture = PostureReference::kPlan;
  // Ticks between the state a command answers and its first tick of effect: 0 in the ideal
  // simulator, 1 with libfranka's exchange (and sim_server --condition real).
  int loop_delay_ticks = 0;
  // rad/s: the QP law's cap on the bandwidth a stiffness asks for (bandwidth_capped, below),
  // applied before the tank admits K, so a rise of the cap as the posture changes is paid for
  // like any raise. 0: none; kBandwidthAuto: kDelayedLoopBandwidth with a loop delay, else none.
  // Why: with a tick of delay the loop goes unstable once its fastest mode nears ~170 rad/s - on
  // the Panda's light wrist, K_rot above 2560 Nm/rad - and the arm then saturates, runs past
  // its limits and drops the object (docs/controller.md, "The bandwidth cap").
  double bandwidth_max = kBandwidthAuto;
  // Every law: the plan's object weight fed forward while it is carried (ControlInput::
  // load_weight, add_held_load), taken up over the pick's lift. Why: at soft K a 5 kg object sags
  // mg / 2K (0.25 m at 100 N/m), past the drop rule (docs/controller.md, "The load fed
  // forward"). A payload in the arms' model, as a real Panda's driver takes one, so the baselines
  // get it too. Off: the paper's controllers.
  bool load_feedforward = true;
};

// "auto", "off" (0) or a positive number of rad/s; throws std::invalid_argument naming them.
double parse_bandwidth(const std::string& value);
// K scaled down, all axes alike, until the fastest mode of the impedance qdd = -Lambda^-1 K e -
// the largest eigenvalue of K^1/2 Lambda^-1 K^1/2 - is at most bandwidth^2 (mobility = Lambda^-1,
// J M^-1 J'). A uniform scale keeps the ratios between axes the policy chose.
Vector6d bandwidth_capped(const Vector6d& K, const Matrix6d& mobility, double bandwidth);

// Throws std::invalid_argument naming the valid choices.
std::unique_ptr<ControlLaw> make_control_law(const DualArmModel& model, const TaskControllerConfig& config);

class TaskController {
 public:
  TaskController(const DualArmModel& model, const TaskControllerConfig& config);
  void start(const Plan& plan, const ArmStateView& first);
  // Computes the command for state s with stiffness K.
  void step(const ArmStateView& s, const std::array<Vector6d, 2>& K, ControlOutput* out);
  // After an outage in which the driver held the arms (its fallback), call with the first state
  // after it: the plan resumes from where it stopped - not as far ahead as the outage lasted -
  // and its time speeds up from standstill to normal over kResumeRampTicks (reference velocity
  // scaled alike), so the arms leave the hold without a jump.
  void resume_after_outage(int64_t state_tick);
  static constexpr double kResumeRampTicks = 300;
  double plan_tick() const { return plan_tick_; }  // the plan time of the last step, in ticks
  const PlanSample& ref() const { return in_.ref; }
  const Plan& plan() const { return plan_; }
  const EpisodeMetrics& metrics() const { return metrics_; }
  bool done() const { return in_.ref.done; }
  // Called after the plan is sampled and before the law runs (tests perturb references).
  void set_input_hook(std::function<void(ControlInput&)> hook) { hook_ = std::move(hook); }
  ControlLaw& law() { return *law_; }
  // Arm a's stiffness tank: the K it admitted last tick, what it holds, what raises took from it.
  const StiffnessTank& tank(int a) const { return tanks_[a]; }

 private:
  const DualArmModel& model_;
  TaskControllerConfig cfg_;
  std::array<ArmLimits, 2> limits_;  // for the metrics' joint columns
  std::unique_ptr<ControlLaw> law_;
  std::array<StiffnessTank, 2> tanks_;
  std::array<Vector6d, 2> last_error_{};  // the pose error of the last tick: what a raise costs
  std::array<Matrix6d, 2> mobility_{};    // J M^-1 J' per hand at the last tick (the cap)
  Plan plan_;
  ControlInput in_;
  EpisodeMetrics metrics_;
  bool contact_posture_set_ = false;
  // The posture reference until the close: from the first posture to the grasp's (grasp_posture.h).
  bool aim_posture_ = false;
  Vector14d first_posture_ = Vector14d::Zero(), grasp_posture_ = Vector14d::Zero();
  double grasp_close_s_ = 0;  // plan time the grasp's close phase starts
  double lift_start_s_ = 0, lift_end_s_ = 0;  // the pick's lift: the load feed-forward's ramp
  // From the close on: the contact posture moved along the plan's path (carry_posture.h).
  bool follow_carry_ = false;
  CarryPosture carry_;
  Vector14d contact_posture_ = Vector14d::Zero(), posture_q_, posture_qd_, posture_qdd_;
  // Plan time = state tick until an outage; after one, resume_plan_ + the ramp (see above).
  int64_t resume_tick_ = -1;
  double resume_plan_ = 0, plan_tick_ = 0;
  std::function<void(ControlInput&)> hook_;
};

}  // namespace davil
