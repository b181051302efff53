#include "env/workspace.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "controller/carry_posture.h"
#include "controller/grasp_posture.h"
#include "trajectory/motion.h"

namespace davil {

namespace {
constexpr double kDeg = M_PI / 180.0;

// What a geom belongs to, for the collision rules.
enum Part : char { kOther = 0, kTable, kObject, kArmLeft, kArmRight, kFingerLeft, kFingerRight, kBase };

// Generous search box for measure(): well beyond what two Pandas 0.9 m apart can share.
const WorkspaceBox kSearch{{-0.3, 1.0}, {-0.8, 0.8}, {0.0, 0.9}, {-150 * kDeg, 150 * kDeg}};
}  // namespace

double yaw_about(const Pose& start, const Pose& pose) {
  Eigen::Quaterniond rel = pose.q * start.q.conjugate();
  double y = 2.0 * std::atan2(rel.z(), rel.w());
  return y > M_PI ? y - 2 * M_PI : y <= -M_PI ? y + 2 * M_PI : y;
}

bool WorkspaceBox::contains(const Pose& start, const Pose& pose, double tol) const {
  double rise = pose.p.z() - start.p.z();
  double yaw_v = yaw_about(start, pose);
  auto in = [tol](double v, const std::array<double, 2>& r) { return v >= r[0] - tol && v <= r[1] + tol; };
  return in(pose.p.x(), x) && in(pose.p.y(), y) && in(rise, z) && in(yaw_v, yaw);
}

std::string default_workspace_path() { return default_models_dir() + "/workspace.txt"; }

std::map<std::string, WorkspaceBox> load_workspace(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read workspace file '" + path + "' (write it with build/tools/measure_workspace)");
  std::map<std::string, WorkspaceBox> boxes;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string name;
    WorkspaceBox b;
    std::string extra;
    if (!(ls >> name >> b.x[0] >> b.x[1] >> b.y[0] >> b.y[1] >> b.z[0] >> b.z[1] >> b.yaw[0] >> b.yaw[1]) || (ls >> extra))
      throw std::runtime_error(path + ":" + std::to_string(n) + ": expected 'object x0 x1 y0 y1 z0 z1 yaw0_deg yaw1_deg'");
    b.yaw[0] *= kDeg;
    b.yaw[1] *= kDeg;
    for (auto* r : {&b.x, &b.y, &b.z, &b.yaw})
      if (!std::isfinite((*r)[0]) || !std::isfinite((*r)[1]) || (*r)[0] > (*r)[1])
        throw std::runtime_error(path + ":" + std::to_string(n) + ": a range is empty or not finite");
    boxes[name] = b;
  }
  if (boxes.empty()) throw std::runtime_error("workspace file '" + path + "' holds no object");
  return boxes;
}

void save_workspace(const std::string& path, const std::map<std::string, WorkspaceBox>& boxes, const std::string& header) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write workspace file '" + path + "'");
  out << header;
  out << "# object  x0 x1 (m)  y0 y1 (m)  z0 z1 (m of rise above rest)  yaw0 yaw1 (deg about the start)\n";
  char buf[256];
  for (const auto& [name, b] : boxes) {
    std::snprintf(buf, sizeof buf, "%s %.3f %.3f %.3f %.3f %.3f %.3f %.1f %.1f\n", name.c_str(), b.x[0], b.x[1], b.y[0],
                  b.y[1], b.z[0], b.z[1], b.yaw[0] / kDeg, b.yaw[1] / kDeg);
    out << buf;
  }
}

struct Workspace::ObjectScene {
  std::unique_ptr<Scene> scene;
  std::vector<char> part;  // per geom
  Pose start;
  Vector14d ready = Vector14d::Zero();
  std::vector<Vector14d> grasp_posture;  // per pair, IK at the start pose (empty q if unreachable)
  std::vector<bool> grasp_ok;
};

Workspace::Workspace(const std::string& models_dir)
    : models_dir_(models_dir), grasps_(GraspTable::load(models_dir + "/grasps.txt")), model_(models_dir + "/panda.urdf") {}

Workspace::~Workspace() = default;

