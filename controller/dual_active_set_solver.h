// DualActiveSetSolver: the Goldfarb-Idnani dual active-set method for dense strictly convex QPs
// (Goldfarb & Idnani 1983), the family whole-body controllers run at 1 kHz. It starts from the
// unconstrained minimum and adds the most violated constraint at a time, keeping the factors
// J = L^-T Q and R (Q'L^-1 N = [R; 0] for the active normals N) up to date with Givens
// rotations, so each step costs O(n^2). Rows are normalised internally for conditioning.
// Tolerances are relative (rows normalised, violations against max(|x|, |b_i|)), so the method
// does not depend on the problem's scale; active rows that drift off equality when H is
// ill-conditioned are refined with the solver's own factors (and the search resumed if that
// uncovers a violated row), and the final check covers every row. Buffers are kept between calls: no allocation once sizes are stable.
#pragma once
#include <vector>

#include "controller/qp_solver.h"

namespace davil {

class DualActiveSetSolver : public QpSolver {
 public:
  const char* name() const override { return "dual active set (Goldfarb-Idnani)"; }
  QpStatus solve(const QpProblem& p, QpResult* r) override;

 private:
  static constexpr double kFinalTol = 1e-10;  // relative row violation accepted at the end
  static constexpr int kMaxRefinements = 20;  // per solve

  bool add_constraint(int n);
  void drop_constraint(int n, int position);
  bool refine();
  double row_scale(int i, const Eigen::VectorXd& x) const;

  QpResult* x_ref_ = nullptr;  // the solve in progress (refine() corrects its x)
  int refinements_ = 0;

  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::MatrixXd J_, R_, An_;
  Eigen::VectorXd bn_, scale_, d_, z_, rr_, u_, slack_, hx_;
  std::vector<int> active_;
  std::vector<char> is_active_;
  int iq_ = 0;
};

}  // namespace davil
