// libFuzzer target: every handler of one process (FUZZ_NODE: controller, sim, trajectory,
// policy), driven through LcmNode::deliver - the node's own safe decode, its handler guard and
// its logic, with its state kept from one input to the next as on a live bus. An input is one
// byte choosing the channel, then the message bytes. Seeds are real packets of a lockstep run
// (tools/fuzz.sh --seed-from-log). A crash, an abort, a leak of an exception out of a handler
// (the guard would count it, so it aborts here) or an ASan report is a finding.
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>

#include "controller/controller_node.h"
#include "policy_server/policy_node.h"
#include "sim_server/sim_node.h"
#include "trajectory/trajectory_node.h"

namespace {

const char* const kChannels[] = {"ARM_STATE", "TORQUE_CMD", "PLAN", "STIFFNESS", "TASK_REQUEST", "HEALTH",
                                 "CONTROLLER_STATUS", "CONTROLLER_STATUS_10HZ"};
constexpr int kNumChannels = sizeof(kChannels) / sizeof(kChannels[0]);
constexpr int64_t kRunId = 0x0D0A0F0F0A0D0001;  // the seeds' run id (tools/fuzz_corpus.py)

std::unique_ptr<davil::LcmNode> make() {
  const std::string url = "memq://";
  const std::string node = FUZZ_NODE;
  if (node == "controller") {
    davil::ControllerNodeOptions o;
    o.lcm_url = url;
    o.run_id = kRunId;
    return davil::make_controller_node(o);
  }
  if (node == "sim") {
    davil::SimNodeOptions o;
    o.lcm_url = url;
    o.run_id = kRunId;
    return davil::make_sim_node(o);
  }
  if (node == "trajectory") {
    davil::TrajectoryNodeOptions o;
    o.lcm_url = url;
    o.run_id = kRunId;
    return davil::make_trajectory_node(o);
  }
  davil::PolicyNodeOptions o;
  o.lcm_url = url;
  o.run_id = kRunId;
  o.source = davil::StiffnessSourceKind::kPolicy;
  o.policy_file = std::string(DAVIL_SOURCE_DIR) + "/policies/ideal/ours_chair.bin";
  return davil::make_policy_node(o);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static std::unique_ptr<davil::LcmNode> node = make();
  if (size < 1 || size > (1 << 16)) return 0;
  const char* channel = kChannels[data[0] % kNumChannels];
  node->deliver(channel, data + 1, int(size - 1));
  // A task request is acted on at its second copy (node/task_confirmation.h): deliver its twin,
  // the same bytes one microsecond later (utime: the big-endian int64 after the fingerprint),
  // so that the handler behind the confirmation is fuzzed by every input too.
  if (std::string(channel) == "TASK_REQUEST" && size - 1 >= 16) {
    std::string twin(reinterpret_cast<const char*>(data + 1), size - 1);
    for (int i = 15; i >= 8 && ++reinterpret_cast<uint8_t&>(twin[size_t(i)]) == 0; --i) {
    }
    node->deliver(channel, twin.data(), int(twin.size()));
  }
  return 0;
}