Workspace::ObjectScene& Workspace::scene(const std::string& object) {
  auto it = scenes_.find(object);
  if (it != scenes_.end()) return *it->second;
  auto os = std::make_unique<ObjectScene>();
  os->scene = std::make_unique<Scene>(SceneConfig{models_dir_, object, 1.0});
  const mjModel* m = os->scene->model();
  os->part.assign(m->ngeom, kOther);
  int table = mj_name2id(m, mjOBJ_GEOM, "table");
  for (int g = 0; g < m->ngeom; ++g) {
    int body = m->geom_bodyid[g];
    // Walk up to the first named arm body below the world.
    std::string name = mj_id2name(m, mjOBJ_BODY, body) ? mj_id2name(m, mjOBJ_BODY, body) : "";
    if (g == table) os->part[g] = kTable;
    else if (body == os->scene->object_body()) os->part[g] = kObject;
    else if (name.size() > 2 && (name[0] == 'l' || name[0] == 'r') && name[1] == '_') {
      bool left = name[0] == 'l';
      if (name.find("finger") != std::string::npos) os->part[g] = left ? kFingerLeft : kFingerRight;
      else if (name.find("link0") != std::string::npos) os->part[g] = kBase;
      else os->part[g] = left ? kArmLeft : kArmRight;
    }
  }
  StartState st = os->scene->standard_start();
  os->start = Pose::from7(st.object_pose.data());
  os->ready = st.q;
  for (size_t p = 0; p < grasps_.pairs(object).size(); ++p) {
    Vector14d q = os->ready;
    bool ok = true;
    const GraspPair& gp = grasps_.pair(object, int(p));
    for (int a = 0; a < 2 && ok; ++a) {
      Vector7d qa = q.segment<7>(7 * a);
      ok = ik(a, os->start * (a == 0 ? gp.left : gp.right), &qa, 300);  // from the ready posture: far
      q.segment<7>(7 * a) = qa;
    }
    os->grasp_posture.push_back(q);
    os->grasp_ok.push_back(ok);
  }
  return *scenes_.emplace(object, std::move(os)).first->second;
}

Pose Workspace::start(const std::string& object) { return scene(object).start; }

// Damped least squares from the seed (which keeps the solution near it: no posture pull, whose
// residual would fight convergence); joint limits less the margin are enforced by clamping
// each step. True when within 0.5 mm and 0.005 rad.
bool Workspace::ik(int arm, const Pose& target, Vector7d* q, int max_steps) const {
  return inverse_kinematics(model_.arm(arm), target, kJointMargin, max_steps, q);
}

std::string Workspace::collision(ObjectScene& os, const Pose& pose, const Vector14d& q) const {
  Scene& sc = *os.scene;
  mjData* d = sc.data();
  std::array<double, 2> open{kMaxFingerWidth, kMaxFingerWidth};
  double* oq = d->qpos + sc.object_qpos();
  pose.to7(oq);
  sc.set_arm_state(q, Vector14d::Zero(), open);
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.dist > 0) continue;
    char a = os.part[con.geom1], b = os.part[con.geom2];
    if (a > b) std::swap(a, b);
    auto is_arm = [](char p) { return p == kArmLeft || p == kArmRight; };
    auto is_finger = [](char p) { return p == kFingerLeft || p == kFingerRight; };
    if (a == kTable && b == kBase) continue;                  // the bases stand on the table
    if (a == kObject && b == kBase) return "the object touches an arm's base";
    if (a == kBase || b == kBase) continue;                   // bases and other links: see below
    if (a == kTable && b == kObject) continue;                // resting on the table is fine
    if (a == kObject && is_finger(b)) continue;               // the pads hold the object
    if (a == kTable && (is_arm(b) || is_finger(b))) return "an arm touches the table";
    if (a == kObject && is_arm(b)) return "an arm touches the object";
    bool la = a == kArmLeft || a == kFingerLeft, lb = b == kArmLeft || b == kFingerLeft;
    bool ra = a == kArmRight || a == kFingerRight, rb = b == kArmRight || b == kFingerRight;
    if ((la && rb) || (ra && lb)) return "the arms touch each other";
    // Own-arm link pairs are filtered by the contact bits, so this is a hand or finger on its own
    // arm's forearm or wrist: the laptop's left hand on its link 5 at held-out goal 5013.
    if ((la && lb) || (ra && rb)) return "a hand touches its own arm";
  }
  return "";
}

Reach Workspace::reachable(const std::string& object, int pair, const Pose& pose, const Vector14d* seed, int ik_steps) {
  ObjectScene& os = scene(object);
  Reach r;
  if (pair < 0 || pair >= int(os.grasp_ok.size())) throw std::invalid_argument("no grasp pair " + std::to_string(pair) + " for " + object);
  if (pose.p.z() < os.start.p.z() - 1e-9) {
    r.why = "object below its resting height";
    return r;
  }
  const GraspPair& gp = grasps_.pair(object, pair);
  r.q = seed ? *seed : os.grasp_posture[pair];
  for (int a = 0; a < 2; ++a) {
    Vector7d qa = r.q.segment<7>(7 * a);
    bool ok = ik(a, pose * (a == 0 ? gp.left : gp.right), &qa, ik_steps);
    r.q.segment<7>(7 * a) = qa;
    if (!ok) {
      r.why = std::string(a == 0 ? "left" : "right") + " hand out of reach within the joint margins";
      return r;
    }
    if (CarryPosture::smallest_singular_value(model_.arm(a), qa) < kSingularMargin) {
      r.why = std::string(a == 0 ? "left" : "right") + " arm near a singularity";
      return r;
    }
  }
  r.why = collision(os, pose, r.q);
  r.ok = r.why.empty();
  return r;
}

