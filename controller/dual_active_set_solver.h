// DualActiveSetSolver: the Goldfarb-Idnani dual active-set method for dense strictly convex QPs
// (Goldfarb & Idnani 1983), the family whole-body controllers run at 1 kHz. It starts from the
// unconstrained minimum and adds the most violated constraint at a time, keeping the factors
// J = L^-T Q and R (Q'L^-1 N = [R; 0] for the active normals N) up to date with Givens
// rotations, so each step costs O(n^2). Rows are normalised internally for conditioning.
// Buffers are kept between calls: no allocation once sizes are stable.
#pragma once
#include <vector>

#include "controller/qp_solver.h"

namespace davil {

class DualActiveSetSolver : public QpSolver {
 public:
  const char* name() const override { return "dual active set (Goldfarb-Idnani)"; }
  QpStatus solve(const QpProblem& p, QpResult* r) override;

 private:
  bool add_constraint(int n);
  void drop_constraint(int n, int position);

  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::MatrixXd J_, R_, An_;
  Eigen::VectorXd bn_, scale_, d_, z_, rr_, u_, slack_;
  std::vector<int> active_;
  std::vector<char> is_active_;
  int iq_ = 0;
};

}  // namespace davil
