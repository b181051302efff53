// Plan: the three-stage pick-and-place of the paper as a list of timed phases, sampled at any
// time into object and end-effector references (pose, twist, acceleration) and the gripper
// command. grasp: both hands move to pre-grasp poses, approach along their z axes and close;
// pick: the object reference is lifted straight up off the table, then goes to the waypoint (x, y
// midway between start and goal, z drawn from the seed); place: to the goal; settle: hold the goal. End-effector references during
// pick/place/settle are the object reference times the fixed grasp transforms.
// make_plan is deterministic for a given task (seed included); sample() never allocates.
#pragma once
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "robot/limits.h"
#include "trajectory/grasp_table.h"
#include "trajectory/motion.h"

namespace davil {

enum Stage : int { kGrasp = 0, kPick = 1, kPlace = 2, kSettle = 3, kDone = 4 };
enum GraspPhase : int { kMove = 0, kApproach = 1, kClose = 2 };
enum PickPhase : int { kLift = 0, kToWaypoint = 1 };
const char* stage_name(int stage);

struct Task {
  int64_t episode = 0;
  std::string object = "chair";
  double mass = 1.0;
  Pose start, goal;  // object frame in the world
  int grasp_pair = 0;
  int64_t seed = 0;
  // Absolute height of the pick stage's waypoint (drawn from the workspace with the goal); NaN:
  // drawn from the seed within PlanTiming's rise range above the start.
  double waypoint_z = std::numeric_limits<double>::quiet_NaN();
};

struct PlanTiming {
  double move = 1.5, approach = 1.0, close = 0.7;  // grasp stage phases, s
  double pick = 3.0, place = 3.0, settle = 0.5;    // s
  // The pick's first lift_time s lift the object straight up by `lift` m (at most the waypoint's
  // rise); the rest of the pick carries it on to the waypoint. Why: moving off at once drags its
  // base across the table, and a wide object tilts in the grasp (measured: the 0.5 kg stockpot on
  // landscape goal 102, pressed onto the table at ~30 N, turned 0.47 rad about the line between
  // the hands, and dropped from 51200 N/m up; docs/controller.md). lift 0: the paper's one phase.
  double lift = 0.03, lift_time = 0.5;
  double pregrasp_offset = 0.08;                   // m
  double waypoint_rise_min = 0.10, waypoint_rise_max = 0.30;  // waypoint z above the start, m
  double open_width = kMaxFingerWidth, grip_force = kMaxGripForce;  // hand open (m), squeeze force when closed (N)
};

struct PlanPhase {
  int stage = kGrasp, phase = 0;
  double t_start = 0, t_end = 0;
  Pose start, end;  // object reference at the ends of the phase
  std::array<double, 2> finger_width{}, finger_force{};
};

struct PlanSample {
  int stage = kGrasp, phase = 0;
  Motion object;
  std::array<Motion, 2> ee;
  std::array<double, 2> finger_width{}, finger_force{};
  bool grasped = false;  // hands hold the object: the end-effector distance constraint applies
  bool done = false;     // past the end of the plan
};

struct Plan {
  int64_t episode = 0;
  std::string object;
  double mass = 0;
  int grasp_pair = 0;
  GraspPair grasp;
  std::array<Pose, 2> start_tool;
  double pregrasp_offset = 0;
  std::vector<PlanPhase> phases;

  double duration() const { return phases.empty() ? 0.0 : phases.back().t_end; }
  double grasp_width() const { return grasp.width(); }
  // Pre-grasp tool pose of arm a: the grasp pose backed off along the hand's z axis.
  Pose pregrasp(int arm) const;
  void sample(double t, PlanSample* out) const;
};

// Throws std::invalid_argument for an unknown object or grasp pair, a non-finite pose, or a lift
// that is negative or does not end before the pick does.
Plan make_plan(const Task& task, const GraspTable& grasps, const std::array<Pose, 2>& start_tool,
               const PlanTiming& timing = PlanTiming());

// A goal near the start (object on the table): x in [0.40, 0.60] m, y in [-0.12, 0.12] m, yaw in
// [-15, 15] degrees about the start orientation. The Control stage's goals; episodes now draw
// theirs from the measured workspace (env/workspace.h).
Pose sample_goal(const Pose& start, uint64_t seed);

}  // namespace davil
