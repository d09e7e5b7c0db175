#pragma once
/// \file InflowForcing.hpp
/// What a dynamic inflow model is driven by: the rotor's instantaneous aerodynamic loads,
/// summed over the simulated blades at one instant (the first pass of the rotor's right-hand
/// side), in fixed-frame coefficient form, and the pressure coefficients of the Peters-He
/// wake accumulated station by station (PetersHeInflow::add_station).

#include <array>

namespace rotorsweep::inflow {

/// Largest number of pressure coefficients: the optimum truncation at harmonic 12.
inline constexpr int kMaxWakeStates = 91;

struct InflowForcing {
  double CT = 0.0;   ///< aerodynamic thrust coefficient, up along the shaft
  double CMx = 0.0;  ///< aerodynamic rolling moment coefficient about x (aft), right-hand
  double CMy = 0.0;  ///< aerodynamic pitching moment coefficient about y (starboard)
  int num_tau = 0;   ///< pressure coefficients in use (0 unless the model needs them)
  std::array<double, kMaxWakeStates> tau{};  ///< Peters-He tau_n^m (PetersHeMatrices.hpp)

  InflowForcing& operator+=(const InflowForcing& o) {
    CT += o.CT;
    CMx += o.CMx;
    CMy += o.CMy;
    if (o.num_tau > num_tau) num_tau = o.num_tau;
    for (int i = 0; i < o.num_tau; ++i) tau[i] += o.tau[i];
    return *this;
  }
};

}  // namespace rotorsweep::inflow
