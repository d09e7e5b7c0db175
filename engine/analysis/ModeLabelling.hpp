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

/// Participation of a mode shape v by displacement family: for the states with
/// is_rate == false, |v_i / scale_i|^2 summed by StateInfo::dof ("mode" for an empty dof) and
/// normalised to sum 1. Dividing by the state scale makes the shares independent of units.
/// If every displacement component vanishes, all states are used instead.
std::map<std::string, double> participation(const Eigen::VectorXcd& v,
                                            const std::vector<StateInfo>& states);

/// A mode from its characteristic exponent s (1/rev), multiplier and eigenvector: sigma =
/// Re s, frequency = Im s (the caller passes Im s >= 0), damping ratio, participation, and the
/// eigenvector normalised to unit 2-norm with its largest scaled component real positive.
StabilityMode make_mode(std::complex<double> exponent, std::complex<double> multiplier,
                        const Eigen::VectorXcd& eigenvector, const std::vector<StateInfo>& states);

/// Sorts modes by increasing frequency (then sigma, then multiplier, deterministically) and
/// labels each by its dominant family (largest participation; ties to the alphabetically first)
/// and its index within that family in this order: "flap1", "lag1", "flap2", ...
void label_modes(std::vector<StabilityMode>& modes);

}  // namespace rotorsweep
