#pragma once
/// \file BladeOverrides.hpp
/// Reading rotor.blade_overrides: per-blade changes of the rigid blade definition.

#include <nlohmann/json.hpp>
#include <vector>

#include "engine/rotor/BladeOverride.hpp"

namespace rotorsweep::jobs {

/// The entries of rotor.blade_overrides in `job` (defaulted job JSON), each
/// {blade (0-based, < rotor.blades), flap_frequency_per_rev, lag_frequency_per_rev,
/// torsion_frequency_per_rev, damping: {flap, lag, torsion}, lock_number}, with the bounds of
/// the same fields of rotor.blade and rotor.lock_number. `blades` is rotor.blades, `elastic`
/// whether the blade is elastic (overrides are for the rigid blade only). Throws SpecError
/// naming the JSON pointer of the offending field. Empty when the field is absent.
std::vector<rotor::BladeOverride> parse_blade_overrides(const nlohmann::json& job, int blades,
                                                        bool elastic);

}  // namespace rotorsweep::jobs
