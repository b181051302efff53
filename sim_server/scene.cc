#include "sim_server/scene.h"

#include "sim_server/arm_condition.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <stdexcept>

#ifndef DAVIL_MODELS_DIR
#define DAVIL_MODELS_DIR "models"
#endif

namespace davil {

namespace {
const char* kPrefix[2] = {"l", "r"};

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s;
}
}  // namespace

const std::vector<double>& object_masses() {
  static const std::vector<double> m{0.5, 1.0, 2.5, 5.0};
  return m;
}

std::string default_models_dir() {
  const char* env = std::getenv("DAVIL_MODELS_DIR");
  return env && *env ? env : DAVIL_MODELS_DIR;
}

std::vector<std::string> object_names(const std::string& models_dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(models_dir, ec)) {
    std::string f = e.path().filename().string();
    if (f.rfind("scene_", 0) == 0 && e.path().extension() == ".xml")
      names.push_back(f.substr(6, f.size() - 10));
  }
  std::sort(names.begin(), names.end());
  return names;
}

int Scene::id(int type, const std::string& name) const {
  int i = mj_name2id(model_, type, name.c_str());
  if (i < 0) throw std::runtime_error("model " + config_.object + " has no element '" + name + "'");
  return i;
}

Scene::Scene(const SceneConfig& config) : config_(config) {
  auto names = object_names(config.models_dir);
  if (names.empty())
    throw std::runtime_error("no scene files (scene_<object>.xml) in models directory '" +
                             config.models_dir + "'");
  if (std::find(names.begin(), names.end(), config.object) == names.end())
    throw std::invalid_argument("unknown object '" + config.object + "': valid objects are " + join(names));
  const auto& masses = object_masses();
  if (!std::isfinite(config.mass) ||
      std::none_of(masses.begin(), masses.end(), [&](double m) { return std::abs(m - config.mass) < 1e-9; })) {
    std::ostringstream os;
    os << "unsupported object mass " << config.mass << " kg: valid masses are 0.5, 1, 2.5, 5";
    throw std::invalid_argument(os.str());
  }
  std::string path = config.models_dir + "/scene_" + config.object + ".xml";
  char err[1000] = "";
  {
    // MuJoCo 2.2's XML parser and compiler keep global state: one load at a time.
    static std::mutex load_mutex;
    std::lock_guard<std::mutex> lock(load_mutex);
    model_ = mj_loadXML(path.c_str(), nullptr, err, sizeof(err));
  }
  if (!model_) throw std::runtime_error("cannot load model '" + path + "': " + err);
  data_ = mj_makeData(model_);

  for (int a = 0; a < kNumArms; ++a) {
    std::string p = kPrefix[a];
    for (int j = 0; j < kArmDof; ++j) {
      int jid = id(mjOBJ_JOINT, p + "_joint" + std::to_string(j + 1));
      arm_qpos_[a][j] = model_->jnt_qposadr[jid];
      arm_dof_[a][j] = model_->jnt_dofadr[jid];
      arm_act_[a][j] = id(mjOBJ_ACTUATOR, p + "_tau" + std::to_string(j + 1));
    }
    for (int k = 0; k < 2; ++k) {
      std::string n = p + "_finger_" + (k == 0 ? "a" : "b");
      finger_qpos_[a][k] = model_->jnt_qposadr[id(mjOBJ_JOINT, n)];
      finger_act_[a][k] = id(mjOBJ_ACTUATOR, n);
    }
    tcp_site_[a] = id(mjOBJ_SITE, p + "_tcp");
    ft_force_adr_[a] = model_->sensor_adr[id(mjOBJ_SENSOR, p + "_ft_force")];
    ft_torque_adr_[a] = model_->sensor_adr[id(mjOBJ_SENSOR, p + "_ft_torque")];
  }
  int oj = id(mjOBJ_JOINT, "object_free");
  object_qpos_ = model_->jnt_qposadr[oj];
  object_dof_ = model_->jnt_dofadr[oj];
  object_body_ = id(mjOBJ_BODY, "object");

  // The object files hold masses for 1 kg; scale mass and inertia together (same geometry,
  // uniformly denser), then let MuJoCo recompute the constants that depend on them.
  double total = model_->body_mass[object_body_];
  double s = config.mass / total;
  model_->body_mass[object_body_] *= s;
  for (int k = 0; k < 3; ++k) model_->body_inertia[3 * object_body_ + k] *= s;
  mj_setConst(model_, data_);
  reset();
}

Scene::~Scene() {
  if (data_) mj_deleteData(data_);
  if (model_) mj_deleteModel(model_);
}

StartState Scene::standard_start() const {
  int key = mj_name2id(model_, mjOBJ_KEY, "start");
  const mjtNum* qpos = key >= 0 ? model_->key_qpos + key * model_->nq : model_->qpos0;
  StartState s;
  for (int a = 0; a < kNumArms; ++a) {
    for (int j = 0; j < kArmDof; ++j) s.q[a * kArmDof + j] = qpos[arm_qpos_[a][j]];
    s.finger_width[a] = qpos[finger_qpos_[a][0]] + qpos[finger_qpos_[a][1]];
  }
  for (int k = 0; k < 7; ++k) s.object_pose[k] = qpos[object_qpos_ + k];
  return s;
}

void Scene::reset() { reset(standard_start()); }

