// EpisodeRunner: one pick-and-place episode in one process, no LCM. It wires the cores the
// processes wrap - SimCore (Scene + CommandGuard + condition: sim_server) and ControllerCore
// (the plan, the K in force, the law: controller) - with a StiffnessSource, stepped in lockstep
// exactly as sim_server --lockstep and the controller process step over LCM.
#pragma once
#include <functional>
#include <memory>
#include <vector>

#include "policy/stiffness_source.h"
#include "controller/task_controller.h"
#include "sim_server/sim_core.h"

namespace davil {

struct EpisodeConfig {
  Task task;
  ArmCondition condition;  // ideal by default
  TaskControllerConfig controller;
  PlanTiming timing;
  bool record_torques = false;
  bool stop_when_dropped = false;  // training: end the episode at the tick the object is dropped
  // Optional hooks: edit the command before it reaches the guard; observe the scene each tick.
  std::function<void(int64_t tick, const PlanSample& ref, ControlOutput& cmd)> on_command;
  std::function<void(int64_t tick, const PlanSample& ref, const Scene& scene)> on_tick;
  std::function<void(ControlInput&)> input_hook;  // edit references/K before the law runs
  std::function<void(TaskController&)> on_controller;  // after each controller tick (benchmarks)
};

struct EpisodeResult {
  EpisodeMetrics metrics;
  std::vector<Vector14d> torques;  // commanded, one per tick, when recorded
  Vector6d mean_k = Vector6d::Zero();  // left arm's K averaged over the episode's ticks
  int64_t ticks = 0;
  double wall_s = 0;
  double qp_solve_us_mean = 0, qp_solve_us_max = 0;
  // The stiffness tanks (both arms): ticks on which a raise of K was cut short, and the net J
  // that K changes put into the impedance springs (raises paid minus lowerings returned).
  int64_t stiffness_held_ticks = 0;
  double stiffness_net_j = 0;
  double stiffness_budget_j = 0;  // what the tanks could have paid: their start plus the dampers' fill
};

class EpisodeRunner {
 public:
  explicit EpisodeRunner(const std::string& models_dir = default_models_dir());
  EpisodeResult run(const EpisodeConfig& config, StiffnessSource& stiffness);
  const GraspTable& grasps() const { return grasps_; }
  const DualArmModel& model() const { return model_; }
  // Loaded on demand and kept for reuse while object, mass and friction stay the same.
  Scene& scene(const std::string& object, double mass, bool joint_friction = false);

 private:
  std::string models_dir_;
  GraspTable grasps_;
  DualArmModel model_;
  std::unique_ptr<SimCore> sim_;  // made by the first scene() or run()
};

// What the controller sees of a (possibly noised) driver state (shared with the LCM nodes).
ArmStateView view_of(const SimState& s);
std::array<Pose, 2> tool_poses(const SimState& s);

}  // namespace davil
