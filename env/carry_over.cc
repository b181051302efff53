#include "env/carry_over.h"

#include <map>
#include <sstream>

#include "env/episode_csv.h"

namespace davil {

CarryOver carry_over(const Protocol& now, const std::string& old_fingerprint, const std::vector<EpisodeRow>& old_rows) {
  std::set<std::string> old_lines;
  std::istringstream in(old_fingerprint);
  for (std::string line; std::getline(in, line);) old_lines.insert(line);
  CarryOver out;
  for (const auto& e : now.episodes()) {
    const std::string& line = now.method(e).fingerprint;
    (old_lines.count(line) ? out.kept : out.rerun).insert(line);
  }
  std::vector<const EpisodeRow*> slot(now.episodes().size(), nullptr);
  for (const auto& r : old_rows) {
    const long i = now.index_of(r);
    if (i < 0) continue;
    if (out.kept.count(now.method(now.episodes()[size_t(i)]).fingerprint)) slot[size_t(i)] = &r;
  }
  for (const EpisodeRow* r : slot)
    if (r) out.rows.push_back(*r);
  return out;
}

std::string check_carried(const Protocol& now, const EvaluationRunner& runner, const std::vector<EpisodeRow>& rows,
                          int samples, int jobs) {
  if (rows.empty() || samples <= 0) return "";
  std::set<size_t> pick;
  std::set<std::string> seen;
  for (size_t i = 0; i < rows.size(); ++i)  // every carried method once: its first row
    if (seen.insert(now.method(now.episodes()[size_t(now.index_of(rows[i]))]).fingerprint).second) pick.insert(i);
  const size_t n = std::min(rows.size(), size_t(samples));
  for (size_t k = 0; k < n; ++k) pick.insert(k * rows.size() / n);
  std::vector<EvalEpisode> list;
  std::vector<const EpisodeRow*> want;
  for (size_t i : pick) {
    list.push_back(now.episodes()[size_t(now.index_of(rows[i]))]);
    want.push_back(&rows[i]);
  }
  std::string bad;
  runner.run_all(list, jobs, [&](size_t i, const EpisodeRow& got) {
    if (bad.empty() && !same_result(*want[i], got))
      bad = "episode " + got.key() + " ran differently from the carried row:\n  carried " + to_csv(*want[i]) +
            "\n  now     " + to_csv(got);
  });
  return bad;
}

}  // namespace davil
