// Equilibrium with parameters (period 0, PeriodicSolver.hpp).
#include <chrono>
#include <stdexcept>

#include "engine/analysis/PeriodicSolver.hpp"
#include "engine/core/KinsolSolver.hpp"

namespace rotorsweep {

PeriodicOrbit solve_equilibrium(ParametricSystem& sys, const Eigen::VectorXd& x_guess,
                                const Eigen::VectorXd& p_guess, const PeriodicSolverOptions& opt) {
  const auto t_start = std::chrono::steady_clock::now();
  const long rhs_start = sys.rhs_count();
  const int n = sys.size(), m = sys.num_parameters(), k = sys.num_outputs(), N = n + m;
  KinsolOptions ko;
  ko.ftol = opt.tolerance;
  ko.max_iterations = opt.max_iterations;
  ko.fd_eps = opt.fd_eps;
  // A smooth algebraic problem: forward differences and modified Newton (the Jacobian kept
  // for up to 10 iterations) converge in as many iterations as central differences and full
  // Newton, at less than half the right-hand sides.
  ko.central_differences = false;
  ko.max_setup_calls = 10;
  ko.uscale.resize(N);
  ko.fscale.resize(N);
  for (int i = 0; i < n; ++i) ko.uscale(i) = ko.fscale(i) = sys.states()[i].scale;
  for (int l = 0; l < m; ++l) {
    ko.uscale(n + l) = sys.parameter_scale(l);
    ko.fscale(n + l) = 1.0;
  }
  bool budget = false;
  Eigen::VectorXd x(n), p(m), f(n), y(k);
  KinsolSolver solver(
      N,
      [&](const Eigen::VectorXd& u, Eigen::VectorXd& F) {
        if (opt.budget.exceeded(sys.rhs_count() - rhs_start)) {
          budget = true;
          return -1;
        }
        x = u.head(n);
        p = u.tail(m);
        const int flag = sys.rhs(0.0, x, p, f, k > 0 ? &y : nullptr);
        if (flag != 0) return flag;
        F.head(n) = f;
        if (m > 0) sys.constraints(y, p, F.tail(m));
        return 0;
      },
      ko);
  PeriodicOrbit sol;
  sol.method = "equilibrium";
  Eigen::VectorXd u(N);
  u << x_guess, p_guess;
  sol.summary = solver.solve(u);
  sol.x0 = u.head(n);
  sol.p = u.tail(m);
  // The outputs at the returned point (one more right-hand side).
  Eigen::VectorXd fx(n);
  sol.ybar = Eigen::VectorXd::Zero(k);
  if (sys.rhs(0.0, sol.x0, sol.p, fx, k > 0 ? &sol.ybar : nullptr) != 0) fx.setConstant(NAN);
  sol.periodicity_defect = n > 0 ? (fx.array().abs() / ko.uscale.head(n).array()).maxCoeff() : 0.0;
  const Eigen::VectorXd& F = solver.residual();
  sol.summary.residual_norm = (F.array().abs() / ko.fscale.array()).maxCoeff();
  Summary& sum = sol.summary;
  if (budget) {
    sum.termination = Termination::kBudget;
  } else if (sum.termination == Termination::kSolverError) {
    sum.termination = Termination::kFailed;
  }
  sol.converged = sum.termination == Termination::kOk;
  sol.coarse = {sol.x0};
  sol.fine = {sol.x0};
  sum.message = "equilibrium (period 0): " + sum.message;
  sum.rhs_evaluations = sys.rhs_count() - rhs_start;
  sum.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return sol;
}

}  // namespace rotorsweep
