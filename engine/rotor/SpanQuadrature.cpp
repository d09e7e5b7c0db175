#include "engine/rotor/SpanQuadrature.hpp"

#include <algorithm>
#include <stdexcept>

namespace rotorsweep::rotor {

SpanQuadrature::SpanQuadrature(int stations, double r0, double tip_loss)
    : r0_(r0),
      b_(tip_loss),
      unit_outer_(gauss_legendre(stations, 0.0, 1.0)),
      inner_(gauss_legendre(std::max(2, (stations + 1) / 2), 0.0, 1.0)) {
  if (stations < 1 || !(r0 < tip_loss))
    throw std::invalid_argument("span quadrature: needs stations >= 1 and r0 < B");
  const GaussRule lift = gauss_legendre(stations, r0, tip_loss);
  for (int i = 0; i < stations; ++i) fixed_.push_back({lift.nodes[i], lift.weights[i], true});
  if (tip_loss < 1.0) {
    const int n = std::max(2, stations / 4);
    const GaussRule drag = gauss_legendre(n, tip_loss, 1.0);
    for (int i = 0; i < n; ++i) fixed_.push_back({drag.nodes[i], drag.weights[i], false});
  }
}

void SpanQuadrature::points(double rb, std::vector<SpanPoint>& out) const {
  if (!(rb > r0_)) {
    out = fixed_;
    return;
  }
  out.clear();
  const double split = std::clamp(rb, r0_, b_);
  const double lo = split, len = b_ - split;  // outer piece
  for (std::size_t i = 0; i < unit_outer_.nodes.size(); ++i)
    if (len > 0.0) out.push_back({lo + len * unit_outer_.nodes[i], len * unit_outer_.weights[i]});
  const double ilen = split - r0_;  // inner piece
  if (ilen > 0.0)
    for (std::size_t i = 0; i < inner_.nodes.size(); ++i)
      out.push_back({r0_ + ilen * inner_.nodes[i], ilen * inner_.weights[i]});
  for (const SpanPoint& p : fixed_)
    if (!p.lifting) out.push_back(p);
}

}  // namespace rotorsweep::rotor
