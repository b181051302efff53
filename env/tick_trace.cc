#include "env/tick_trace.h"

#include <cstdio>
#include <algorithm>
#include <limits>
#include <memory>

#include "controller/episode_metrics.h"

namespace davil {

const std::string& trace_csv_header() {
  static const std::string h = [] {
    std::string s = "object,mass,seed,tick,stage,k_x,k_y,k_z,k_phi,k_theta,k_psi";
    for (int j = 0; j < 14; ++j) s += ",tau_" + std::to_string(j);
    return s + ",object_error,qp_status,internal_force,joint_limit_margin";
  }();
  return h;
}

std::string to_csv(const TraceRow& r) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s,%g,%lld,%lld,%d", r.object.c_str(), r.mass, r.seed, r.tick, r.stage);
  std::string s = buf;
  for (int i = 0; i < 6; ++i) {
    std::snprintf(buf, sizeof buf, ",%g", r.k[i]);
    s += buf;
  }
  for (int j = 0; j < 14; ++j) {
    std::snprintf(buf, sizeof buf, ",%.4f", r.tau[j]);
    s += buf;
  }
  std::snprintf(buf, sizeof buf, ",%.6f,%d,%.3f,%.6f", r.object_error, r.qp_status, r.internal_force, r.joint_limit_margin);
  return s + buf;
}

const std::array<ArmLimits, 2>& panda_limits() {
  static const std::array<ArmLimits, 2> limits = DualArmModel().limits();
  return limits;
}

void record_trace(EpisodeConfig& c, const Scene& scene, std::vector<TraceRow>* out) {
  auto row = std::make_shared<TraceRow>();
  row->object = c.task.object;
  row->mass = c.task.mass;
  row->seed = c.task.seed;
  c.input_hook = [row](ControlInput& in) { row->k = in.K[0]; };
  // The scene still holds the state the command answers: the runner steps it after on_command.
  c.on_command = [row, &scene, out](int64_t tick, const PlanSample& ref, ControlOutput& o) {
    row->tick = tick;
    row->stage = ref.stage;
    row->tau = o.tau;
    const double* p = scene.data()->qpos + scene.object_qpos();
    row->object_error = object_error(ref, Eigen::Vector3d(p[0], p[1], p[2]));
    row->qp_status = o.qp_status;
    const SimState st = scene.state();
    const std::array<Pose, 2> tool{Pose::from7(st.tool_pose[0].data()), Pose::from7(st.tool_pose[1].data())};
    row->internal_force = internal_force(tool, {Vector6d(st.wrench[0]), Vector6d(st.wrench[1])});
    row->joint_limit_margin = joint_limit_margin(Vector14d(st.q), panda_limits());
    out->push_back(*row);
  };
}

}  // namespace davil
