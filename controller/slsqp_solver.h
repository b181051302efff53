// SlsqpSolver: NLopt's SLSQP on the same QP, the reference backend. Slow (0.2-1.4 ms a solve
// here) and it can report success with constraints violated (nlopt #552, #350), and on this
// problem's scale it stops 1e-3..1e-6 short of the optimum. So its answer is polished: starting
// from the rows SLSQP left active, a primal active-set loop solves the equality-constrained KKT
// system exactly, drops rows with negative multipliers and adds violated ones until the KKT
// conditions hold. The result is then checked against the constraints before it is called
// solved.
#pragma once
#include "controller/qp_solver.h"

namespace davil {

class SlsqpSolver : public QpSolver {
 public:
  explicit SlsqpSolver(double tolerance = 1e-12, int max_evaluations = 20000)
      : tol_(tolerance), max_eval_(max_evaluations) {}
  const char* name() const override { return "NLopt SLSQP"; }
  QpStatus solve(const QpProblem& p, QpResult* r) override;

 private:
  double tol_;
  int max_eval_;
};

}  // namespace davil
