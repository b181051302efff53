#include "controller/braking_bound.h"

#include <algorithm>
#include <cmath>

namespace davil {

namespace {

// From velocity v with acceleration a, the stop (a ramped to -b at jerk j, then -b held until
// rest): the furthest the joint gets (>= 0).
double stop_distance(double v, double a, double j, double b) {
  a = std::max(a, -b);
  const double ramp = (a + b) / j;
  const auto x = [&](double t) { return v * t + 0.5 * a * t * t - j * t * t * t / 6.0; };
  double distance = 0;
  // During the ramp v(t) = v + a t - j t^2 / 2; it passes from + to - at the larger root.
  const double disc = a * a + 2.0 * j * v;
  if (disc >= 0) {
    const double t = (a + std::sqrt(disc)) / j;
    if (t >= 0 && t <= ramp) distance = std::max(distance, x(t));
  }
  const double v_end = v + a * ramp - 0.5 * j * ramp * ramp;
  if (v_end > 0) distance = std::max(distance, x(ramp) + v_end * v_end / (2.0 * b));
  return distance;
}

}  // namespace

double braking_upper_bound(double q, double qd, double q_max, double qd_max, const BrakingCapacity& c, double dt,
                           double lead) {
  // The velocity part in closed form: the stop's peak velocity qd + a T + a^2 / 2j (a > 0) or
  // qd + a T (a <= 0) reaches qd_max at a_v, where T = max(dt, lead) is how long a is held.
  const double j = c.jerk, room = qd_max - qd, T = std::max(dt, lead);
  const double a_v = room > 0 ? j * (-T + std::sqrt(T * T + 2.0 * room / j)) : room / T;
  const auto within_q = [&](double a) {
    return q + qd * dt + 0.5 * a * dt * dt + stop_distance(qd + a * dt, a, j, c.decel) <= q_max;
  };
  // The position part only where it binds (far from q_max it never does): by bisection below a_v.
  double hi = std::min(a_v, kBrakingSearch);
  if (within_q(hi)) return hi;
  double lo = -kBrakingSearch;
  if (!within_q(lo)) return lo;
  for (int i = 0; i < 50; ++i) {  // 2e4 * 2^-50: far below a tick's rounding
    const double mid = 0.5 * (lo + hi);
    (within_q(mid) ? lo : hi) = mid;
  }
  return lo;
}

double braking_lower_bound(double q, double qd, double q_min, double qd_max, const BrakingCapacity& c, double dt,
                           double lead) {
  return -braking_upper_bound(-q, -qd, -q_min, qd_max, c, dt, lead);
}

}  // namespace davil
