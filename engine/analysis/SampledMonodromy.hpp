#pragma once
/// \file SampledMonodromy.hpp
/// Monodromy matrix of x' = A(psi) x when A is known at the points of a FourierGrid (for
/// example the Jacobians of a harmonic-balance orbit): A(psi) is the trigonometric
/// interpolant of the samples, and Phi' = A(psi) Phi, Phi(0) = I, is integrated over one
/// period with CVODE. No call of the underlying model is made.

#include <Eigen/Dense>
#include <vector>

#include "engine/core/CvodeIntegrator.hpp"
#include "engine/core/Summary.hpp"

namespace rotorsweep {

struct SampledMonodromy {
  Eigen::MatrixXd matrix;  ///< Phi(2 pi)
  Eigen::MatrixXd mean;    ///< azimuth average of A (the P-point trapezoid rule: exact mean)
  Summary summary;         ///< rhs_evaluations counts evaluations of the interpolated system
};

/// `jacobians` are the n x n matrices A(psi_j) at psi_j = 2 pi j / P, P = 2H + 1 (odd, >= 3).
/// The period is 2 pi. Integrated with CVODE (`integ`, Adams with functional iteration).
/// Throws PhysicsError when the integration fails, std::invalid_argument for inconsistent
/// sizes.
SampledMonodromy sampled_monodromy(const std::vector<Eigen::MatrixXd>& jacobians,
                                   const IntegratorOptions& integ);

/// The same monodromy by the sixth-order Magnus integrator over `intervals` equal steps
/// (Blanes, Casas & Ros, BIT 40, 2000: three Gauss-Legendre nodes per step, exponentials by
/// Pade with scaling and squaring): Phi = prod_k exp(Omega_k). Exact for constant A; error
/// O(intervals^-6). intervals >= 1.
SampledMonodromy sampled_monodromy_magnus(const std::vector<Eigen::MatrixXd>& jacobians,
                                          int intervals);

/// Magnus with step doubling from max(samples / 4, 32) steps until the change of Phi, divided
/// by 2^6 - 1 (the error estimate of the finer result for a sixth-order method), is at most
/// `rtol` times |Phi| (max norm), or 8192 steps. Returns the finer result; the message
/// gives the steps and the estimate. States that never couple (no nonzero entry between them
/// in any sample, e.g. blades with algebraic inflow) are integrated as separate blocks, each
/// to its own estimate: Phi is then exactly block diagonal after the permutation.
SampledMonodromy sampled_monodromy_magnus_adaptive(const std::vector<Eigen::MatrixXd>& jacobians,
                                                   double rtol);

}  // namespace rotorsweep
