#pragma once
/// \file ElasticBladeParams.hpp
/// Immutable parameters of the elastic blade (rotor.blade, model "elastic").

#include "engine/structure/BeamParams.hpp"

namespace rotorsweep::structure {

/// The beam and its modal reduction.
struct ElasticBladeParams {
  BeamParams beam;       ///< sections, root, precone, twist, elements (BeamParams.hpp)
  int modes = 6;         ///< lowest rotating coupled modes kept
  double damping = 0.0;  ///< structural viscous damping ratio of every mode
};

}  // namespace rotorsweep::structure
