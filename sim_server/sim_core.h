// SimCore: one simulated robot as its driver would present it, with no LCM: the Scene (physics),
// the CommandGuard in front of it (validation, clamping, staleness, fallback) and the condition
// (ideal | real: friction, measurement noise, a tick of delay). A tick is
//   submit(command answering state()) -> step() -> state()
// sim_server's node (SimNode) feeds it from TORQUE_CMD and publishes state() as ARM_STATE; the
// in-process EpisodeRunner calls the same three functions directly, so the two wirings step the
// same physics by construction.
#pragma once
#include <memory>
#include <string>

#include "sim_server/arm_condition.h"
#include "sim_server/command_guard.h"
#include "sim_server/scene.h"

namespace davil {

class SimCore {
 public:
  // Loads config's scene (throws as Scene does: a named error for an unknown object or mass, or
  // a missing model file). stale_ticks: the driver's staleness limit (GuardLimits::stale_ticks).
  SimCore(SceneConfig config, const ArmCondition& condition, int64_t stale_ticks = GuardLimits().stale_ticks);

  // A new episode: object at mass (the scene is reloaded only when they change), the object at
  // object_pose (p, qw qx qy qz), the arms at the ready posture, the guard cleared, the noise
  // seeded from seed. Throws std::invalid_argument naming what is wrong (unknown object, a mass
  // not offered, a pose that is not finite or has no unit quaternion); then nothing changes.
  void start(const std::string& object, double mass, const Eigen::Matrix<double, 7, 1>& object_pose, uint64_t seed);
  // The scene of object at mass, loaded only when they differ from the current one (throws as
  // Scene does; then the current scene stays). start() calls it.
  void select(const std::string& object, double mass);
  // The condition of the episodes started after this call (the in-process runner's per-run
  // choice). The scene is reloaded only when joint friction changes.
  void set_condition(const ArmCondition& condition);

  // A command answering state().tick (or an earlier state): validated and held by the guard.
  Verdict submit(const TorqueCommand& command) { return guard_->submit(command, scene_->tick()); }
  // One physics tick with the guard's input (the held command or its fallback), then the new
  // state is measured (noise drawn once per tick, so a state published twice is the same).
  void step();

  // The state as the driver reports it for the current tick (with the condition's noise).
  const SimState& state() const { return measured_; }
  const Scene& scene() const { return *scene_; }
  Scene& scene() { return *scene_; }  // raw access for tools, tests and benchmarks
  const CommandGuard& guard() const { return *guard_; }
  const ArmCondition& condition() const { return condition_; }
  double timestep() const { return scene_->timestep(); }

 private:
  void load(SceneConfig config);  // the scene and a guard with its limits
  void measure();

  ArmCondition condition_;
  int64_t stale_ticks_;
  std::unique_ptr<Scene> scene_;
  std::unique_ptr<CommandGuard> guard_;
  MeasurementNoise noise_;
  SimState measured_;
};

}  // namespace davil
