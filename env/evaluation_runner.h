// Runs the evaluation protocol's episodes in one process: each worker thread its own episode
// runner (scene, model) and workspace; the policies of the protocol loaded once and shared
// read-only. Rows come back in the order of the list, whatever the number of threads, so the
// CSV of a run does not depend on --jobs.
#pragma once
#include <functional>
#include <map>
#include <memory>

#include "env/evaluation.h"
#include "policy/policy.h"
#include "env/tick_trace.h"

namespace davil {

class EvaluationRunner {
 public:
  // Loads every policy file the protocol names (refused files throw, naming the mismatch).
  explicit EvaluationRunner(const Protocol& protocol);
  // One episode, on the calling thread. trace: every tick's stage, K, torque and object error.
  EpisodeRow run(const EvalEpisode& e, std::vector<TraceRow>* trace = nullptr) const;
  // `list` on `jobs` threads; on_row(i, row) is called for i = 0, 1, ... in order (under a lock).
  // The first episode that throws stops the run and is rethrown.
  void run_all(const std::vector<EvalEpisode>& list, int jobs,
               const std::function<void(size_t, const EpisodeRow&)>& on_row) const;

 private:
  struct Worker;
  const Protocol& protocol_;
  std::map<std::string, std::unique_ptr<Policy>> policies_;  // by file, relative to the root
};

}  // namespace davil
