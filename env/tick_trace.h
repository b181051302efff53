// The per-tick trace CSV: what the stiffness and torque figures (paper Figs. 3 and 4) are drawn
// from. Written by an in-process episode (evaluate --traces, run_episodes --trace) and by
// log2csv from an lcm-logger file of a live run, so one plot script reads both.
// Columns: object,mass,seed,tick,stage,k_x..k_psi (left arm; both arms share K),
// tau_0..tau_13 (commanded, left arm joints 1-7 then right), object_error (m, NaN when unknown),
// qp_status (ControlOutput's: 0 solved, 1 infeasible, 2 hand distance exceeded, -1 no QP),
// internal_force (N, the squeeze along the hand-to-hand axis, NaN when unknown) and
// joint_limit_margin (rad, the smallest distance of any arm joint to its nearer position limit,
// negative past it, NaN when unknown): what explains an infeasible tick.
#pragma once
#include <limits>
#include <string>

#include <vector>

#include "env/episode_runner.h"

namespace davil {

struct TraceRow {
  std::string object;
  double mass = 0;
  long long seed = 0, tick = 0;
  int stage = 0;
  Vector6d k = Vector6d::Zero();
  Vector14d tau = Vector14d::Zero();
  double object_error = 0;
  int qp_status = -1;
  double internal_force = std::numeric_limits<double>::quiet_NaN();
  double joint_limit_margin = std::numeric_limits<double>::quiet_NaN();
};

const std::string& trace_csv_header();  // no trailing newline
std::string to_csv(const TraceRow& row);  // one line, no trailing newline

// Hooks `config` so that each tick appends a row to `out`: K as the law saw it, the command, the
// stage of its reference and the object error of the state it answered. `scene` is the scene the
// episode runs on (EpisodeRunner::scene for the task's object, mass and friction). Replaces the
// config's input_hook and on_command.
// Both Pandas' limits as the controller's model reads them (models/panda.urdf), loaded once.
const std::array<ArmLimits, 2>& panda_limits();

void record_trace(EpisodeConfig& config, const Scene& scene, std::vector<TraceRow>* out);

}  // namespace davil
