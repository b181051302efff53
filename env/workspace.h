// Workspace: where an object's goal can be. A goal pose of the object is reachable with a grasp
// pair when both hands can hold the object there: each hand's grasp pose has an inverse
// kinematics solution within the joint limits less a margin and away from a singularity, no arm
// or hand touches the table, the object, the other arm or its own arm (MuJoCo's own collision
// geometry; finger pads may touch the object), and the object is not below its resting height.
// The region is measured once per object (`measure`) as the bounding box of reachable poses in (x, y, rise z above rest, yaw
// about the start orientation) and kept in models/workspace.txt; goals are then drawn by
// rejection sampling inside the box, keeping only goals whose whole path (start -> waypoint ->
// goal, the waypoint height drawn from the same box's z range) stays reachable.
#pragma once
#include <array>
#include <map>
#include <memory>
#include <random>
#include <string>

#include "controller/control_law.h"
#include "sim_server/scene.h"
#include "trajectory/plan.h"

namespace davil {

// Yaw of `pose` about the vertical relative to `start`, rad in (-pi, pi].
double yaw_about(const Pose& start, const Pose& pose);

struct WorkspaceBox {
  std::array<double, 2> x{}, y{}, z{}, yaw{};  // m, m, m of rise above the resting height, rad
  bool contains(const Pose& start, const Pose& pose, double tol = 1e-9) const;
};

// models/workspace.txt: "object x0 x1 y0 y1 z0 z1 yaw0_deg yaw1_deg" per line, '#' comments.
// Throws std::runtime_error naming the file and line for a missing file or a malformed line.
std::map<std::string, WorkspaceBox> load_workspace(const std::string& path);
void save_workspace(const std::string& path, const std::map<std::string, WorkspaceBox>& boxes,
                    const std::string& header);
std::string default_workspace_path();  // <models dir>/workspace.txt

struct Reach {
  bool ok = false;
  std::string why;            // what failed, when not ok
  Vector14d q = Vector14d::Zero();  // both arms' joint solution
};

struct GoalDraw {
  Pose goal;
  double waypoint_z = 0;  // absolute height of the waypoint
  int tries = 0;          // candidates drawn until one was accepted
  // Why the tries - 1 rejected candidates failed: "goal: ...", "pick path: ..." or "place path:
  // ..." and the first check that failed (Reach::why), with how many failed so.
  std::map<std::string, int> rejected;
};

class Workspace {
 public:
  static constexpr double kJointMargin = 0.05;      // rad kept from every joint limit
  static constexpr double kMinWaypointRise = 0.05;  // m: the pick stage lifts the object
  // Smallest singular value of each arm's Jacobian kept along the path. Near a stretched arm a
  // centimetre of reach takes a large joint motion: the stool on landscape goal 104 (0.022 on its
  // path) dropped at 6400 N/m with 80 Nm/rad, that on 102 (0.007) from 25600 N/m up. 0.03 rejects
  // 2-18 % of the goals that passed before (docs/controller.md, "Goals the arms can carry").
  static constexpr double kSingularMargin = 0.03;
  // IK steps: measuring the region is thorough; accepting a sampled goal is quick (a pose that
  // converges slowly is rejected there, so goals cover the fast-converging part of the region).
  static constexpr int kMeasureIkSteps = 200, kSampleIkSteps = 60;

  explicit Workspace(const std::string& models_dir = default_models_dir());
  ~Workspace();
  // The object's start (resting) pose, as every episode starts.
  Pose start(const std::string& object);
  // Can both hands hold `object` at `pose` with grasp pair `pair`? IK starts from `seed`
  // (default: the grasp posture at the start pose).
  Reach reachable(const std::string& object, int pair, const Pose& pose, const Vector14d* seed = nullptr,
                  int ik_steps = kSampleIkSteps);
  // Every pose along the plan's path (pick and place segments, a few points each) reachable.
  Reach path_reachable(const std::string& object, int pair, const Pose& goal, double waypoint_z);
  // Bounding box of the poses reachable with any grasp pair among `samples` candidates drawn
  // uniformly from a generous search box. `hits` receives the reachable candidates.
  WorkspaceBox measure(const std::string& object, int samples, uint64_t seed, std::vector<Pose>* hits = nullptr);
  // A goal and waypoint height for `seed`: uniform in the box, path reachable. Throws
  // std::runtime_error after 20000 rejected candidates.
  GoalDraw sample(const std::string& object, int pair, const WorkspaceBox& box, uint64_t seed);
  const GraspTable& grasps() const { return grasps_; }

 private:
  struct ObjectScene;
  ObjectScene& scene(const std::string& object);
  // DLS from a nearby seed converges in ~10-20 steps; the start grasp from the ready posture needs more.
  bool ik(int arm, const Pose& target, Vector7d* q, int max_steps) const;
  std::string collision(ObjectScene& os, const Pose& pose, const Vector14d& q) const;

  std::string models_dir_;
  GraspTable grasps_;
  DualArmModel model_;
  std::map<std::string, std::unique_ptr<ObjectScene>> scenes_;
};

// The task of an episode: the object at its start pose, the goal and waypoint height drawn from
// the object's measured workspace for `seed`.
Task make_task(Workspace& ws, const WorkspaceBox& box, const std::string& object, double mass, int64_t seed,
               int grasp_pair = 0, int64_t episode = 0);
// The same with this thread's Workspace and the default workspace file (tools and tests).
Task make_task(const std::string& object, double mass, int64_t seed, int grasp_pair = 0, int64_t episode = 0);

}  // namespace davil
