// Braking bound: the largest acceleration a joint may take this tick and still stop within its
// position and velocity limits, given how fast its acceleration can change (jerk: the driver lets
// the torque change by 1 Nm a tick) and how hard it can brake (deceleration: its torque limit).
// The paper's rows look one tick (velocity) or one fixed horizon (position) ahead, as if the arm
// could stop at once; a plan faster than the arms can follow then drives them past their limits.
//
// The stop considered: hold acceleration a for this tick, then ramp it down at the jerk to -decel
// and hold that until the joint is at rest. a is allowed when, along that stop, q stays <= q_max
// and qd <= qd_max. Both grow with a, so the bound is found by bisection. The set is invariant: a
// joint within its bound this tick is within it the next by lowering its acceleration by
// jerk * dt, the stop's own next step (tested in closed loop on a joint model). The lower bound is
// the mirror image.
#pragma once

namespace davil {

struct BrakingCapacity {
  double jerk = 0;   // rad/s^3 the acceleration can surely change by
  double decel = 0;  // rad/s^2 the joint can surely brake at
};

// Upper acceleration bound toward q_max (rad/s^2); qd_max > 0, capacity > 0, dt > 0. Returns
// -kBrakingSearch when no acceleration is safe (the joint cannot stop in time any more).
// lead (s, at least dt) is how long the velocity part holds a before the stop: dt closes the room
// to qd_max in one tick, so a noisy qd moves the bound by noise / dt a tick; a longer lead closes
// it over lead (the bound moves by noise / lead) and its slope along the stop stays below the jerk.
double braking_upper_bound(double q, double qd, double q_max, double qd_max, const BrakingCapacity& c, double dt,
                           double lead = 0);
// Lower acceleration bound toward q_min: the mirror image of the upper one.
double braking_lower_bound(double q, double qd, double q_min, double qd_max, const BrakingCapacity& c, double dt,
                           double lead = 0);

constexpr double kBrakingSearch = 1e4;  // rad/s^2: the bisection's range is +-this

}  // namespace davil
