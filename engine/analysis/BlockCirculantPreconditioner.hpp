#pragma once
/// \file BlockCirculantPreconditioner.hpp
/// Preconditioner of the harmonic balance's Newton-Krylov steps (PeriodicSolver.hpp): the
/// coarse collocation Jacobian of BalanceEquations with every A_j = df/dx(psi_j) replaced by
/// their azimuth average Abar,
///   [ w D (x) I - I (x) Abar   B  ]     B = -df/dp at the coarse points (P n x m)
///   [ C                        Dp ]     C = dg/dX, Dp = dg/dp (coarse means)
/// The state block is block circulant: after a DFT over the P points harmonic k decouples as
/// (i k w I - Abar) u_k = r_k, k = 0..H (real data: u_{-k} = conj u_k), so it is inverted
/// exactly by H + 1 complex n x n LU factorisations. The parameters are eliminated exactly by
/// the bordered (Schur complement) step: W = Ã^{-1} B (m applications), S = Dp - C W (m x m,
/// LU), and
///   u0 = Ã^{-1} r_x,  dp = S^{-1} (r_p - C u0),  dx = u0 - W dp.
/// Memory O(P n m + H n^2); setup n + m + 1 sweeps of P right-hand sides and O(H n^3) flops;
/// one application O(n P H + n^2 H + P n m) flops and no right-hand side.

#include <Eigen/Dense>
#include <complex>
#include <vector>

#include "engine/analysis/BalanceEquations.hpp"

namespace rotorsweep::balance {

class BlockCirculantPreconditioner {
 public:
  /// Builds the preconditioner at z. Returns false when a sweep fails or a block is singular.
  bool setup(BalanceEquations& eq, const Eigen::VectorXd& z);
  bool ready() const { return ready_; }
  void reset() { ready_ = false; }
  int size() const { return P_ * n_ + m_; }
  /// out = M^{-1} r (size() entries each, unscaled).
  void apply(const Eigen::VectorXd& r, Eigen::VectorXd& out) const;

 private:
  /// u = Ã^{-1} r for the state part (n x P matrices).
  void apply_states(const Eigen::Ref<const Eigen::MatrixXd>& r,
                    Eigen::Ref<Eigen::MatrixXd> u) const;

  bool ready_ = false;
  int n_ = 0, P_ = 0, H_ = 0, m_ = 0;
  Eigen::MatrixXcd F_;  ///< P x (H + 1): e^{-i k theta_j} / P (forward DFT)
  Eigen::MatrixXcd G_;  ///< (H + 1) x P: c_k e^{i k theta_j}, c_0 = 1, c_k = 2 (inverse)
  std::vector<Eigen::PartialPivLU<Eigen::MatrixXcd>> lu_;  ///< i k w I - Abar, k = 0..H
  Eigen::MatrixXd C_, W_;
  Eigen::PartialPivLU<Eigen::MatrixXd> schur_;
};

}  // namespace rotorsweep::balance
