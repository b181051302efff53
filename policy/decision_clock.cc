#include "policy/decision_clock.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace davil {

DecisionClock DecisionClock::at_rate(double hz) {
  if (!(hz > 0 && hz <= 1000)) throw std::invalid_argument("rate must be in (0, 1000] Hz");
  return {std::max<int64_t>(1, std::llround(1000.0 / hz))};
}

}  // namespace davil
