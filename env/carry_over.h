// Carrying an earlier evaluation run's rows into a new protocol (evaluate --reuse DIR): after a
// retraining only the methods whose inputs changed need their episodes again. A method's rows
// carry over when its fingerprint line (condition, object, method, law, and K, "uniform" or the
// policy file's checksum) is the same in both runs. What the lines do not cover - the code,
// the models, the workspace - is checked by running a sample of the carried rows again: they
// must come out equal in every column but wall_s.
#pragma once
#include <set>
#include <string>
#include <vector>

#include "env/evaluation.h"
#include "env/evaluation_runner.h"

namespace davil {

struct CarryOver {
  std::vector<EpisodeRow> rows;   // the old rows the new protocol takes, in protocol order
  std::set<std::string> kept;     // fingerprint lines of the methods carried
  std::set<std::string> rerun;    // the new protocol's lines the old run does not have
};

// old_fingerprint: the earlier run's protocol.txt; old_rows: its episodes.csv. Old rows of
// episodes outside the new protocol are left out.
CarryOver carry_over(const Protocol& now, const std::string& old_fingerprint, const std::vector<EpisodeRow>& old_rows);

// Runs `samples` of the carried rows again (spread evenly over them, each method's first row
// among them) and returns a description of the first that differs, or "" when all are equal.
std::string check_carried(const Protocol& now, const EvaluationRunner& runner, const std::vector<EpisodeRow>& rows,
                          int samples, int jobs);

}  // namespace davil
