// What the viewer shows of a group, from its messages (no LCM, no OpenGL): the latest state of
// its run, the episode's object reference path from PLAN, K, stage and tracking error from
// CONTROLLER_STATUS, and which scene to draw from TASK_REQUEST. Only the newest state is kept:
// the viewer draws at the display's rate and drops the states between frames.
#pragma once
#include <davil/arm_state_t.hpp>
#include <davil/controller_status_t.hpp>
#include <davil/plan_t.hpp>
#include <davil/task_request_t.hpp>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "sim_server/scene.h"

namespace davil {

class BusView {
 public:
  explicit BusView(int64_t run_id = 0) : run_id_(run_id) {}
  void on_task(const task_request_t& m);
  void on_state(const arm_state_t& m);
  void on_plan(const plan_t& m);
  void on_status(const controller_status_t& m);

  // The scene the latest task names (object, mass); "" until a task was seen.
  const std::string& object() const { return object_; }
  double mass() const { return mass_; }
  bool has_state() const { return state_.has_value(); }
  const arm_state_t& state() const { return *state_; }
  int64_t states() const { return states_; }  // states taken (newest wins)
  // Puts the latest state into s (arm joints, fingers, object pose) and updates its kinematics.
  void apply(Scene& s) const;
  // The object's reference positions along the plan, every 0.1 s; empty without a PLAN.
  const std::vector<Eigen::Vector3d>& path() const { return path_; }
  std::string top_text() const;     // object, mass, episode, time, stage
  std::string bottom_text() const;  // K per axis, tracking error so far

 private:
  bool ours(int64_t run) {
    if (run_id_ == 0 && run != 0) run_id_ = run;  // the first run heard, as the episode tool does
    return run == run_id_;
  }
  int64_t run_id_;
  std::string object_;
  double mass_ = 0;
  int64_t episode_ = -1;
  std::optional<arm_state_t> state_;
  std::optional<controller_status_t> status_;
  int64_t states_ = 0;
  std::vector<Eigen::Vector3d> path_;
};

}  // namespace davil
