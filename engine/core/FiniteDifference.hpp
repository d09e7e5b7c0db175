#pragma once
/// \file FiniteDifference.hpp
/// Scale-aware central finite differences of an OdeSystem's right-hand side.

#include <Eigen/Dense>

#include "engine/core/OdeSystem.hpp"

namespace rotorsweep::FiniteDifference {

/// Preallocated scratch of the allocation-free overloads (one per thread).
struct Workspace {
  Eigen::VectorXd xp, xm, fp, fm;
  /// Sizes every vector to n states (no allocation when already sized).
  void resize(int n);
};

/// Jacobian A = df/dx (1/rad, per state unit) at (psi, x) by central differences: column i uses
/// the step h_i = eps * states()[i].scale, divided by the step actually represented in floating
/// point, (x_i + h_i) - (x_i - h_i). Costs 2 n rhs evaluations. Throws PhysicsError when the rhs
/// fails (non-zero return).
Eigen::MatrixXd jacobian(OdeSystem& sys, double psi, const Eigen::VectorXd& x, double eps = 1e-6);

/// Directional derivative A v = (f(x + h v) - f(x - h v)) / (2 h) with
/// h = eps / max_i(|v_i| / scale_i), so the perturbation h v is at most eps * scale_i in every
/// state: exact for linear f up to roundoff. Zero for v = 0 (no rhs call); otherwise 2 rhs
/// evaluations. Throws PhysicsError when the rhs fails.
Eigen::VectorXd directional_derivative(OdeSystem& sys, double psi, const Eigen::VectorXd& x,
                                       const Eigen::VectorXd& v, double eps = 1e-6);

/// The step h of directional_derivative (0 when v = 0). `v` must have sys.size() entries.
double directional_step(const OdeSystem& sys, const Eigen::VectorXd& v, double eps);

/// Allocation-free, non-throwing forms for use inside solver callbacks: the result goes to `J`
/// (must be n x n) or `out` (must have n entries); returns 0 or the first non-zero rhs code.
int jacobian(OdeSystem& sys, double psi, const Eigen::VectorXd& x, double eps, Eigen::MatrixXd& J,
             Workspace& ws);
int directional_derivative(OdeSystem& sys, double psi, const Eigen::VectorXd& x,
                           const Eigen::VectorXd& v, double eps, Eigen::VectorXd& out,
                           Workspace& ws);

}  // namespace rotorsweep::FiniteDifference