void Scene::reset(const StartState& start) {
  mj_resetData(model_, data_);
  for (int a = 0; a < kNumArms; ++a) {
    for (int j = 0; j < kArmDof; ++j) data_->qpos[arm_qpos_[a][j]] = start.q[a * kArmDof + j];
    double half = std::clamp(start.finger_width[a], 0.0, kMaxFingerWidth) / 2;
    for (int k = 0; k < 2; ++k) {
      data_->qpos[finger_qpos_[a][k]] = half;
      data_->ctrl[finger_act_[a][k]] = half;
    }
  }
  Eigen::Quaterniond oq(start.object_pose[3], start.object_pose[4], start.object_pose[5], start.object_pose[6]);
  oq.normalize();
  for (int k = 0; k < 3; ++k) data_->qpos[object_qpos_ + k] = start.object_pose[k];
  data_->qpos[object_qpos_ + 3] = oq.w();
  data_->qpos[object_qpos_ + 4] = oq.x();
  data_->qpos[object_qpos_ + 5] = oq.y();
  data_->qpos[object_qpos_ + 6] = oq.z();
  tick_ = 0;
  last_tau_.setZero();
  friction_.setZero();
  mj_forward(model_, data_);
}

void Scene::set_arm_state(const Vector14d& q, const Vector14d& qd, const std::array<double, 2>& finger_width) {
  for (int a = 0; a < kNumArms; ++a) {
    for (int j = 0; j < kArmDof; ++j) {
      data_->qpos[arm_qpos_[a][j]] = q[a * kArmDof + j];
      data_->qvel[arm_dof_[a][j]] = qd[a * kArmDof + j];
    }
    for (int k = 0; k < 2; ++k) data_->qpos[finger_qpos_[a][k]] = finger_width[a] / 2;
  }
  mj_forward(model_, data_);
}

void Scene::step(const SimInput& in) {
  // mj_step split in two: step2 integrates with the controls set now, step1 then computes
  // kinematics and bias forces of the new state, so state() and bias() are always current.
  for (int a = 0; a < kNumArms; ++a) {
    for (int j = 0; j < kArmDof; ++j) data_->ctrl[arm_act_[a][j]] = in.tau[a * kArmDof + j];
    double half = std::clamp(in.finger_width[a], 0.0, kMaxFingerWidth) / 2;
    double force = std::clamp(in.finger_force[a], 0.0, kMaxGripForce);
    // Grip force limit = the position servo's force range (per-scene model, so writing it here
    // is how the hand's "grasp with force F" command is applied).
    for (int k = 0; k < 2; ++k) {
      int act = finger_act_[a][k];
      data_->ctrl[act] = half;
      model_->actuator_forcerange[2 * act] = -force;
      model_->actuator_forcerange[2 * act + 1] = force;
    }
  }
  if (config_.joint_friction) {
    for (int a = 0; a < kNumArms; ++a) {
      Vector7d qd;
      for (int j = 0; j < kArmDof; ++j) qd[j] = data_->qvel[arm_dof_[a][j]];
      Vector7d f = gaz_friction(qd);
      for (int j = 0; j < kArmDof; ++j) {
        friction_[a * kArmDof + j] = -f[j];
        data_->qfrc_applied[arm_dof_[a][j]] = -f[j];
      }
    }
  }
  last_tau_ = in.tau;
  mj_step2(model_, data_);
  mj_step1(model_, data_);
  ++tick_;
}

Vector14d Scene::bias() const {
  Vector14d b;
  for (int a = 0; a < kNumArms; ++a)
    for (int j = 0; j < kArmDof; ++j) b[a * kArmDof + j] = data_->qfrc_bias[arm_dof_[a][j]];
  return b;
}

Vector14d Scene::joint_velocities() const {
  Vector14d qd;
  for (int a = 0; a < kNumArms; ++a)
    for (int j = 0; j < kArmDof; ++j) qd[a * kArmDof + j] = data_->qvel[arm_dof_[a][j]];
  return qd;
}

Vector14d Scene::joint_positions() const {
  Vector14d q;
  for (int a = 0; a < kNumArms; ++a)
    for (int j = 0; j < kArmDof; ++j) q[a * kArmDof + j] = data_->qpos[arm_qpos_[a][j]];
  return q;
}

SimState Scene::state() const {
  SimState s;
  s.tick = tick_;
  s.time = data_->time;
  for (int a = 0; a < kNumArms; ++a) {
    for (int j = 0; j < kArmDof; ++j) {
      s.q[a * kArmDof + j] = data_->qpos[arm_qpos_[a][j]];
      s.qd[a * kArmDof + j] = data_->qvel[arm_dof_[a][j]];
    }
    s.finger_width[a] = data_->qpos[finger_qpos_[a][0]] + data_->qpos[finger_qpos_[a][1]];
    int site = tcp_site_[a];
    mjtNum quat[4];
    mju_mat2Quat(quat, data_->site_xmat + 9 * site);
    for (int k = 0; k < 3; ++k) s.tool_pose[a][k] = data_->site_xpos[3 * site + k];
    for (int k = 0; k < 4; ++k) s.tool_pose[a][3 + k] = quat[k];
    for (int k = 0; k < 3; ++k) {
      s.wrench[a][k] = data_->sensordata[ft_force_adr_[a] + k];
      s.wrench[a][3 + k] = data_->sensordata[ft_torque_adr_[a] + k];
    }
  }
  s.tau = last_tau_;
  for (int k = 0; k < 7; ++k) s.object_pose[k] = data_->qpos[object_qpos_ + k];
  // Free-joint qvel is linear velocity in the world frame and angular velocity in the body
  // frame; report both in the world frame.
  for (int k = 0; k < 3; ++k) s.object_twist[k] = data_->qvel[object_dof_ + k];
  Eigen::Quaterniond oq(s.object_pose[3], s.object_pose[4], s.object_pose[5], s.object_pose[6]);
  Eigen::Vector3d w_body(data_->qvel[object_dof_ + 3], data_->qvel[object_dof_ + 4], data_->qvel[object_dof_ + 5]);
  s.object_twist.tail<3>() = oq.normalized() * w_body;
  s.contacts = data_->ncon;
  return s;
}

}  // namespace davil
