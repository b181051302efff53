#include "env/evaluation_runner.h"

#include "env/episode_runner.h"
#include "env/ordered_pool.h"
#include "env/policy_stiffness.h"
#include "env/stiffness_choice.h"
#include "env/workspace.h"

namespace davil {

// A thread's simulator, model, workspace and goal boxes (scenes are reused while the object and
// mass stay the same: the protocol's order keeps them so).
struct EvaluationRunner::Worker {
  EpisodeRunner runner;
  Workspace workspace;
  std::map<std::string, WorkspaceBox> boxes = load_workspace(default_workspace_path());
};

EvaluationRunner::EvaluationRunner(const Protocol& protocol) : protocol_(protocol) {
  const std::string root = protocol.options().root.empty() ? "." : protocol.options().root;
  for (const auto& e : protocol.episodes()) {
    const EvalMethod& m = protocol.method(e);
    if (m.source == StiffnessSourceKind::kPolicy && !policies_.count(m.policy))
      policies_[m.policy] = std::make_unique<Policy>(Policy::load(root + "/" + m.policy));
  }
}

namespace {
EpisodeRow run_on(EpisodeRunner& runner, Workspace& ws, const std::map<std::string, WorkspaceBox>& boxes,
                  const Protocol& protocol, const std::map<std::string, std::unique_ptr<Policy>>& policies,
                  const EvalEpisode& e, std::vector<TraceRow>* trace) {
  const EvalMethod& m = protocol.method(e);
  auto box = boxes.find(e.object);
  if (box == boxes.end()) throw std::runtime_error("evaluation: object '" + e.object + "' has no workspace");
  EpisodeConfig c;
  c.task = make_task(ws, box->second, e.object, e.mass, e.seed, e.grasp);
  c.condition = ArmCondition::by_name(e.condition);
  c.controller.law = m.law;
  StiffnessSources sources;
  StiffnessSource& K = sources.get(m.source == StiffnessSourceKind::kPolicy    ? StiffnessChoice::learned(*policies.at(m.policy))
                                   : m.source == StiffnessSourceKind::kUniform ? StiffnessChoice::uniform()
                                                                             : StiffnessChoice::fixed(m.k));
  if (trace) record_trace(c, runner.scene(e.object, e.mass, c.condition.joint_friction), trace);
  EpisodeResult r = runner.run(c, K);
  return episode_row(e.method, e.condition, c.task, r);
}
}  // namespace

EpisodeRow EvaluationRunner::run(const EvalEpisode& e, std::vector<TraceRow>* trace) const {
  static thread_local std::unique_ptr<Worker> w;
  if (!w) w = std::make_unique<Worker>();
  return run_on(w->runner, w->workspace, w->boxes, protocol_, policies_, e, trace);
}

void EvaluationRunner::run_all(const std::vector<EvalEpisode>& list, int jobs,
                               const std::function<void(size_t, const EpisodeRow&)>& on_row) const {
  run_in_order(
      list.size(), jobs, [] { return std::make_unique<Worker>(); },
      [&](std::unique_ptr<Worker>& w, size_t j) {
        return run_on(w->runner, w->workspace, w->boxes, protocol_, policies_, list[j], nullptr);
      },
      on_row);
}

}  // namespace davil
