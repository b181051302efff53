#include "env/episode_csv.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "env/workspace.h"

namespace davil {

namespace {

// The schema, declared once: each column's name, its printf conversion and the row's field. The
// header, the writer and the reader are all read off this table.
using Field = std::variant<std::string*, double*, int*, long long*>;
struct Column {
  const char* name;
  const char* format;
  Field (*field)(EpisodeRow&);
};

#define DAVIL_COLUMN(name, format, member) {name, format, [](EpisodeRow& r) -> Field { return &r.member; }}
const std::array<Column, 30> kColumns{{
    DAVIL_COLUMN("method", "%s", method),
    DAVIL_COLUMN("object", "%s", object),
    DAVIL_COLUMN("mass", "%g", mass),
    DAVIL_COLUMN("condition", "%s", condition),
    DAVIL_COLUMN("seed", "%lld", seed),
    DAVIL_COLUMN("grasp", "%d", grasp),
    DAVIL_COLUMN("goal_x", "%.6f", goal_x),
    DAVIL_COLUMN("goal_y", "%.6f", goal_y),
    DAVIL_COLUMN("goal_z", "%.6f", goal_z),
    DAVIL_COLUMN("goal_yaw", "%.6f", goal_yaw),
    DAVIL_COLUMN("waypoint_z", "%.6f", waypoint_z),
    DAVIL_COLUMN("tracking_error", "%.7f", tracking_error),
    DAVIL_COLUMN("carry_error", "%.7f", carry_error),
    DAVIL_COLUMN("ee_error_l", "%.7f", ee_error_l),
    DAVIL_COLUMN("ee_error_r", "%.7f", ee_error_r),
    DAVIL_COLUMN("max_object_error", "%.7f", max_object_error),
    DAVIL_COLUMN("success", "%d", success),
    DAVIL_COLUMN("dropped", "%d", dropped),
    DAVIL_COLUMN("infeasible_ticks", "%lld", infeasible_ticks),
    DAVIL_COLUMN("max_abs_torque", "%.4f", max_abs_torque),
    DAVIL_COLUMN("max_internal_force", "%.4f", max_internal_force),
    DAVIL_COLUMN("wall_s", "%.3f", wall_s),
    DAVIL_COLUMN("k_x", "%g", k[0]),
    DAVIL_COLUMN("k_y", "%g", k[1]),
    DAVIL_COLUMN("k_z", "%g", k[2]),
    DAVIL_COLUMN("k_phi", "%g", k[3]),
    DAVIL_COLUMN("k_theta", "%g", k[4]),
    DAVIL_COLUMN("k_psi", "%g", k[5]),
    DAVIL_COLUMN("joint_limit_excess", "%.6f", joint_limit_excess),
    DAVIL_COLUMN("joint_speed_ratio", "%.4f", joint_speed_ratio),
}};
#undef DAVIL_COLUMN

}  // namespace

const std::string& episode_csv_header() {
  static const std::string h = [] {
    std::string joined;
    for (const Column& c : kColumns) joined += (joined.empty() ? "" : ",") + std::string(c.name);
    return joined;
  }();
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
  EpisodeRow& row = const_cast<EpisodeRow&>(r);  // the table's fields are only read here
  std::string line;
  char buf[256];
  for (const Column& c : kColumns) {
    std::visit([&](auto* v) {
      if constexpr (std::is_same_v<decltype(v), std::string*>) std::snprintf(buf, sizeof buf, c.format, v->c_str());
      else std::snprintf(buf, sizeof buf, c.format, *v);
    }, c.field(row));
    if (!line.empty()) line += ',';
    line += buf;
  }
  return line;
}

EpisodeRow parse_csv_row(const std::string& line, int n) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) f.push_back(cell);
  if (!line.empty() && line.back() == ',') f.push_back("");
  const size_t want = kColumns.size();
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
  for (size_t c = 0; c < want; ++c)
    std::visit([&](auto* v) {
      using T = std::remove_pointer_t<decltype(v)>;
      if constexpr (std::is_same_v<T, std::string>) *v = f[c];
      else *v = T(num(c));
    }, kColumns[c].field(r));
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
