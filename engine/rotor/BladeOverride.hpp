#pragma once
/// \file BladeOverride.hpp
/// Per-blade changes to the rotor's blade definition (rotor.blade_overrides): a dissimilar or
/// damaged blade, handled only when every blade is simulated.

#include <optional>
#include <vector>

#include "engine/structure/RigidBladeParams.hpp"

namespace rotorsweep::rotor {

/// The changes of one blade; an unset field keeps the rotor's value.
struct BladeOverride {
  int blade = 0;  ///< 0-based: blade k is at azimuth psi + 2 pi k / N (state names "blade<k>.")
  std::optional<double> flap_frequency;     ///< uncoupled rotating flap frequency, /rev
  std::optional<double> lag_frequency;      ///< uncoupled rotating lag frequency, /rev
  std::optional<double> torsion_frequency;  ///< uncoupled rotating torsion frequency, /rev
  std::optional<double> damping_flap;       ///< structural damping ratio, flap
  std::optional<double> damping_lag;        ///< structural damping ratio, lag (a damper)
  std::optional<double> damping_torsion;    ///< structural damping ratio, torsion
  /// Lock number of this blade: its aerodynamic loads over the common inertia loads scale by
  /// lock_number / rotor.lock_number (an aerodynamic change: the inertia I_beta, which
  /// normalizes every blade's loads on the hub, and the chord stay the rotor's)
  std::optional<double> lock_number;
  bool operator==(const BladeOverride&) const = default;
};

/// The rigid-blade parameters of blade k: `base` with the overrides of blade k applied (in
/// order, a later entry for the same blade winning).
inline structure::RigidBladeParams overridden_blade(structure::RigidBladeParams base,
                                                    const std::vector<BladeOverride>& overrides,
                                                    int k) {
  for (const auto& o : overrides) {
    if (o.blade != k) continue;
    if (o.flap_frequency) base.flap_frequency = *o.flap_frequency;
    if (o.lag_frequency) base.lag_frequency = *o.lag_frequency;
    if (o.torsion_frequency) base.torsion_frequency = *o.torsion_frequency;
    if (o.damping_flap) base.damping_flap = *o.damping_flap;
    if (o.damping_lag) base.damping_lag = *o.damping_lag;
    if (o.damping_torsion) base.damping_torsion = *o.damping_torsion;
  }
  return base;
}

/// The Lock number of blade k: `base` or its override.
inline double overridden_lock_number(double base, const std::vector<BladeOverride>& overrides,
                                     int k) {
  for (const auto& o : overrides)
    if (o.blade == k && o.lock_number) base = *o.lock_number;
  return base;
}

}  // namespace rotorsweep::rotor
