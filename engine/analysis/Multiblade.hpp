#pragma once
/// \file Multiblade.hpp
/// Multiblade (Coleman) coordinates of an N-blade state vector and fixed-frame labels.
///
/// Every local state j of the N simulated blades (blade k at azimuth psi_k = psi + 2 pi k / N)
/// is written with N fixed-frame coordinates,
///   x_kj = z_0j + sum_{n=1}^{(N-1)/2} (z_ncj cos n psi_k + z_nsj sin n psi_k) + z_dj (-1)^k,
/// collective, cosine and sine cyclics and (N even) the differential; rotor-level states
/// (inflow) are already fixed-frame and stay. With x = T(psi) z, x' = A(psi) x becomes
/// z' = A_F z, A_F = T^-1 (A T - dT/dpsi). For an isotropic rotor in hover A_F is constant and
/// its eigenvalues are the Floquet exponents with their fixed-frame frequencies.
///
/// Labels (of a fixed-frame eigenvector z with eigenvalue sigma + i omega_F, omega_F >= 0): the
/// dominant coordinate family by participation factors (a blade dof's displacement and rate
/// with one coordinate kind; each inflow state), then: collective -> "<dof>_collective",
/// differential -> "<dof>_differential", cyclic -> whirl from the cosine and sine components (c,
/// s): forward (with the rotation) when Im(conj(c) s) < 0, where blade k moves as cos(psi_k -
/// omega_F t) and its rotating frequency is |1 - omega_F|; "<dof>_progressive" for a forward whirl
/// with omega_F > 1 (omega_F = omega_R + 1), "<dof>_regressive" otherwise (omega_F = |omega_R -
/// 1|); harmonics n >= 2 add "_cyclic<n>" (and compare omega_F with n); a real cyclic mode is
/// "<dof>_cyclic" ("<dof>_cyclic<n>"); an inflow mode is "inflow_<state>".

#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

#include "engine/analysis/StabilityMode.hpp"
#include "engine/core/OdeSystem.hpp"

namespace rotorsweep::analysis {
/// One eigenvalue of a constant fixed-frame matrix with its label.
struct FixedFrameMode {
  std::complex<double> exponent;  ///< sigma + i omega_F, per rev, omega_F >= 0
  std::string label;
  Eigen::VectorXcd vector;  ///< fixed-frame coordinates
};

/// The fixed-frame name and frequency of a rotating-frame Floquet mode.
struct FixedFrameLabel {
  std::string label;               ///< "lag_regressive", "flap_collective", "inflow_nu0", ...
  double frequency_per_rev = 0.0;  ///< fixed-frame frequency omega_F >= 0, per rev
};

class MultibladeCoordinates {
 public:
  /// From the states' StateInfo (blade >= 0 for blade states, every blade with the same
  /// local layout, contiguous per blade). Throws std::invalid_argument otherwise.
  explicit MultibladeCoordinates(const std::vector<StateInfo>& states);

  int blades() const { return N_; }
  int size() const { return n_; }
  /// T(psi): rotating states x = T(psi) z; columns ordered as coordinates().
  Eigen::MatrixXd transform(double psi) const;
  /// dT/dpsi.
  Eigen::MatrixXd transform_rate(double psi) const;
  /// Names of the fixed-frame coordinates: "<local name>.collective", ".cos<n>", ".sin<n>",
  /// ".differential" (local name without the "blade<k>." prefix), rotor-level names as is.
  const std::vector<std::string>& coordinates() const { return names_; }

  /// A_F = T^-1 (A T - dT/dpsi) at psi.
  Eigen::MatrixXd fixed_frame_matrix(const Eigen::MatrixXd& A, double psi) const;
  /// The fixed-frame label of eigenvector z (fixed-frame coordinates) with fixed-frame
  /// frequency omega_F >= 0 (per rev) and participation factors `share` (per coordinate).
  std::string label(const Eigen::VectorXcd& z, const Eigen::VectorXd& share, double omega_F) const;
  /// The eigenvalues of A_F (one of each conjugate pair, omega_F >= 0) with their labels.
  std::vector<FixedFrameMode> modes(const Eigen::MatrixXd& A_F) const;
  /// The fixed-frame label and frequency of a rotating-frame Floquet mode m (eigenvector at
  /// psi = 0, exponent sigma + i omega_R with the ambiguity resolved, participation by dof):
  /// z = T(0)^-1 v; the dof is m's dominant family; among that dof's coordinates the kind
  /// (collective, harmonic h, differential) with the largest scaled amplitude |z_c / scale_c|^2
  /// decides. A cyclic eigenvector splits into blade waves e^{+i h psi_k} (amplitude
  /// (c - i s) / 2) and e^{-i h psi_k} ((c + i s) / 2): z(psi) = e^{s_F psi} z_0 with
  /// s_R = s_F + i h for the first, s_R = s_F - i h for the second. So a dominant e^{-i h psi_k}
  /// wave is "<dof>_progressive" with omega_F = omega_R + h and a dominant e^{+i h psi_k} wave
  /// "<dof>_regressive" with omega_F = |omega_R - h| (the labels of modes(); "_cyclic<h>" for
  /// h >= 2 precedes them); equal waves (a real mode) give "<dof>_cyclic" with |omega_R - h|.
  /// Collective, differential and inflow (rotor-level) modes keep omega_F = omega_R. Exact for
  /// a time-invariant fixed-frame system (isotropic rotor in hover); in forward flight the
  /// label of the dominant fixed-frame content at psi = 0.
  FixedFrameLabel fixed_frame_label(const StabilityMode& m) const;

 private:
  /// Coordinate kinds: 0 collective, n > 0 cosine n, -n sine n, N (even N) differential,
  /// kRotorLevel for rotor-level states.
  static constexpr int kRotorLevel = 1 << 20;
  struct Column {
    int local = -1;  ///< local index j (blade states) or state index (rotor level)
    int kind = 0;
  };
  int N_ = 1, n_ = 0, local_ = 0;
  std::vector<std::vector<int>> index_;  ///< index_[k][j]: state of blade k, local j
  std::vector<int> rotor_level_;         ///< rotor-level state indices
  std::vector<Column> columns_;
  std::vector<std::string> names_;
  std::vector<std::string> dof_;  ///< per column: family (StateInfo::dof), "" for rates
  std::vector<double> scale_;     ///< per column
  double coefficient(int kind, double psi_k) const;
  double coefficient_rate(int kind, double psi_k) const;
};

/// The fixed-frame labels of Floquet modes (MultibladeCoordinates::fixed_frame_label), one per
/// mode, when `states` hold two or more simulated blades; empty otherwise.
std::vector<FixedFrameLabel> fixed_frame_labels(const std::vector<StabilityMode>& modes,
                                                const std::vector<StateInfo>& states);

}  // namespace rotorsweep::analysis
