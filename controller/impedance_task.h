// ImpedanceTask: the paper's impedance model for one arm. With the tool-point error
// e = [p_r - p; log(q_r q^-1)] and ed = xd_r - J qd, the wrench f = D ed + K e with the
// critically damped D = sqrt(Lambda) sqrt(K) + sqrt(K) sqrt(Lambda), Lambda = (J M^-1 J')^-1.
// The QP's impedance task asks for the task acceleration Lambda^-1 f (e_imp = J qdd + Jd qd -
// Lambda^-1 f); the classical controller applies J' f directly.
#pragma once
#include "controller/control_law.h"

namespace davil {

struct ImpedanceTerms {
  Vector6d e = Vector6d::Zero(), ed = Vector6d::Zero();  // pose and twist error
  Matrix6d Lambda_inv = Matrix6d::Zero();                // J M^-1 J'
  Matrix6d Lambda = Matrix6d::Zero();
  Matrix6d sqrt_Lambda = Matrix6d::Zero();
  Matrix6d D = Matrix6d::Zero();
  Vector6d f = Vector6d::Zero();                         // D ed + K e
  Eigen::Matrix<double, 7, 7> M_inv;
};

void impedance_terms(const ArmDynamics& dyn, const Vector7d& qd, const Motion& ref, const Vector6d& K,
                     ImpedanceTerms* out);

}  // namespace davil
