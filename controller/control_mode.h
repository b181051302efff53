// ControlMode: what the controller process runs. The three laws of the paper's comparison share
// the plan, the posture task and the metrics (TaskController); hold is gravity compensation at
// the current posture with no plan (tools/launch/hold.sh's drift check).
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>

namespace davil {

enum class ControlMode { kQp, kIc, kIcOsc, kHold };

// "qp", "ic", "ic-osc" or "hold"; throws std::invalid_argument naming the valid modes.
inline ControlMode parse_control_mode(const std::string& name) {
  if (name == "qp") return ControlMode::kQp;
  if (name == "ic") return ControlMode::kIc;
  if (name == "ic-osc") return ControlMode::kIcOsc;
  if (name == "hold") return ControlMode::kHold;
  throw std::invalid_argument("unknown controller mode '" + name + "': valid modes are qp, ic, ic-osc, hold");
}

// The law's name for TaskControllerConfig::law ("hold" for the hold, which has no law).
inline const char* mode_name(ControlMode m) {
  switch (m) {
    case ControlMode::kQp: return "qp";
    case ControlMode::kIc: return "ic";
    case ControlMode::kIcOsc: return "ic-osc";
    case ControlMode::kHold: return "hold";
  }
  return "?";
}

// controller_status_t.controller (lcmtypes/controller_status_t.lcm): 0 QP variable
// impedance, 1 conventional IC, 2 gravity hold, 3 ic-osc.
inline int8_t status_code(ControlMode m) {
  switch (m) {
    case ControlMode::kQp: return 0;
    case ControlMode::kIc: return 1;
    case ControlMode::kHold: return 2;
    case ControlMode::kIcOsc: return 3;
  }
  return -1;
}

}  // namespace davil
