#pragma once
/// \file TargetFrequencies.hpp
/// Uniform stiffnesses that give requested uncoupled rotating frequencies (seed 000's way of
/// defining a blade).

#include "engine/structure/BeamParams.hpp"

namespace rotorsweep::structure {

/// Requested uncoupled rotating frequencies, /rev; a value <= 0 leaves that stiffness alone.
struct TargetFrequencies {
  double flap = 0.0;     ///< first flap bending, flap field alone
  double lag = 0.0;      ///< first lag bending, lag field alone
  double torsion = 0.0;  ///< first torsion, torsion field alone
};

/// Scales EI_flap, EI_lag and GJ of every section (one factor each: a uniform blade gets
/// uniform values) so that each field alone, at zero pitch, has its target first frequency,
/// within 1e-10 relative. Throws SpecError at
/// /rotor/blade/target_frequencies_per_rev/<field> when a target is not above the frequency
/// that field has without stiffness (the centrifugal one).
void meet_target_frequencies(BeamParams& beam, const TargetFrequencies& targets);

/// First natural frequency (/rev) of one field alone at zero pitch.
double uncoupled_frequency(const BeamParams& beam, int field);

}  // namespace rotorsweep::structure
