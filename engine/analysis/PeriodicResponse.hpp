#pragma once
/// \file PeriodicResponse.hpp
/// Periodic steady response (shooting) or equilibrium of an OdeSystem.

#include <Eigen/Dense>
#include <vector>

#include "engine/core/CvodeIntegrator.hpp"
#include "engine/core/OdeSystem.hpp"
#include "engine/core/Summary.hpp"

namespace rotorsweep {

struct PeriodicOptions {
  IntegratorOptions integ;    ///< integration of the orbit and of the variational equations
  int transient_periods = 2;  ///< periods integrated from the guess before Newton
  /// Convergence: max_i |G_i| / scale_i <= tolerance, with G the periodicity defect
  /// x(T) - x(0) (or f(x) for an equilibrium), scale_i = states()[i].scale.
  double tolerance = 1e-9;
  int max_iterations = 25;  ///< Newton iterations
  double fd_eps = 1e-5;     ///< finite-difference step, times state scales (see FloquetOptions)
  int threads = 1;          ///< OpenMP threads of the monodromy columns (result independent)
};

struct PeriodicSolution {
  Eigen::VectorXd x0;  ///< state at psi = 0 on the periodic orbit (or the equilibrium)
  bool converged = false;
  double defect = 0.0;  ///< max_i |G_i| / scale_i at x0 (dimensionless)
  Summary summary;      ///< iterations = Newton iterations; residual_norm = max |G_i|
};

/// Periodic orbit through psi = 0 of a system with period T = sys.period() > 0: integrates
/// `transient_periods` periods from the guess, then Newton shooting on G(x0) = Phi_T(x0) - x0
/// with the Jacobian M - I, M the monodromy from the variational equations
/// (compute_monodromy, on opt.threads threads). The LU factors of M - I (full pivoting) are
/// reused while the defect falls at least 4x per iteration (chord / modified Newton) and
/// refreshed otherwise; a step that does not decrease the defect is halved up to 8 times, and
/// if even a freshly computed M gives no decrease the solve stops with termination
/// "diverged". Termination "ok" when converged, else "max_iterations" or "diverged".
///
/// With sys.period() == 0 (constant coefficients) solves the equilibrium f(0, x) = 0 instead
/// (KinsolSolver: full Newton with line search, central-difference Jacobian with steps
/// fd_eps * scale, unknowns and residuals scaled by the state scales).
///
/// Throws PhysicsError when an integration fails outside a line-search trial.
PeriodicSolution solve_periodic(OdeSystem& sys, const Eigen::VectorXd& guess,
                                const PeriodicOptions& opt = {});

/// States at psi_k = T k / n_points, k = 0..n_points-1, along the orbit from x0 at psi = 0
/// (T = sys.period(), or 2 pi for constant coefficients): psi_k = 2 pi k / n for a rotor.
std::vector<Eigen::VectorXd> sample_periodic(OdeSystem& sys, const Eigen::VectorXd& x0,
                                             int n_points, const IntegratorOptions& integ = {});

}  // namespace rotorsweep
