// Dense convex QP behind one interface:   min 1/2 x'Hx + g'x   s.t.  A x >= b
// H symmetric positive definite (n x n), A (m x n). Two backends: DualActiveSetSolver (the
// default for the 1 kHz loop) and SlsqpSolver (NLopt SLSQP, the reference).
#pragma once
#include <Eigen/Dense>

namespace davil {

struct QpProblem {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  int n() const { return int(H.rows()); }
  int m() const { return int(A.rows()); }
  void resize(int n, int m) {
    H.setZero(n, n);
    g.setZero(n);
    A.setZero(m, n);
    b.setZero(m);
  }
};

enum class QpStatus { kSolved, kInfeasible, kMaxIterations, kError };
const char* to_string(QpStatus s);

struct QpResult {
  QpStatus status = QpStatus::kError;
  Eigen::VectorXd x;       // solution
  Eigen::VectorXd lambda;  // multipliers of A x >= b (>= 0; 0 for inactive rows)
  double objective = 0;
  int iterations = 0;
};

class QpSolver {
 public:
  virtual ~QpSolver() = default;
  virtual const char* name() const = 0;
  virtual QpStatus solve(const QpProblem& p, QpResult* r) = 0;
};

// Largest violation of the KKT conditions at r (stationarity, primal and dual feasibility,
// complementary slackness), each scaled to be dimensionless-ish; used by tests and checks.
struct KktError {
  double stationarity = 0, primal = 0, dual = 0, complementarity = 0;
  double max() const;
};
KktError kkt_error(const QpProblem& p, const QpResult& r);

}  // namespace davil
