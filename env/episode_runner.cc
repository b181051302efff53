#include "env/episode_runner.h"

#include <chrono>
#include <stdexcept>

#include "controller/controller_core.h"

namespace davil {

namespace {
// The in-process source's K was refused by the controller's door: out of range, named.
[[noreturn]] void refuse_stiffness(const StiffnessPair& k) {
  for (int a = 0; a < 2; ++a)
    if (auto why = stiffness_fault(k[a])) throw std::invalid_argument("stiffness of arm " + std::to_string(a) + ": " + *why);
  throw std::logic_error("the controller refused an in-process stiffness decision");
}
}  // namespace

ArmStateView view_of(const SimState& s) {
  ArmStateView v;
  v.tick = s.tick;
  v.q = s.q;
  v.qd = s.qd;
  v.finger_width = s.finger_width;
  v.object = Pose::from7(s.object_pose.data());
  v.tool = tool_poses(s);
  v.wrench = s.wrench;
  return v;
}

std::array<Pose, 2> tool_poses(const SimState& s) {
  return {Pose::from7(s.tool_pose[0].data()), Pose::from7(s.tool_pose[1].data())};
}

EpisodeRunner::EpisodeRunner(const std::string& models_dir)
    : models_dir_(models_dir),
      grasps_(GraspTable::load(models_dir + "/grasps.txt")),
      model_(models_dir + "/panda.urdf") {}

Scene& EpisodeRunner::scene(const std::string& object, double mass, bool joint_friction) {
  if (!sim_) {
    ArmCondition c;
    c.joint_friction = joint_friction;
    sim_ = std::make_unique<SimCore>(SceneConfig{models_dir_, object, mass, joint_friction}, c);
  } else if (sim_->condition().joint_friction != joint_friction) {
    ArmCondition c = sim_->condition();
    c.joint_friction = joint_friction;
    sim_->set_condition(c);
  }
  sim_->select(object, mass);
  return sim_->scene();
}

EpisodeResult EpisodeRunner::run(const EpisodeConfig& config, StiffnessSource& stiffness) {
  auto wall0 = std::chrono::steady_clock::now();
  const Task& task = config.task;
  scene(task.object, task.mass, config.condition.joint_friction);
  SimCore& sim = *sim_;
  sim.set_condition(config.condition);
  sim.start(task.object, task.mass, [&] {
    Eigen::Matrix<double, 7, 1> p;
    task.start.to7(p.data());
    return p;
  }(), uint64_t(task.seed));
  ControllerCoreConfig cc;
  cc.mode = parse_control_mode(config.controller.law);
  if (cc.mode == ControlMode::kHold) throw std::invalid_argument("an episode needs a control law (qp, ic or ic-osc), not hold");
  cc.controller = config.controller;
  cc.controller.loop_delay_ticks = config.condition.delay_ticks;  // the loop this runner closes
  ControllerCore core(model_, cc);
  TaskController& ctl = *core.task();
  if (config.input_hook) ctl.set_input_hook(config.input_hook);
  // The plan starts from the true tool poses (the trajectory's reading of the first state).
  core.add_plan(0, make_plan(task, grasps_, tool_poses(sim.scene().state()), config.timing));
  core.begin(0, view_of(sim.state()));
  stiffness.reset(uint64_t(task.seed));

  EpisodeResult res;
  ControlOutput out;
  double qp_sum = 0;
  while (true) {
    const SimState& s = sim.state();
    ArmStateView v = view_of(s);
    const StiffnessPair K = stiffness.decide(v, ctl);
    // Through the bus's door: the in-process sender decides at every tick, its clock its ticks.
    if (core.offer_stiffness({K, 0, s.tick, s.tick + 1}, nullptr) != StiffnessVerdict::kApplied) refuse_stiffness(K);
    core.tick(0, v, {s.time, sim.guard().fallback(), sim.guard().applied(), sim.guard().rejected()}, &out);
    if (config.on_controller) config.on_controller(ctl);
    if (ctl.done() || (config.stop_when_dropped && ctl.metrics().dropped())) break;
    if (config.on_command) config.on_command(s.tick, ctl.ref(), out);
    if (config.record_torques) res.torques.push_back(out.tau);
    qp_sum += out.qp_solve_us;
    res.mean_k += K[0];
    res.qp_solve_us_max = std::max(res.qp_solve_us_max, out.qp_solve_us);
    TorqueCommand cmd;
    cmd.state_tick = s.tick;
    cmd.num_joints = kDof;
    cmd.tau = out.tau.data();
    cmd.finger_width = out.finger_width;
    cmd.finger_force = out.finger_force;
    sim.submit(cmd);
    sim.step();
    if (config.on_tick) config.on_tick(sim.state().tick, ctl.ref(), sim.scene());
  }
  res.metrics = ctl.metrics();
  for (int a = 0; a < 2; ++a) {
    res.stiffness_held_ticks += ctl.tank(a).held_ticks();
    res.stiffness_net_j += ctl.tank(a).injected();
    res.stiffness_budget_j += config.controller.tank.initial_j + ctl.tank(a).filled();
  }
  res.ticks = sim.state().tick;
  res.qp_solve_us_mean = res.ticks ? qp_sum / double(res.ticks) : 0;
  if (res.ticks) res.mean_k /= double(res.ticks);
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

}  // namespace davil
