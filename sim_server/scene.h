// Scene: the MuJoCo dual-Panda scene with one object at one mass. Loads the model, resets to a
// start state, steps physics at 1 ms with 14 joint torques and the two hands' finger commands,
// and reads back the state a driver would report. No LCM here: sim_server's process and the
// in-process episode runner both use this class.
//
// Assumes the model files written by tools/gen_models.py (names l_*/r_*, "object" body).
#pragma once
#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <array>
#include <string>
#include <vector>

#include "robot/limits.h"
#include "robot/types.h"

namespace davil {

// Object masses the scene offers (the paper's set), kg.
const std::vector<double>& object_masses();
// Objects with a scene file in models_dir (models/scene_<name>.xml), sorted.
std::vector<std::string> object_names(const std::string& models_dir);
// The default models directory (DAVIL_MODELS_DIR at run time, else the source tree's models/).
std::string default_models_dir();

struct SceneConfig {
  std::string models_dir = default_models_dir();
  std::string object = "chair";
  double mass = 1.0;  // kg, one of object_masses()
  // Gaz et al. 2019 joint friction in the simulated arms (the real condition; see arm_condition.h).
  bool joint_friction = false;
};

// What the simulator applies for one tick.
struct SimInput {
  Vector14d tau = Vector14d::Zero();                    // Nm, [left | right]
  std::array<double, 2> finger_width{kMaxFingerWidth, kMaxFingerWidth};  // m
  std::array<double, 2> finger_force{kMaxGripForce, kMaxGripForce};      // N
};

struct SimState {
  int64_t tick = 0;
  double time = 0.0;
  Vector14d q = Vector14d::Zero();
  Vector14d qd = Vector14d::Zero();
  Vector14d tau = Vector14d::Zero();  // torque applied during the last tick
  std::array<double, 2> finger_width{};
  std::array<Eigen::Matrix<double, 7, 1>, 2> tool_pose{};  // tool site per arm: p, qw qx qy qz
  std::array<Vector6d, 2> wrench{};  // F/T sensor, hand frame
  Eigen::Matrix<double, 7, 1> object_pose = Eigen::Matrix<double, 7, 1>::Zero();  // p, qw qx qy qz
  Vector6d object_twist = Vector6d::Zero();  // world frame, linear then angular
  int contacts = 0;
};

struct StartState {
  Vector14d q;                                 // arm posture
  std::array<double, 2> finger_width{kMaxFingerWidth, kMaxFingerWidth};
  Eigen::Matrix<double, 7, 1> object_pose;    // object frame in world, p then wxyz
};

class Scene {
 public:
  // Throws std::invalid_argument naming the valid choices for an unknown object or mass, and
  // std::runtime_error (with MuJoCo's message) for a missing or broken model file.
  explicit Scene(const SceneConfig& config);
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  // The model's "start" keyframe: ready posture, hands open, object at its default place.
  StartState standard_start() const;
  void reset();  // to standard_start()
  void reset(const StartState& start);
  // Applies `in` for one timestep (1 ms) and advances. Inputs are applied as given: safety
  // (validation, clamping, staleness) is CommandGuard's job, in front of this. With joint
  // friction on, each arm joint also feels -gaz_friction(qd) at the velocity of this tick.
  void step(const SimInput& in);
  SimState state() const;

  // C(q, qd) qd + g(q) of the arm joints, as MuJoCo computes it for the current state: what a
  // driver's own gravity compensation would use.
  Vector14d bias() const;
  // Just the arm joint velocities and positions (what the guard's fallback needs), without building
  // a whole SimState.
  Vector14d joint_velocities() const;
  Vector14d joint_positions() const;

  const SceneConfig& config() const { return config_; }
  double timestep() const { return model_->opt.timestep; }
  int64_t tick() const { return tick_; }
  // Raw access for tests, tools and benchmarks.
  const mjModel* model() const { return model_; }
  mjModel* model() { return model_; }
  mjData* data() { return data_; }
  const mjData* data() const { return data_; }
  // Indices into qpos/qvel of arm a's joint j, of its fingers, and of the object's free joint.
  int arm_qpos(int a, int j) const { return arm_qpos_[a][j]; }
  int arm_dof(int a, int j) const { return arm_dof_[a][j]; }
  int finger_qpos(int a, int k) const { return finger_qpos_[a][k]; }
  int object_qpos() const { return object_qpos_; }
  int object_body() const { return object_body_; }
  int tcp_site(int a) const { return tcp_site_[a]; }
  // Friction torque on the arm joints during the last step (zero without joint friction).
  const Vector14d& friction() const { return friction_; }
  // Writes q, qd and finger widths directly and recomputes derived quantities (mj_forward).
  void set_arm_state(const Vector14d& q, const Vector14d& qd, const std::array<double, 2>& finger_width);

 private:
  int id(int type, const std::string& name) const;

  SceneConfig config_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  int64_t tick_ = 0;
  Vector14d last_tau_ = Vector14d::Zero();
  Vector14d friction_ = Vector14d::Zero();
  int arm_qpos_[2][7]{}, arm_dof_[2][7]{}, arm_act_[2][7]{};
  int finger_qpos_[2][2]{}, finger_act_[2][2]{};
  int object_qpos_ = 0, object_dof_ = 0, object_body_ = 0;
  int tcp_site_[2]{};
  int ft_force_adr_[2]{}, ft_torque_adr_[2]{};
};

}  // namespace davil
