#pragma once
/// \file BeamParams.hpp
/// Immutable parameters of an elastic blade's beam finite-element model.

#include <limits>

#include "engine/structure/BeamSection.hpp"

namespace rotorsweep::structure {

/// Root boundary condition of the beam at r = root.
enum class BeamRoot {
  cantilever,  ///< hingeless: displacements and slopes held (torsion: control_stiffness)
  hinged,      ///< flap and/or lag hinge at r = root: the slope is free with a root spring
};

/// Which deflection fields are degrees of freedom (the others are held at zero).
struct BeamFields {
  bool axial = true;
  bool lag = true;
  bool flap = true;
  bool torsion = true;
};

/// The beam from r = root to the tip r = 1 (nondimensional as BeamSection.hpp).
struct BeamParams {
  BeamProperties properties;
  BeamFields fields;
  BeamRoot root_type = BeamRoot::cantilever;
  double root = 0.0;               ///< radius of the root (hinge offset, root offset), over R
  bool flap_hinge = true;          ///< hinged root: the flap slope is free
  bool lag_hinge = true;           ///< hinged root: the lag slope is free
  double flap_hinge_spring = 0.0;  ///< flap hinge spring, over m0 Omega^2 R^3 per rad
  double lag_hinge_spring = 0.0;   ///< lag hinge spring, over m0 Omega^2 R^3 per rad
  /// Control-system (root torsion) stiffness, over m0 Omega^2 R^3 per rad; infinite: the
  /// twist is held at the root.
  double control_stiffness = std::numeric_limits<double>::infinity();
  double precone = 0.0;         ///< beta_p, rad: the undeformed axis is coned up by it
  double pitch = 0.0;           ///< root pitch (collective) the matrices are evaluated at, rad
  double twist = 0.0;           ///< linear pretwist, rad per unit r (theta = pitch + twist r)
  double rotation_speed = 1.0;  ///< Omega over the reference speed (0: nonrotating)
  int elements = 10;            ///< equal elements from root to tip
};

}  // namespace rotorsweep::structure
