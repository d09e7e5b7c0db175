#pragma once
/// \file AveragedJacobian.hpp
/// Azimuth average of the Jacobian df/dx along a periodic orbit.

#include <Eigen/Dense>

#include "engine/core/CvodeIntegrator.hpp"
#include "engine/core/OdeSystem.hpp"

namespace rotorsweep {

/// Abar = (1/T) integral over [0, T] of A(psi, x(psi)) dpsi, A = df/dx, by the `points`-point
/// periodic trapezoid rule (psi_k = k T / points): exact for A a trigonometric polynomial of
/// degree < points in psi, spectrally accurate for smooth periodic A. The orbit is integrated
/// from x0 at psi = 0 (a clone of sys, outputs at the psi_k) and each A is a central-difference
/// FiniteDifference::jacobian with fd_eps. The terms are summed in index order (deterministic).
/// `rhs_evaluations`, if given, receives the base-system rhs evaluations made.
Eigen::MatrixXd averaged_jacobian(const OdeSystem& sys, const Eigen::VectorXd& x0, double period,
                                  const IntegratorOptions& integ, double fd_eps, int points = 64,
                                  long* rhs_evaluations = nullptr);

}  // namespace rotorsweep
