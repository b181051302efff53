#include "trajectory/quintic.h"

namespace davil {

Scaling quintic(double t, double T) {
  Scaling r;
  if (T <= 0 || t >= T) {
    r.s = 1;
    return r;
  }
  if (t <= 0) return r;
  double u = t / T, u2 = u * u, u3 = u2 * u;
  r.s = u3 * (10 - 15 * u + 6 * u2);
  r.ds = 30 * u2 * (1 - 2 * u + u2) / T;
  r.dds = 60 * u * (1 - 3 * u + 2 * u2) / (T * T);
  return r;
}

}  // namespace davil
