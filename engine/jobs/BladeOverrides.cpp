#include "engine/jobs/BladeOverrides.hpp"

#include <cmath>
#include <string>

#include "engine/core/SpecError.hpp"

namespace rotorsweep::jobs {

namespace {

using nlohmann::json;

/// The number at key of `obj` (pointer `ptr`) in (lo, hi] (lo_open) or [lo, hi], or nullopt.
std::optional<double> number(const json& obj, const char* key, const std::string& ptr, double lo,
                             double hi, bool lo_open) {
  const auto it = obj.find(key);
  if (it == obj.end()) return std::nullopt;
  const std::string p = ptr + "/" + key;
  if (!it->is_number()) throw SpecError(p, "expected a number, got " + it->dump());
  const double x = it->get<double>();
  if (!std::isfinite(x) || (lo_open ? x <= lo : x < lo) || x > hi)
    throw SpecError(p, "expected a number in " + std::string(lo_open ? "(" : "[") +
                           json(lo).dump() + ", " + json(hi).dump() + "], got " + it->dump());
  return x;
}

}  // namespace

std::vector<rotor::BladeOverride> parse_blade_overrides(const json& job, int blades, bool elastic) {
  const std::string root = "/rotor/blade_overrides";
  if (!job.contains("rotor") || !job["rotor"].is_object() ||
      !job["rotor"].contains("blade_overrides"))
    return {};
  const json& list = job["rotor"]["blade_overrides"];
  if (!list.is_array()) throw SpecError(root, "expected an array, got " + list.dump());
  std::vector<rotor::BladeOverride> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string ptr = root + "/" + std::to_string(i);
    const json& e = list[i];
    if (!e.is_object()) throw SpecError(ptr, "expected an object, got " + e.dump());
    rotor::BladeOverride o;
    // The values' bounds first (those of rotor.blade and rotor.lock_number), then the blade.
    o.flap_frequency = number(e, "flap_frequency_per_rev", ptr, 0, 10, true);
    o.lag_frequency = number(e, "lag_frequency_per_rev", ptr, 0, 10, true);
    o.torsion_frequency = number(e, "torsion_frequency_per_rev", ptr, 0, 20, true);
    o.lock_number = number(e, "lock_number", ptr, 0, 30, true);
    if (e.contains("damping")) {
      const json& d = e["damping"];
      if (!d.is_object()) throw SpecError(ptr + "/damping", "expected an object, got " + d.dump());
      for (const auto& [key, v] : d.items())
        if (key != "flap" && key != "lag" && key != "torsion")
          throw SpecError(ptr + "/damping/" + key, "expected flap, lag or torsion");
      o.damping_flap = number(d, "flap", ptr + "/damping", 0, 1, false);
      o.damping_lag = number(d, "lag", ptr + "/damping", 0, 1, false);
      o.damping_torsion = number(d, "torsion", ptr + "/damping", 0, 1, false);
    }
    for (const auto& [key, v] : e.items())
      if (key != "blade" && key != "flap_frequency_per_rev" && key != "lag_frequency_per_rev" &&
          key != "torsion_frequency_per_rev" && key != "lock_number" && key != "damping")
        throw SpecError(ptr + "/" + key, "not a field of a blade override");
    const auto b = e.find("blade");
    if (b == e.end()) throw SpecError(ptr + "/blade", "required field is missing");
    if (!b->is_number_integer() || b->get<long>() < 0)
      throw SpecError(ptr + "/blade", "expected an integer >= 0, got " + b->dump());
    if (b->get<long>() >= blades)
      throw SpecError(ptr + "/blade", "expected a blade index below rotor.blades (" +
                                          std::to_string(blades) + "), got " + b->dump());
    o.blade = static_cast<int>(b->get<long>());
    out.push_back(o);
  }
  if (elastic && !out.empty())
    throw SpecError(root, "per-blade changes apply to the rigid blade only");
  return out;
}

}  // namespace rotorsweep::jobs
