#include "env/episode_csv.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "env/workspace.h"

namespace davil {

const std::string& episode_csv_header() {
  static const std::string h =
      "method,object,mass,condition,seed,grasp,goal_x,goal_y,goal_z,goal_yaw,waypoint_z,tracking_error,carry_error,"
      "ee_error_l,ee_error_r,max_object_error,success,dropped,infeasible_ticks,max_abs_torque,max_internal_force,"
      "wall_s,k_x,k_y,k_z,k_phi,k_theta,k_psi,joint_limit_excess,joint_speed_ratio";
  return h;
}

std::string EpisodeRow::key() const {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s|%s|%g|%s|%lld|%d", method.c_str(), object.c_str(), mass, condition.c_str(), seed, grasp);
  return buf;
}

EpisodeRow episode_row(const std::string& method, const std::string& condition, const Task& task,
                       const EpisodeResult& result) {
  const EpisodeMetrics& m = result.metrics;
  EpisodeRow row;
  row.method = method;
  row.object = task.object;
  row.mass = task.mass;
  row.condition = condition;
  row.seed = task.seed;
  row.grasp = task.grasp_pair;
  row.goal_x = task.goal.p.x();
  row.goal_y = task.goal.p.y();
  row.goal_z = task.goal.p.z();
  row.goal_yaw = yaw_about(task.start, task.goal);
  row.waypoint_z = task.waypoint_z;
  row.tracking_error = m.tracking_error();
  row.carry_error = m.carry_error();
  row.ee_error_l = m.ee_error(0);
  row.ee_error_r = m.ee_error(1);
  row.max_object_error = m.max_object_error();
  row.success = m.success();
  row.dropped = m.dropped();
  row.infeasible_ticks = m.infeasible_ticks();
  row.max_abs_torque = m.max_abs_torque();
  row.max_internal_force = m.max_internal_force();
  row.wall_s = result.wall_s;
  for (int i = 0; i < 6; ++i) row.k[i] = result.mean_k[i];
  row.joint_limit_excess = m.joint_limit_excess();
  row.joint_speed_ratio = m.joint_speed_ratio();
  return row;
}

std::string to_csv(const EpisodeRow& r) {
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "%s,%s,%g,%s,%lld,%d,%.6f,%.6f,%.6f,%.6f,%.6f,%.7f,%.7f,%.7f,%.7f,%.7f,%d,%d,%lld,%.4f,%.4f,%.3f,"
                "%g,%g,%g,%g,%g,%g,%.6f,%.4f",
                r.method.c_str(), r.object.c_str(), r.mass, r.condition.c_str(), r.seed, r.grasp, r.goal_x, r.goal_y,
                r.goal_z, r.goal_yaw, r.waypoint_z, r.tracking_error, r.carry_error, r.ee_error_l, r.ee_error_r,
                r.max_object_error, r.success, r.dropped, r.infeasible_ticks, r.max_abs_torque, r.max_internal_force,
                r.wall_s, r.k[0], r.k[1], r.k[2], r.k[3], r.k[4], r.k[5], r.joint_limit_excess, r.joint_speed_ratio);
  return buf;
}

EpisodeRow parse_csv_row(const std::string& line, int n) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) f.push_back(cell);
  if (!line.empty() && line.back() == ',') f.push_back("");
  const size_t want = 30;
  auto where = [&](size_t c) { return "episode CSV line " + std::to_string(n) + " column " + std::to_string(c + 1); };
  if (f.size() != want)
    throw std::runtime_error("episode CSV line " + std::to_string(n) + ": " + std::to_string(f.size()) + " columns, expected " + std::to_string(want));
  auto num = [&](size_t c) {
    char* end = nullptr;
    double v = std::strtod(f[c].c_str(), &end);
    if (f[c].empty() || *end != '\0' || std::isnan(v)) throw std::runtime_error(where(c) + ": not a number: '" + f[c] + "'");
    return v;
  };
  EpisodeRow r;
  r.method = f[0];
  r.object = f[1];
  r.mass = num(2);
  r.condition = f[3];
  r.seed = (long long)num(4);
  r.grasp = int(num(5));
  double* dst[] = {&r.goal_x, &r.goal_y, &r.goal_z, &r.goal_yaw, &r.waypoint_z, &r.tracking_error, &r.carry_error,
                   &r.ee_error_l, &r.ee_error_r, &r.max_object_error};
  for (size_t i = 0; i < 10; ++i) *dst[i] = num(6 + i);
  r.success = int(num(16));
  r.dropped = int(num(17));
  r.infeasible_ticks = (long long)num(18);
  r.max_abs_torque = num(19);
  r.max_internal_force = num(20);
  r.wall_s = num(21);
  for (int k = 0; k < 6; ++k) r.k[k] = num(22 + k);
  r.joint_limit_excess = num(28);
  r.joint_speed_ratio = num(29);
  return r;
}

std::vector<EpisodeRow> read_episode_csv(const std::string& path) {
  std::vector<EpisodeRow> rows;
  std::ifstream in(path);
  if (!in) return rows;
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bool complete_last = !content.empty() && content.back() == '\n';
  std::stringstream ss(content);
  std::string line;
  int n = 0;
  std::vector<std::string> lines;
  while (std::getline(ss, line)) lines.push_back(line);
  if (!complete_last && !lines.empty()) lines.pop_back();  // cut off mid-write
  for (const auto& l : lines) {
    ++n;
    if (n == 1) {
      if (l != episode_csv_header()) throw std::runtime_error("'" + path + "' is not an episode CSV of this version (header differs)");
      continue;
    }
    if (!l.empty()) rows.push_back(parse_csv_row(l, n));
  }
  return rows;
}

void drop_partial_line(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return;
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t keep = content.rfind('\n');
  keep = keep == std::string::npos ? 0 : keep + 1;
  if (keep != content.size()) std::filesystem::resize_file(path, keep);
}

}  // namespace davil
