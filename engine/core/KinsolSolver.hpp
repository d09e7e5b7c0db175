#pragma once
/// \file KinsolSolver.hpp
/// RAII Newton solver (KINSOL, dense direct) for small nonlinear systems F(u) = 0.

#include <Eigen/Dense>
#include <functional>
#include <memory>

#include "engine/core/Summary.hpp"

namespace rotorsweep {

/// Options of KinsolSolver. Scales are *typical magnitudes*, as StateInfo::scale everywhere in
/// rotorsweep (KINSOL itself wants their inverses, D_u = 1 / uscale, D_F = 1 / fscale: the
/// solver converts).
struct KinsolOptions {
  double ftol = 1e-10;       ///< converged when max_i |F_i| / fscale_i <= ftol (dimensionless)
  double scsteptol = 1e-14;  ///< stop when the scaled step max_i |du_i| / uscale_i < scsteptol
  long max_iterations = 50;  ///< maximum nonlinear (Newton) iterations
  bool line_search = true;   ///< KINSOL's backtracking line search (KIN_LINESEARCH) or full steps
  Eigen::VectorXd uscale;    ///< typical magnitude of each unknown (empty: all 1)
  Eigen::VectorXd fscale;    ///< typical magnitude of each residual (empty: all 1)
  double fd_eps = 1e-6;      ///< Jacobian column j uses the step fd_eps * uscale_j
  bool central_differences = true;  ///< central (2 n evaluations) or forward (n) differences
  /// Iterations between Jacobian evaluations (KINSetMaxSetupCalls): 1 = full Newton (a fresh
  /// Jacobian every iteration), > 1 = modified Newton reusing the Jacobian (KINSOL also
  /// re-evaluates it when the residual stops decreasing fast enough).
  long max_setup_calls = 1;
};

/// Solves F(u) = 0 for a small dense system with KINSOL (inexact Newton, dense direct linear
/// solver). The Jacobian is computed by this class, not by KINSOL's internal difference
/// quotients: forward or central differences with per-variable steps fd_eps * uscale_j (so it is
/// deterministic and scale-aware), or a user Jacobian (set_jacobian).
///
/// Owns its SunContext, vectors, dense matrix and linear solver; the KINSOL memory is created
/// afresh for every solve() so that a solve never depends on an earlier one. The residual and
/// Jacobian functions are called from C callbacks that catch every exception (a fatal failure).
/// Residual return codes: 0 ok, > 0 recoverable (KINSOL shortens the step where it can), < 0
/// fatal; a non-finite residual returned with 0 counts as recoverable.
class KinsolSolver {
 public:
  /// F(u) for u of size n; writes F (preallocated with n entries). Returns 0 when it succeeded.
  using Residual = std::function<int(const Eigen::VectorXd& u, Eigen::VectorXd& F)>;
  /// dF/du at u (F = F(u) given); J is preallocated n x n. Returns 0 when it succeeded.
  using Jacobian =
      std::function<int(const Eigen::VectorXd& u, const Eigen::VectorXd& F, Eigen::MatrixXd& J)>;

  /// Throws std::invalid_argument for n < 1, a missing residual or inconsistent options.
  KinsolSolver(int n, Residual residual, KinsolOptions opt = {});
  ~KinsolSolver();
  KinsolSolver(const KinsolSolver&) = delete;
  KinsolSolver& operator=(const KinsolSolver&) = delete;
  KinsolSolver(KinsolSolver&&) noexcept;
  KinsolSolver& operator=(KinsolSolver&&) noexcept;

  /// Replaces the finite-difference Jacobian by `jac` (an empty function restores it).
  void set_jacobian(Jacobian jac);

  /// Newton iterations from the guess in `u`, which receives the last iterate. Summary:
  /// termination "ok" (max_i |F_i| / fscale_i <= ftol, whatever KINSOL's flag), "max_iterations"
  /// or "solver_error" (message: KINSOL's flag name and message, and the residual's error if
  /// any); iterations = KINSOL's nonlinear iterations; residual_norm = max_i |F_i| at the
  /// returned u (problem units); rhs_evaluations = residual evaluations of this solve, those of
  /// the finite-difference Jacobian included (callers whose residual integrates an ODE report
  /// their own rhs count instead); wall_s.
  Summary solve(Eigen::VectorXd& u);

  /// F at the u returned by the last solve().
  const Eigen::VectorXd& residual() const;

  /// Jacobian evaluations of the last solve().
  long jacobian_evaluations() const;

  const KinsolOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rotorsweep
