#pragma once
/// \file Floquet.hpp
/// Floquet stability analysis of a periodic orbit.

#include <Eigen/Dense>

#include "engine/analysis/FloquetResult.hpp"
#include "engine/core/CvodeIntegrator.hpp"
#include "engine/core/OdeSystem.hpp"

namespace rotorsweep {

struct FloquetOptions {
  IntegratorOptions integ;  ///< integration of the variational equations and of the orbit
  /// Directional-derivative and Jacobian step, times the state scales. 1e-5 rather than 1e-6:
  /// the roundoff of a central difference, ~eps_mach / fd_eps relative, acts as noise on the
  /// variational right-hand side; at 1e-6 it is ~1e-10, the integrator's rtol, and CVODE's
  /// high-order error estimates amplify it into 1.5-2x more steps (measured on a 6-state
  /// blade) with no gain in accuracy. The truncation error, O(fd_eps^2) relative, vanishes for
  /// linear systems. See engine/analysis/README.md.
  double fd_eps = 1e-5;
  int threads = 1;            ///< OpenMP threads across monodromy columns (result independent)
  int averaging_points = 64;  ///< azimuths of the averaged Jacobian (frequency resolution)
};

/// Floquet analysis of the orbit through x0_periodic at psi = 0. T = sys.period(), or 2 pi for
/// a constant-coefficient system (period() == 0).
///
/// 1. Monodromy Phi(T) from the variational equations (compute_monodromy: column i integrates
///    [x; phi_i]' = [f; A phi_i] from [x0; e_i], A phi by central directional derivative;
///    columns on `threads` threads, byte-identical for any thread count).
/// 2. Multipliers Lambda and eigenvectors of Phi (Eigen::EigenSolver); exponents
///    s = ln(Lambda) / T: sigma = ln|Lambda| / T, omega = (arg Lambda + 2 pi k) / T, 1/rev when
///    T = 2 pi.
/// 3. The integer k (the 1/rev ambiguity of omega) is resolved with the azimuth-averaged
///    Jacobian Abar (averaged_jacobian, `averaging_points` azimuths along the orbit): every
///    Floquet eigenvector is matched to one eigenvector of Abar by the normalised overlap
///    |v_F^H v_A| / (|v_F| |v_A|) of the scale-normalised vectors (v_i / scale_i), optimal
///    one-to-one (Hungarian, deterministic), and k is chosen so that omega is nearest the
///    imaginary part of the matched averaged eigenvalue. For a complex-conjugate pair, the member
///    with the larger overlap decides, and the mode is reported once, with omega > 0 (the member
///    whose resolved omega is positive, with its multiplier and eigenvector). A real multiplier
///    gives omega = k (Lambda > 0) or 1/2 + k (Lambda < 0), k >= 0 nearest to the matched
///    |Im|. For constant coefficients Abar = A and the resolution is exact.
/// 4. damping_ratio = -sigma / sqrt(sigma^2 + omega^2); participation and labels as
///    label_modes (ModeLabelling.hpp); modes sorted by increasing frequency.
///
/// Summary: rhs_evaluations (base system, all integrations and differences), residual_norm =
/// the Liouville defect |ln det Phi - T trace(Abar)| (a check of the monodromy), message, wall_s.
/// Throws PhysicsError when an integration or the eigen-decomposition fails.
FloquetResult floquet(const OdeSystem& sys, const Eigen::VectorXd& x0_periodic,
                      const FloquetOptions& opt = {});

/// Steps 2-4 of floquet() for a monodromy matrix `monodromy` over period T (rad) and the
/// azimuth-averaged Jacobian `Abar` computed elsewhere (for example from a harmonic-balance
/// orbit, SampledMonodromy.hpp). summary.rhs_evaluations is 0.
FloquetResult floquet_from_monodromy(const Eigen::MatrixXd& monodromy, const Eigen::MatrixXd& Abar,
                                     const std::vector<StateInfo>& states, double T);

}  // namespace rotorsweep
