#include "node/arm_state_msg.h"

#include <cmath>
#include <cstdio>

namespace davil {

namespace {
// Finite and within `bound`: no joint, speed, pose or force of a Panda pair is near 1e3, so a
// larger value is a corrupt or hostile message, not a state.
bool finite(const double* v, int n, double bound = 1e3) {
  for (int k = 0; k < n; ++k)
    if (!std::isfinite(v[k]) || std::abs(v[k]) > bound) return false;
  return true;
}
}  // namespace

uint64_t state_hash(const arm_state_t& s) {
  uint64_t h = 1469598103934665603ULL;
  auto mix = [&](const double* p, size_t n) {
    const unsigned char* b = reinterpret_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n * sizeof(double); ++i) h = (h ^ b[i]) * 1099511628211ULL;
  };
  mix(s.q.data(), s.q.size());
  mix(s.qd.data(), s.qd.size());
  mix(s.object_pose, 7);
  return h;
}

bool usable(const arm_state_t& s) {
  if (s.num_joints != 14 || s.q.size() != 14 || s.qd.size() != 14) return false;
  if (!finite(s.q.data(), 14) || !finite(s.qd.data(), 14)) return false;
  return finite(s.object_pose, 7) && finite(s.tool_pose[0], 7) && finite(s.tool_pose[1], 7) &&
         finite(s.wrench[0], 6, kWrenchBound) && finite(s.wrench[1], 6, kWrenchBound) && finite(s.finger_width, 2) &&
         s.tick >= 0 && s.episode >= 0;
}

std::string unusable_why(const arm_state_t& s) {
  if (s.num_joints != 14 || s.q.size() != 14 || s.qd.size() != 14) return "not 14 joints";
  auto check = [](const char* name, const double* v, int n, double bound) -> std::string {
    for (int k = 0; k < n; ++k)
      if (!std::isfinite(v[k]) || std::abs(v[k]) > bound) {
        char b[120];
        std::snprintf(b, sizeof b, "%s[%d] = %g (not finite or beyond %g)", name, k, v[k], bound);
        return b;
      }
    return "";
  };
  for (const std::string& why :
       {check("q", s.q.data(), 14, 1e3), check("qd", s.qd.data(), 14, 1e3), check("object_pose", s.object_pose, 7, 1e3),
        check("tool_pose[0]", s.tool_pose[0], 7, 1e3), check("tool_pose[1]", s.tool_pose[1], 7, 1e3),
        check("wrench[0]", s.wrench[0], 6, kWrenchBound), check("wrench[1]", s.wrench[1], 6, kWrenchBound),
        check("finger_width", s.finger_width, 2, 1e3)})
    if (!why.empty()) return why;
  if (s.tick < 0) return "negative tick";
  if (s.episode < 0) return "negative episode";
  return "";
}

ArmStateView view_of(const arm_state_t& s) {
  ArmStateView v;
  v.tick = s.tick;
  for (int i = 0; i < 14; ++i) {
    v.q[i] = s.q[i];
    v.qd[i] = s.qd[i];
  }
  v.finger_width = {s.finger_width[0], s.finger_width[1]};
  v.object = Pose::from7(s.object_pose);
  for (int a = 0; a < 2; ++a) {
    v.tool[a] = Pose::from7(s.tool_pose[a]);
    for (int k = 0; k < 6; ++k) v.wrench[a][k] = s.wrench[a][k];
  }
  return v;
}

}  // namespace davil
