#include "env/episode_runner.h"

#include <chrono>

namespace davil {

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
  if (!scene_ || scene_->config().object != object || scene_->config().mass != mass ||
      scene_->config().joint_friction != joint_friction)
    scene_ = std::make_unique<Scene>(SceneConfig{models_dir_, object, mass, joint_friction});
  return *scene_;
}

EpisodeResult EpisodeRunner::run(const EpisodeConfig& config, StiffnessSource& stiffness) {
  auto wall0 = std::chrono::steady_clock::now();
  const Task& task = config.task;
  Scene& sc = scene(task.object, task.mass, config.condition.joint_friction);
  StartState start = sc.standard_start();
  task.start.to7(start.object_pose.data());
  sc.reset(start);
  GuardLimits limits = GuardLimits::for_scene(sc);
  limits.delay_ticks = config.condition.delay_ticks;
  CommandGuard guard(limits);
  MeasurementNoise noise(config.condition);
  noise.reset(uint64_t(task.seed));
  TaskController ctl(model_, config.controller);
  if (config.input_hook) ctl.set_input_hook(config.input_hook);
  SimState s = sc.state();
  Plan plan = make_plan(task, grasps_, tool_poses(s), config.timing);
  noise.apply(&s);
  ctl.start(plan, view_of(s));
  stiffness.reset(uint64_t(task.seed));

  EpisodeResult res;
  ControlOutput out;
  double qp_sum = 0;
  while (true) {
    ArmStateView v = view_of(s);
    StiffnessPair K = stiffness.decide(v, ctl);
    ctl.step(v, K, &out);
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
    guard.submit(cmd, s.tick);
    // The driver's fallback holds with its own joint readings, not the reported (noised) ones.
    sc.step(guard.input(s.tick, sc.bias(), sc.joint_positions(), sc.joint_velocities()));
    s = sc.state();
    noise.apply(&s);
    if (config.on_tick) config.on_tick(s.tick, ctl.ref(), sc);
  }
  res.metrics = ctl.metrics();
  res.ticks = s.tick;
  res.qp_solve_us_mean = res.ticks ? qp_sum / double(res.ticks) : 0;
  if (res.ticks) res.mean_k /= double(res.ticks);
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

}  // namespace davil
