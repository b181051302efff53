#include "fuzz/fuzz_traffic.h"

#include <davil/arm_state_t.hpp>
#include <davil/controller_status_t.hpp>
#include <davil/health_t.hpp>
#include <davil/plan_t.hpp>
#include <davil/stiffness_t.hpp>
#include <davil/task_request_t.hpp>
#include <davil/torque_command_t.hpp>

#include <cmath>
#include <limits>

#include "node/bus.h"

namespace davil {

namespace {
template <class M>
std::vector<uint8_t> encode(const M& m) {
  std::vector<uint8_t> b(size_t(m.getEncodedSize()));
  m.encode(b.data(), 0, int(b.size()));
  return b;
}
const char* kChannels[] = {channel::kArmState, channel::kTorqueCmd, channel::kPlan, channel::kStiffness,
                           channel::kControllerStatus, channel::kTaskRequest, channel::kHealth};
}  // namespace

double FuzzTraffic::bad_value() {
  switch (rng_() % 6) {
    case 0: return std::numeric_limits<double>::quiet_NaN();
    case 1: return std::numeric_limits<double>::infinity();
    case 2: return -std::numeric_limits<double>::infinity();
    case 3: return 1e300;
    case 4: return -1e300;
  }
  return -1.0;
}

int64_t FuzzTraffic::foreign_run() {
  if (rng_() % 4 == 0) return 0;
  int64_t r = int64_t(rng_());
  return r == run_id_ ? r + 1 : r;
}

FuzzMessage FuzzTraffic::next() {
  FuzzMessage f;
  f.channel = kChannels[rng_() % 7];
  const int kind = int(rng_() % 5);
  // Our run id only on messages that are invalid anyway (kind 2: bad values); foreign otherwise.
  // (Never on CONTROLLER_STATUS or HEALTH: a well-formed one of our run would be a second
  // controller or a forged health report, which no receiver can tell from the real one.)
  const bool may_be_ours = f.channel != channel::kControllerStatus && f.channel != channel::kHealth;
  const int64_t run = kind == 2 && may_be_ours && run_id_ != 0 && rng_() % 2 ? run_id_ : foreign_run();
  auto fill = [&](double* v, int n) {
    for (int i = 0; i < n; ++i) v[i] = kind == 2 ? bad_value() : std::uniform_real_distribution<double>(-2, 2)(rng_);
  };
  std::vector<uint8_t> b;
  const std::string& c = f.channel;
  const int joints = kind == 3 ? int(rng_() % 40) : 14;  // wrong sizes
  if (c == channel::kArmState) {
    arm_state_t m{};
    m.run_id = run;
    m.tick = kind == 4 ? int64_t(rng_() % 2000000) - 1000000 : int64_t(rng_() % 10000);  // far ticks
    m.episode = int64_t(rng_() % 3);
    m.num_joints = joints;
    m.q.resize(size_t(joints));
    m.qd.resize(size_t(joints));
    m.tau.resize(size_t(joints));
    fill(m.q.data(), joints);
    fill(m.qd.data(), joints);
    fill(m.object_pose, 7);
    fill(m.tool_pose[0], 7);
    b = encode(m);
    // Our run id with bad values: make sure the state is unusable however the values fell.
    if (run == run_id_) {
      arm_state_t n = m;
      n.q.assign(n.q.size(), std::numeric_limits<double>::quiet_NaN());
      b = encode(n);
    }
  } else if (c == channel::kTorqueCmd) {
    torque_command_t m{};
    m.run_id = run;
    m.state_tick = kind == 4 ? int64_t(rng_()) : int64_t(rng_() % 10000);
    m.num_joints = joints;
    m.tau.resize(size_t(joints));
    fill(m.tau.data(), joints);
    fill(m.finger_width, 2);
    if (run == run_id_) m.tau.assign(m.tau.size(), std::numeric_limits<double>::quiet_NaN());
    b = encode(m);
  } else if (c == channel::kStiffness) {
    stiffness_t m{};
    m.run_id = run;
    m.episode = int64_t(rng_() % 3);
    m.state_tick = int64_t(rng_() % 10000);
    fill(m.k[0], 6);
    fill(m.k[1], 6);
    if (run == run_id_) m.k[0][0] = std::numeric_limits<double>::quiet_NaN();
    b = encode(m);
  } else if (c == channel::kPlan) {
    plan_t m{};
    m.run_id = run;
    m.episode = int64_t(rng_() % 5) + 2;
    m.object = "chair";
    m.num_stages = kind == 3 ? int32_t(rng_() % 20) : 1;
    m.stages.resize(size_t(m.num_stages));
    for (auto& s : m.stages) {
      s.t_start = bad_value();
      s.t_end = bad_value();
    }
    fill(m.grasp_left, 7);
    if (run == run_id_) m.grasp_left[0] = std::numeric_limits<double>::quiet_NaN();
    b = encode(m);
  } else if (c == channel::kTaskRequest) {
    task_request_t m{};
    m.run_id = run;
    m.episode = int64_t(rng_() % 100) + 2;
    m.object = rng_() % 2 ? "chair" : std::string(size_t(rng_() % 300), 'x');
    m.mass = kind == 2 ? bad_value() : 1.0;
    fill(m.start_pose, 7);
    if (run == run_id_) m.mass = std::numeric_limits<double>::quiet_NaN();
    b = encode(m);
  } else if (c == channel::kControllerStatus) {
    controller_status_t m{};
    m.run_id = run;
    m.episode = 1;
    m.stage = int8_t(rng_());
    m.tracking_error = bad_value();
    b = encode(m);
  } else {
    health_t m{};
    m.run_id = run;
    m.process = std::string(size_t(rng_() % 64), 'p');
    m.status = int8_t(rng_());
    m.message = "fuzz";
    b = encode(m);
  }
  if (kind == 0) {  // random bytes
    b.resize(size_t(rng_() % 2000));
    for (auto& x : b) x = uint8_t(rng_());
    f.kind = "random bytes";
  } else if (kind == 1) {  // truncated
    b.resize(b.empty() ? 0 : size_t(rng_() % b.size()));
    f.kind = "truncated";
  } else {
    f.kind = kind == 2 ? "bad values" : kind == 3 ? "wrong sizes" : "far ticks";
  }
  f.bytes = std::move(b);
  return f;
}

}  // namespace davil
