#pragma once
/// \file BalanceTrim.hpp
/// Trim and periodic response by harmonic balance in the time domain (Fourier collocation).
///
/// The periodic orbit is represented by its values X_j at the P = 2H + 1 azimuths of a
/// FourierGrid. With the trim parameters p (RotorTrim.hpp) the unknowns z = [X_0 .. X_{P-1}; p]
/// satisfy
///   R_j = sum_k D_jk X_k - f(psi_j, X_j; p) = 0      (the ODE at every collocation point)
///   G(means(X, p), p) = 0                           (thrust, flapping, momentum: TrimUnknowns)
/// where the azimuthal means are the P-point trapezoid sums, exact for the trigonometric
/// polynomial the samples define. Newton's method with a dense LU of the (P n + m)-square
/// Jacobian: the D blocks are exact, the f blocks forward differences (each state perturbed at
/// all points at once: n + m + 1 sweeps of P right-hand sides). The Jacobian is kept while the
/// residual falls by at least 4x per iteration (chord steps), renewed otherwise, and a step
/// that does not lower the residual is halved (at most 10 times) with a fresh Jacobian.
///
/// Truncation: the error of the H-harmonic solution is of the order of the harmonics it
/// drops, estimated by the amplitudes of the two highest harmonics it keeps (coordinates, not
/// rates). With `harmonics` = 0 the solver starts at H = 16 and doubles H (up to 64) while the
/// estimate exceeds `truncation_tolerance`.

#include <Eigen/Dense>
#include <vector>

#include "engine/rotor/RotorModel.hpp"
#include "engine/rotor/RotorTrim.hpp"

namespace rotorsweep::rotor {

/// Harmonic-balance trim of a model with periodic coefficients (model.period() > 0). Fills
/// `out` (method "harmonic_balance", balance_states, truncation) and returns out.converged;
/// non-convergence is not an error (the caller may fall back on shooting).
bool trim_rotor_balance(const RotorModel& model, const TrimProblem& problem,
                        const RotorInputs& guess, const TrimOptions& options, TrimSolution& out);

/// Jacobians df/dx at the azimuths psi_j = 2 pi j / M of a harmonic-balance orbit (its fine
/// grid, TrimSolution::balance_states) for the trimmed `inputs`, for Floquet analysis with
/// sampled_monodromy*(): central differences (RotorModel::jacobian, structured by blade),
/// steps fd_eps times the state scales (forward differences at the optimal step would halve
/// the cost, but their roundoff, ~1e-8 relative, breaks Liouville's det Phi = exp(T mean
/// trace A) at the 1e-7 level). `evaluations` grows by the right-hand sides used. Throws
/// PhysicsError when the right-hand side fails.
std::vector<Eigen::MatrixXd> orbit_jacobians(const RotorModel& model, const RotorInputs& inputs,
                                             const std::vector<Eigen::VectorXd>& orbit,
                                             double fd_eps, long& evaluations);

}  // namespace rotorsweep::rotor
