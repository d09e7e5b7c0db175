#pragma once
/// \file InflowForcing.hpp
/// What a dynamic inflow model is driven by: the rotor's instantaneous aerodynamic loads,
/// summed over the simulated blades at one instant (the first pass of the rotor's right-hand
/// side), in fixed-frame coefficient form.

namespace rotorsweep::inflow {

struct InflowForcing {
  double CT = 0.0;   ///< aerodynamic thrust coefficient, up along the shaft
  double CMx = 0.0;  ///< aerodynamic rolling moment coefficient about x (aft), right-hand
  double CMy = 0.0;  ///< aerodynamic pitching moment coefficient about y (starboard)
};

}  // namespace rotorsweep::inflow
