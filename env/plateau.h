// The stop rule "converged": validation tracking (lower is better) has not improved by more
// than `fraction` over the last quarter of the run. With v_1..v_n the validation scores so far
// (n >= min_points), the best of the last ceil(n/4) is compared with the best before them; the
// run has plateaued when best_last > (1 - fraction) * best_before. The same rule for every
// variant (Ours, Ours w/o EMA, RL+IC), up to the run's --steps cap.
#pragma once
#include <vector>

namespace davil {

struct PlateauRule {
  double fraction = 0.02;
  // At eval_every 10: 160 updates, ~187k decisions, before the rule may stop a run. 8 stopped the
  // chair at 93k decisions with its validation and mean K still moving (docs/learning.md ("Trained policies")).
  int min_points = 16;
};

bool plateaued(const std::vector<double>& validation, const PlateauRule& rule);

}  // namespace davil
