#pragma once
/// \file Monodromy.hpp
/// Monodromy (Floquet transition) matrix of a periodic orbit from the variational equations.

#include <Eigen/Dense>

#include "engine/core/CvodeIntegrator.hpp"
#include "engine/core/OdeSystem.hpp"
#include "engine/core/Summary.hpp"

namespace rotorsweep {

/// Phi(T) = d x(psi0 + T) / d x(psi0) along the trajectory from x0 at psi0 = 0.
struct Monodromy {
  Eigen::MatrixXd matrix;  ///< n x n, dimensionless in scaled states (d x_j / d x0_i)
  Summary summary;         ///< rhs_evaluations: base-system evaluations; wall_s
};

/// Integrates, for every column i independently, the VariationalSystem from [x0; e_i] over
/// [0, period] (rad) and stores phi_i(period) as column i. Columns are distributed over
/// `threads` OpenMP threads (values < 1 mean 1; capped at n); each thread owns a clone of the
/// system and its own CvodeIntegrator, and every column is a fresh CVODE initialisation, so
/// the matrix is byte-identical for any thread count and schedule. A failing column throws
/// PhysicsError (the lowest failing column's message, whatever the thread count).
Monodromy compute_monodromy(const OdeSystem& sys, const Eigen::VectorXd& x0, double period,
                            const IntegratorOptions& integ, double fd_eps, int threads);

}  // namespace rotorsweep
