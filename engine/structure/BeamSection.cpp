#include "engine/structure/BeamSection.hpp"

#include <algorithm>

namespace rotorsweep::structure {

namespace {

BeamSection blend(const BeamSection& a, const BeamSection& b, double t) {
  auto lerp = [t](double x, double y) { return x + t * (y - x); };
  BeamSection s;
  s.EI_flap = lerp(a.EI_flap, b.EI_flap);
  s.EI_lag = lerp(a.EI_lag, b.EI_lag);
  s.GJ = lerp(a.GJ, b.GJ);
  s.EA = lerp(a.EA, b.EA);
  s.mass = lerp(a.mass, b.mass);
  s.km1 = lerp(a.km1, b.km1);
  s.km2 = lerp(a.km2, b.km2);
  s.kA = lerp(a.kA, b.kA);
  s.cg_offset = lerp(a.cg_offset, b.cg_offset);
  s.tension_offset = lerp(a.tension_offset, b.tension_offset);
  return s;
}

}  // namespace

BeamSection BeamProperties::at(double x) const {
  if (sections.size() == 1 || x <= r.front()) return sections.front();
  if (x >= r.back()) return sections.back();
  const auto it = std::upper_bound(r.begin(), r.end(), x);
  const size_t i = size_t(it - r.begin()) - 1;
  return blend(sections[i], sections[i + 1], (x - r[i]) / (r[i + 1] - r[i]));
}

}  // namespace rotorsweep::structure