Reach Workspace::path_reachable(const std::string& object, int pair, const Pose& goal, double waypoint_z) {
  ObjectScene& os = scene(object);
  Pose way;
  way.p = 0.5 * (os.start.p + goal.p);
  way.p.z() = waypoint_z;
  way.q = os.start.q.slerp(0.5, goal.q).normalized();
  Reach r;
  r.q = os.grasp_posture[pair];
  const int kPoints = 4;  // per segment, its end included
  for (int seg = 0; seg < 2; ++seg) {
    const Pose& a = seg == 0 ? os.start : way;
    const Pose& b = seg == 0 ? way : goal;
    for (int k = 1; k <= kPoints; ++k) {
      double s = double(k) / kPoints;
      Pose p;
      p.p = a.p + s * (b.p - a.p);
      p.q = a.q.slerp(s, b.q).normalized();
      Vector14d seed = r.q;
      r = reachable(object, pair, p, &seed);
      if (!r.ok) {
        r.why = std::string(seg == 0 ? "pick" : "place") + " path: " + r.why;
        return r;
      }
    }
  }
  return r;
}

WorkspaceBox Workspace::measure(const std::string& object, int samples, uint64_t seed, std::vector<Pose>* hits) {
  ObjectScene& os = scene(object);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  WorkspaceBox box{{1e9, -1e9}, {1e9, -1e9}, {1e9, -1e9}, {1e9, -1e9}};
  auto grow = [](std::array<double, 2>& r, double v) { r[0] = std::min(r[0], v); r[1] = std::max(r[1], v); };
  for (int i = 0; i < samples; ++i) {
    double x = kSearch.x[0] + u(rng) * (kSearch.x[1] - kSearch.x[0]);
    double y = kSearch.y[0] + u(rng) * (kSearch.y[1] - kSearch.y[0]);
    double z = kSearch.z[0] + u(rng) * (kSearch.z[1] - kSearch.z[0]);
    double yaw = kSearch.yaw[0] + u(rng) * (kSearch.yaw[1] - kSearch.yaw[0]);
    Pose p;
    p.p = Eigen::Vector3d(x, y, os.start.p.z() + z);
    p.q = (Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())) * os.start.q).normalized();
    bool any = false;
    for (size_t g = 0; g < os.grasp_ok.size() && !any; ++g)
      any = os.grasp_ok[g] && reachable(object, int(g), p, nullptr, kMeasureIkSteps).ok;
    if (!any) continue;
    grow(box.x, x);
    grow(box.y, y);
    grow(box.z, z);
    grow(box.yaw, yaw);
    if (hits) hits->push_back(p);
  }
  if (box.x[0] > box.x[1]) throw std::runtime_error("no reachable pose found for " + object);
  return box;
}

GoalDraw Workspace::sample(const std::string& object, int pair, const WorkspaceBox& box, uint64_t seed) {
  ObjectScene& os = scene(object);
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto in = [&](const std::array<double, 2>& r) { return r[0] + u(rng) * (r[1] - r[0]); };
  GoalDraw d;
  for (d.tries = 1; d.tries <= 20000; ++d.tries) {
    double x = in(box.x), y = in(box.y), z = in(box.z), yaw = in(box.yaw);
    // The waypoint lifts the object off the table (at least kMinWaypointRise), else uniform in z.
    double wz = in({std::max(kMinWaypointRise, box.z[0]), std::max(kMinWaypointRise, box.z[1])});
    d.goal.p = Eigen::Vector3d(x, y, os.start.p.z() + z);
    d.goal.q = (Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())) * os.start.q).normalized();
    d.waypoint_z = os.start.p.z() + wz;
    // The goal alone first: most candidates fail there, and cheaply.
    const Reach at_goal = reachable(object, pair, d.goal);
    if (!at_goal.ok) {
      ++d.rejected["goal: " + at_goal.why];
      continue;
    }
    const Reach path = path_reachable(object, pair, d.goal, d.waypoint_z);
    if (path.ok) return d;
    ++d.rejected[path.why];
  }
  throw std::runtime_error("no reachable goal for " + object + " grasp pair " + std::to_string(pair) +
                           " after 20000 candidates: is models/workspace.txt measured for this model?");
}

Task make_task(Workspace& ws, const WorkspaceBox& box, const std::string& object, double mass, int64_t seed,
               int grasp_pair, int64_t episode) {
  Task t;
  t.episode = episode;
  t.object = object;
  t.mass = mass;
  t.seed = seed;
  t.grasp_pair = grasp_pair;
  t.start = ws.start(object);
  GoalDraw d = ws.sample(object, grasp_pair, box, uint64_t(seed));
  t.goal = d.goal;
  t.waypoint_z = d.waypoint_z;
  return t;
}

Task make_task(const std::string& object, double mass, int64_t seed, int grasp_pair, int64_t episode) {
  thread_local Workspace ws;
  thread_local std::map<std::string, WorkspaceBox> boxes = load_workspace(default_workspace_path());
  auto it = boxes.find(object);
  if (it == boxes.end()) throw std::invalid_argument("object '" + object + "' has no workspace in " + default_workspace_path());
  return make_task(ws, it->second, object, mass, seed, grasp_pair, episode);
}

}  // namespace davil
