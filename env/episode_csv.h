// The episode CSV: one row per episode, the format every runner, the landscape, training's
// held-out evaluation and the evaluation protocol write and read. The first columns are fixed
// (method ... wall_s, in this order); the stiffness K the episode ran with (its mean over the
// ticks, left arm: both arms share K) follows, then the joints against their limits over the
// episode (joint_limit_excess: rad past the nearer position limit, 0 when none;
// joint_speed_ratio: max |qd| / qd_max).
#pragma once
#include <string>
#include <vector>

#include "env/episode_runner.h"

namespace davil {

struct EpisodeRow {
  std::string method, object;
  double mass = 0;
  std::string condition;
  long long seed = 0;
  int grasp = 0;
  double goal_x = 0, goal_y = 0, goal_z = 0, goal_yaw = 0, waypoint_z = 0;
  double tracking_error = 0, carry_error = 0, ee_error_l = 0, ee_error_r = 0, max_object_error = 0;
  int success = 0, dropped = 0;
  long long infeasible_ticks = 0;
  double max_abs_torque = 0, max_internal_force = 0, wall_s = 0;
  double joint_limit_excess = 0, joint_speed_ratio = 0;  // rad past a position limit; max |qd| / qd_max
  double k[6] = {0, 0, 0, 0, 0, 0};

  // Identifies the episode within a run (method, object, mass, condition, seed, grasp): what a
  // resumed run skips.
  std::string key() const;
};

// The row of one finished episode: the task's identity and goal, the metrics, the mean K.
EpisodeRow episode_row(const std::string& method, const std::string& condition, const Task& task,
                       const EpisodeResult& result);

const std::string& episode_csv_header();  // no trailing newline
std::string to_csv(const EpisodeRow& row);  // one line, no trailing newline
// Throws std::runtime_error naming the line and column for a malformed row.
EpisodeRow parse_csv_row(const std::string& line, int line_number = 0);
// All rows of a file (header checked); a missing file is an empty list; a truncated last line
// (an interrupted write) is dropped.
std::vector<EpisodeRow> read_episode_csv(const std::string& path);
// Cuts a CSV back to its last newline, so that a run killed mid-write resumes by appending after
// whole rows only. A missing file is left missing.
void drop_partial_line(const std::string& path);

}  // namespace davil
