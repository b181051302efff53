// A stiffness and its one range check: K per arm is six numbers, kx ky kz in N/m and k_phi
// k_theta k_psi in Nm/rad, whoever sets it (a --k flag, a STIFFNESS message, a policy, OIC).
#pragma once
#include <array>
#include <optional>
#include <string>

#include "robot/types.h"

namespace davil {

using StiffnessPair = std::array<Vector6d, 2>;  // per arm, left first

// The stiffness used when nothing else is said (controller config default, fixed-K demo).
Vector6d default_stiffness();
// The largest stiffness any source may ask for (N/m and Nm/rad alike): the top of the policy's
// extended translational bins (stiffness_bins.h), and a sanity bound on anything else.
constexpr double kMaxStiffness = 1e5;
// The one range check of a stiffness, wherever it enters (a --k flag, a STIFFNESS message, the
// in-process sources): why k is not six finite numbers in [0, kMaxStiffness] ("axis 2 is nan,
// outside [0, 100000]"), or nothing when it is.
std::optional<std::string> stiffness_fault(const Vector6d& k);
// "kx,ky,kz,kphi,ktheta,kpsi" -> K; throws std::invalid_argument naming the text unless it is
// six numbers that pass stiffness_fault.
Vector6d parse_stiffness(const std::string& text);

}  // namespace davil
