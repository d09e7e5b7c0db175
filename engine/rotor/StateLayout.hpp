#pragma once
/// \file StateLayout.hpp
/// Where every component's states sit in the rotor's state vector, assigned once from the
/// counts the components declare (Chrono's offsets, without its scatter):
///
///   [blade 0: q, q'] ... [blade S-1: q, q']                 2 d states per simulated blade
///   [blade 0: station 0 .. K-1 section states] ... [blade S-1: ...]   K a per blade
///   [inflow states]                                          shared by all blades
///
/// d generalized coordinates per blade, K aerodynamic stations with a states each, S
/// simulated blades. A blade's block (its q, q' and its section states) depends on another
/// blade's only through the inflow states: the structured Jacobian relies on it.

#include <vector>

#include "engine/core/OdeSystem.hpp"

namespace rotorsweep::rotor {

struct StateLayout {
  int blades = 1;    ///< S, simulated blades
  int dofs = 0;      ///< d, generalized coordinates per blade
  int stations = 0;  ///< K, aerodynamic stations per blade
  int aero = 0;      ///< a, section states per station
  int inflow = 0;    ///< inflow states (shared)

  /// Offset of blade m's coordinates q (its rates q' follow at + dofs).
  int blade_offset(int m) const { return 2 * dofs * m; }
  /// Offset of the section states of station k of blade m.
  int aero_offset(int m, int k) const { return 2 * dofs * blades + (m * stations + k) * aero; }
  /// Offset of the inflow states.
  int inflow_offset() const { return (2 * dofs + stations * aero) * blades; }
  /// States owned by one blade (coordinates, rates and section states).
  int per_blade() const { return 2 * dofs + stations * aero; }
  int size() const { return inflow_offset() + inflow; }
  /// Index in the state vector of local state j (0 <= j < per_blade()) of blade m: its
  /// coordinates and rates first, then its section states station by station.
  int blade_state(int m, int j) const {
    return j < 2 * dofs ? blade_offset(m) + j : aero_offset(m, 0) + (j - 2 * dofs);
  }
};

}  // namespace rotorsweep::rotor
