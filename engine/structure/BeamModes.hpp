#pragma once
/// \file BeamModes.hpp
/// Rotating coupled natural modes of a beam finite-element model (in vacuo, without the
/// Coriolis matrix, as seeds 000 and 002 compute them), labelled by their energy share.

#include <Eigen/Dense>
#include <array>
#include <string>
#include <vector>

#include "engine/structure/BeamFiniteElements.hpp"

namespace rotorsweep::structure {

/// One natural mode of K x = omega^2 M x.
struct BeamMode {
  std::string label;  ///< flap1, lag1, torsion1, flap2, axial1, ...
  BeamField family = BeamField::flap;
  double frequency = 0.0;         ///< omega over Omega_ref (/rev); negative: -sqrt(-omega^2)
  std::array<double, 4> share{};  ///< kinetic energy share of axial, lag, flap, torsion
  Eigen::VectorXd shape;          ///< free-dof vector, mass-normalized (x^T M x = 1)
};

/// The lowest `count` modes (all when count <= 0 or above the dof count), by frequency; each
/// labelled with the family of its largest kinetic-energy share and numbered within it.
std::vector<BeamMode> beam_modes(const BeamFiniteElements& beam, int count);

/// Modes kept per family, indexed by BeamField (axial, lag, flap, torsion).
using ModeCounts = std::array<int, 4>;

/// The lowest counts[f] modes of each family f (the labelling above over all the beam's
/// modes), in ascending frequency. Throws SpecError at /rotor/blade/modes/<family> when the
/// beam has fewer modes of that family.
std::vector<BeamMode> beam_modes(const BeamFiniteElements& beam, const ModeCounts& counts);

}  // namespace rotorsweep::structure
