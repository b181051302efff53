// CooperativeTask: the impedance task of two hands that hold one rigid object, in the
// cooperative (absolute/relative) task space (Uchiyama & Dauchez 1988; Caccavale et al. 2008).
//
// Why: the paper's law gives each hand its own impedance toward its own reference. Through a
// rigid object the two impedances fight: a mismatch d between the references and the real grasp
// becomes a squeeze K d (1 kN at 10^5 N/m and 1 cm), and two arms of different inertia asked for
// their own accelerations Lambda_a^-1 f_a pull the object apart as K grows. So, while the hands are
// on the object (from the grasp's close phase on, QpController):
//  - the hands' errors E = [e_L; e_R] (pose and twist, world frame) split into the part a rigid
//    motion of the object explains, E_r = G' (G G')^-1 G E, and the rest, E_i = E - E_r (squeeze,
//    stretch, shear: motions the object does not allow). G = [G_L G_R] maps hand wrenches to the
//    object wrench about the hands' midpoint c, G_a = [I 0; [r_a]x I], r_a = p_a - c;
//  - the stiffness the policy chose acts on E_r only: the object wrench w = sum_a G_a (K_a E_r,a +
//    D_a Ed_r,a) (the paper's K and D per hand: a rigid error meets exactly the paper's wrench),
//    and it accelerates the object as one body, a_o = Lambda_o^-1 w with the arms' inertia
//    reflected to the object, Lambda_o = sum_a G_a Lambda_a G_a'. Each hand is asked for the
//    rigid-body acceleration G_a' a_o: both hands move the object together, at any K;
//  - who carries the load: the object wrench's slow part w_load (w low-passed over
//    load_filter_s, what holds the object's weight) is shared between the hands by the grasp's
//    pseudo-inverse G+ w_load, the split that squeezes nothing; only the rest, w - w_load,
//    accelerates the object as one body. Why: with all of w sent as one rigid-body acceleration,
//    the load the controller does not model (the object's weight) falls on the hands in
//    proportion to each arm's inertia Lambda_a, which differ, and the internal impedance must
//    then deflect to even it out; the object rotates in the fingers (measured: a 5 kg crate
//    slipped 1.24 mm/s at the default K, 0.58 with the split, 0.55 per hand; docs/controller.md);
//  - E_i meets its own impedance: K_i = min(K, k_internal_max) per axis, critically damped, its
//    wrench clipped to f_internal_max and tau_internal_max. That bounds the squeeze the controller
//    adds, whatever K is. The caps are measured (docs/controller.md, "The cooperative task"):
//    softer internal gains (1000 N/m, 50 Nm/rad) squeeze less but let the hands' relative
//    orientation go, and the laptop and the monitor then track 27-32 % worse at their best K.
// Everything is fixed-size: no allocation on the 1 kHz path.
#pragma once
#include <array>

#include "controller/impedance_task.h"

namespace davil {

struct CooperativeConfig {
  // Per axis (N/m, Nm/rad): the internal impedance's stiffness, at most the chosen K.
  Vector6d k_internal_max = (Vector6d() << 10000, 10000, 10000, 1000, 1000, 1000).finished();
  double f_internal_max = 80.0;    // N: the internal wrench's force, per hand (the bound: 100 N)
  double tau_internal_max = 20.0;  // Nm: its torque, per hand
  // s: the low-pass time constant that separates the load (shared by G+) from the motion
  // (one body). Measured on the 5 kg grasps: 0.05 s and 0.5 s slip up to 0.98 and 0.87 mm/s,
  // 0.2 s up to 0.74; 2 s lets the inertia split back in (1.54).
  double load_filter_s = 0.2;
};

struct CooperativeTerms {
  std::array<Vector6d, 2> xdd{};          // the task acceleration each hand is asked for
  std::array<Vector6d, 2> internal{};     // the internal wrench per hand (after the caps)
  Vector6d object_acceleration = Vector6d::Zero();  // a_o about the hands' midpoint
  // The filter's state, carried from tick to tick: w_load, and whether it has started (the
  // first cooperative tick starts it at w). Clear load_started when the task stops being used.
  Vector6d load = Vector6d::Zero();
  bool load_started = false;
};

// G_a: a hand's wrench [f; tau] at p_a to the object wrench about c, r_a = p_a - c: [I 0; [r_a]x I].
Matrix6d grasp_block(const Eigen::Vector3d& r);

// From both hands' impedance terms (e, ed, Lambda, sqrt(Lambda): impedance_terms), their tool
// positions and stiffness, one tick dt (s) after the last call on the same *out.
void cooperative_accelerations(const std::array<Eigen::Vector3d, 2>& p, const std::array<ImpedanceTerms, 2>& terms,
                               const std::array<Vector6d, 2>& K, const CooperativeConfig& config, double dt,
                               CooperativeTerms* out);

}  // namespace davil
