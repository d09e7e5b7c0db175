#pragma once
/// \file ElasticBladeParams.hpp
/// Immutable parameters of the elastic blade (rotor.blade, model "elastic").

#include <array>

#include "engine/structure/BeamParams.hpp"

namespace rotorsweep::structure {

/// The beam and its modal reduction.
struct ElasticBladeParams {
  /// True when the modes are chosen per family.
  bool per_family() const { return family_modes != std::array<int, 4>{0, 0, 0, 0}; }

  BeamParams beam;  ///< sections, root, precone, twist, elements (BeamParams.hpp)
  int modes = 6;    ///< lowest rotating coupled modes kept (or the sum of family_modes)
  /// Per family (axial, lag, flap, torsion; blade.modes {"flap": 3, ...}): the lowest modes
  /// of each family instead of the lowest `modes`; all zero: not used.
  std::array<int, 4> family_modes{0, 0, 0, 0};
  double damping = 0.0;  ///< structural viscous damping ratio of every mode
  /// true (blade.modes_pitch "trim", the default): the trim recomputes the modes at the
  /// trimmed collective (jobs/ElasticModesTrim.hpp); false: at beam.pitch throughout.
  bool modes_at_trim = true;
};

}  // namespace rotorsweep::structure
