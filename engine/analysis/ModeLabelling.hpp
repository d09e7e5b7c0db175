#pragma once
/// \file ModeLabelling.hpp
/// Shared construction and labelling of StabilityModes (Floquet and constant-coefficient).

#include <Eigen/Dense>
#include <complex>
#include <map>
#include <string>
#include <vector>

#include "engine/analysis/StabilityMode.hpp"
#include "engine/core/OdeSystem.hpp"

namespace rotorsweep {

/// Participation factors of a mode by family: p_i = |w_i v_i| with v the right and w the left
/// eigenvector (w^T A = s w^T), summed over every state of a family (displacement and rate
/// alike; StateInfo::dof, "mode" for an empty dof) and normalised to sum 1. The products are
/// invariant under any rescaling of the states (v_i -> v_i / c_i, w_i -> c_i w_i) and for a
/// set of uncoupled subsystems each mode participates 100 % in its own family. If the products
/// are not finite or all vanish (a defective eigenvalue), falls back on the shares of
/// |v_i / scale_i|^2 over all states.
std::map<std::string, double> participation(const Eigen::VectorXcd& v, const Eigen::VectorXcd& w,
                                            const std::vector<StateInfo>& states);

/// The left eigenvectors matching the columns of V (the rows of V^-1, so that w_j^T v_k =
/// delta_jk), returned as columns. Non-finite entries when V is singular.
Eigen::MatrixXcd left_eigenvectors(const Eigen::MatrixXcd& V);

/// A mode from its characteristic exponent s (1/rev), multiplier, right and left eigenvectors:
/// sigma = Re s, frequency = Im s (the caller passes Im s >= 0), damping ratio, participation,
/// and the right eigenvector normalised to unit 2-norm with its largest scaled component real
/// positive. `pair`: the mode stands for a complex-conjugate pair of eigenvalues.
StabilityMode make_mode(std::complex<double> exponent, std::complex<double> multiplier,
                        const Eigen::VectorXcd& eigenvector, const Eigen::VectorXcd& left,
                        const std::vector<StateInfo>& states, bool pair);

/// Sorts modes by increasing frequency (then sigma, then multiplier, deterministically) and
/// labels them one-to-one with the families of `states`: every state is a slot of its family,
/// a pair takes two slots and a real mode one, and the slots are assigned to the modes so that
/// the sum of the participations is largest (max_weight_assignment). A mode takes the family
/// of its slots (of the slot where it participates more if a pair's two slots differ) and its
/// index within that family in frequency order: "lag1", "flap1", "flap2", ... So a blade
/// with one flap, one lag and one torsion dof always has flap1, lag1 and torsion1.
void label_modes(std::vector<StabilityMode>& modes, const std::vector<StateInfo>& states);

}  // namespace rotorsweep
