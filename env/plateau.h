// The stop rule "converged": validation tracking (lower is better) has not improved by more
// than `fraction`. With v_1..v_n the validation scores so far (n >= min_points):
//  - window 0 (the v4 runs'): the best of the last ceil(n/4) is compared with the best before
//    them; plateaued when best_last > (1 - fraction) * best_before. One lucky score ends it;
//  - window W > 0: the mean of the last W scores against the best mean of any W in a row
//    before them (non-overlapping with the last); plateaued when mean_last > (1 - fraction) *
//    best_mean_before. Means of W paired scores see a 2 % change through noise that single
//    scores cannot (docs/learning.md, "Pilots").
// The same rule for every variant (Ours, Ours w/o EMA, RL+IC), up to the run's --steps cap.
#pragma once
#include <vector>

namespace davil {

struct PlateauRule {
  double fraction = 0.02;
  // At eval_every 10: 160 updates, ~187k decisions, before the rule may stop a run. 8 stopped the
  // chair at 93k decisions with its validation and mean K still moving (docs/learning.md ("Trained policies")).
  int min_points = 16;
  int window = 0;
};

bool plateaued(const std::vector<double>& validation, const PlateauRule& rule);

// Which network a run exports: the newest whose validation is within `fraction` of the best
// (score <= (1 + fraction) * best), the tolerance by which the stop rule calls two scores the
// same. The last network can be far worse than the best where a single dropped validation goal
// moves the mean (the real condition); among equals the most trained is taken. Returns the
// index into `validation` (NaNs skipped), or -1 when it holds no finite score.
int exported_index(const std::vector<double>& validation, double fraction);

}  // namespace davil
