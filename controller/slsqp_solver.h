// SlsqpSolver: NLopt's SLSQP on the same QP, the reference backend. Slow (0.2-1.4 ms a solve
// here) and it can report success with constraints violated (nlopt #552, #350), so its answer
// is checked against the constraints before it is called solved.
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
