// Dispatch of the periodic solvers and the orbit Jacobians (PeriodicSolver.hpp).
#include "engine/analysis/PeriodicSolver.hpp"

#include <stdexcept>

#include "engine/core/BoundSystem.hpp"
#include "engine/core/FiniteDifference.hpp"
#include "engine/core/SpecError.hpp"

namespace rotorsweep {

PeriodicOrbit solve_periodic_orbit(ParametricSystem& sys, const Eigen::VectorXd& x_guess,
                                   const Eigen::VectorXd& p_guess,
                                   const PeriodicSolverOptions& options) {
  if (sys.size() < 1) throw std::invalid_argument("periodic solver: the system has no states");
  if (x_guess.size() != sys.size())
    throw std::invalid_argument("periodic solver: x_guess has the wrong size");
  if (p_guess.size() != sys.num_parameters())
    throw std::invalid_argument("periodic solver: p_guess has the wrong size");
  if (options.period < 0.0) throw std::invalid_argument("periodic solver: negative period");
  if (options.period == 0.0) return solve_equilibrium(sys, x_guess, p_guess, options);
  if (options.method == PeriodicMethod::kShooting)
    return solve_shooting(sys, x_guess, p_guess, options);
  return solve_harmonic_balance(sys, x_guess, p_guess, options);
}

std::vector<Eigen::MatrixXd> orbit_jacobians(ParametricSystem& sys, const Eigen::VectorXd& p,
                                             const std::vector<Eigen::VectorXd>& fine,
                                             double fd_eps, double period) {
  const int M = static_cast<int>(fine.size());
  const int n = sys.size();
  std::vector<Eigen::MatrixXd> A(M, Eigen::MatrixXd(n, n));
  BoundSystem bound(sys, p, period);
  FiniteDifference::Workspace ws;
  ws.resize(n);
  for (int j = 0; j < M; ++j) {
    const double psi = period * j / M;
    if (sys.jacobian(psi, fine[j], p, fd_eps, A[j])) continue;
    if (FiniteDifference::jacobian(bound, psi, fine[j], fd_eps, A[j], ws) != 0)
      throw PhysicsError("the right-hand side failed at a point of the orbit");
  }
  return A;
}

}  // namespace rotorsweep
