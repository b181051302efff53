// Quintic time scaling s(t) from 0 to 1 over [0, T] with zero velocity and acceleration at both
// ends: s = 10 u^3 - 15 u^4 + 6 u^5, u = t / T. A quintic polynomial per axis between two
// points with zero boundary velocity and acceleration is exactly p_a + (p_b - p_a) s(t).
#pragma once

namespace davil {

struct Scaling {
  double s = 0, ds = 0, dds = 0;  // value, d/dt, d2/dt2
};

// Clamped outside [0, T]: before the start s = 0, after the end s = 1, derivatives zero.
Scaling quintic(double t, double T);

}  // namespace davil
