// EpisodeRunner: one pick-and-place episode in one process, no LCM: Scene + CommandGuard (the
// same driver safety layer as sim_server) + TaskController + a StiffnessSource, stepped in
// lockstep exactly as sim_server --lockstep and the controller process step over LCM.
#pragma once
#include <functional>
#include <memory>
#include <vector>

#include "controller/stiffness_source.h"
#include "controller/task_controller.h"
#include "sim_server/command_guard.h"
#include "sim_server/scene.h"

namespace davil {

struct EpisodeConfig {
  Task task;
  TaskControllerConfig controller;
  PlanTiming timing;
  bool record_torques = false;
  // Optional hooks: edit the command before it reaches the guard; observe the scene each tick.
  std::function<void(int64_t tick, const PlanSample& ref, ControlOutput& cmd)> on_command;
  std::function<void(int64_t tick, const PlanSample& ref, const Scene& scene)> on_tick;
  std::function<void(ControlInput&)> input_hook;  // edit references/K before the law runs
  std::function<void(TaskController&)> on_controller;  // after each controller tick (benchmarks)
};

struct EpisodeResult {
  EpisodeMetrics metrics;
  std::vector<Vector14d> torques;  // commanded, one per tick, when recorded
  int64_t ticks = 0;
  double wall_s = 0;
  double qp_solve_us_mean = 0, qp_solve_us_max = 0;
};

class EpisodeRunner {
 public:
  explicit EpisodeRunner(const std::string& models_dir = default_models_dir());
  EpisodeResult run(const EpisodeConfig& config, StiffnessSource& stiffness);
  const GraspTable& grasps() const { return grasps_; }
  const DualArmModel& model() const { return model_; }
  Scene& scene(const std::string& object, double mass);  // loaded on demand, kept for reuse

 private:
  std::string models_dir_;
  GraspTable grasps_;
  DualArmModel model_;
  std::unique_ptr<Scene> scene_;
};

// The standard task for a scene: the object at its start pose (the scene's "start" keyframe),
// the goal drawn by sample_goal from the seed. Used in-process and by the LCM episode client.
Task make_task(const Scene& scene, int64_t seed, int grasp_pair = 0, int64_t episode = 0);

// Start state view and tool poses as a driver reports them (shared with the LCM nodes).
ArmStateView view_of(const SimState& s);
std::array<Pose, 2> tool_poses(const SimState& s);

}  // namespace davil
