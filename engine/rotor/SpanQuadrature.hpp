#pragma once
/// \file SpanQuadrature.hpp
/// The spanwise quadrature of the blade loads, split at the reverse-flow boundary.
///
/// The section loads have a kink where the tangential velocity U_T changes sign (the
/// reverse-flow boundary, r = -mu sin psi for a rigid blade in the hub plane): the lift is
/// only once differentiable there (QuasiSteady.cpp), so one Gauss rule across it converges
/// slowly (error ~ n^-3) and its stations' loads have kinks in azimuth as the boundary sweeps
/// over them. For section models without states the stations may move with the azimuth, so
/// the lifting span [r0, B] is integrated piecewise with Gauss rules on each side of the
/// boundary rb, where the integrand is analytic:
///   - outer piece [max(rb, r0), B]: the `stations`-point rule (the whole span when rb <= r0,
///     so that without reverse flow nothing changes),
///   - inner piece [r0, min(rb, B)]: an inner_points()-point rule, present only when rb > r0.
/// Every node and weight is continuous in rb (a piece's weights vanish with its length), so
/// the loads stay continuous in azimuth when the boundary enters or leaves the span. The
/// drag-only tip (B < r < 1, tip loss) keeps its fixed rule. Section models with states keep
/// fixed stations (their states live at the stations), i.e. fixed_points().

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "engine/core/GaussLegendre.hpp"
#include "engine/structure/BladeKinematics.hpp"

namespace rotorsweep::rotor {

/// One quadrature point of the span: radius over R, weight, lifting (inside the tip loss).
struct SpanPoint {
  double r = 0.0;
  double weight = 0.0;
  bool lifting = true;
};

class SpanQuadrature {
 public:
  /// `stations` Gauss points on the lifting span [r0, B] (B = tip_loss), max(2, stations / 4)
  /// on the drag-only tip [B, 1] when B < 1.
  SpanQuadrature(int stations, double r0, double tip_loss);

  /// The fixed stations: the lifting rule, then the tip rule.
  const std::vector<SpanPoint>& fixed_points() const { return fixed_; }
  /// The largest number of points points() returns.
  int max_points() const { return static_cast<int>(fixed_.size()) + inner_points(); }
  /// Points of the inner (reverse-flow) piece: max(2, ceil(stations / 2)).
  int inner_points() const { return static_cast<int>(inner_.nodes.size()); }
  double root() const { return r0_; }        ///< r0, start of the lifting span
  double lifting_tip() const { return b_; }  ///< B, end of the lifting span

  /// The points for a reverse-flow boundary at rb (any value): fixed_points() unless r0 < rb,
  /// else the outer piece (if rb < B), the inner piece, then the tip rule.
  void points(double rb, std::vector<SpanPoint>& out) const;

 private:
  double r0_, b_;
  GaussRule unit_outer_, inner_;  ///< rules on [0, 1]
  std::vector<SpanPoint> fixed_;
};

/// The radius in (r0, B) where ut(r) changes sign, or a value <= r0 when ut has the same sign
/// at both ends (no boundary inside the span). ut(r) is affine in r for a rigid blade without
/// twist and linear inflow (then the first interpolation is exact); otherwise up to two secant
/// steps refine it (a residual offset of the split from the kink only costs accuracy).
template <class Ut>
double reverse_flow_boundary(const Ut& ut, double r0, double b) {
  const double ua = ut(r0), ub = ut(b);
  if (!(ua * ub < 0.0)) return r0;
  double lo = r0, hi = b, flo = ua, fhi = ub;
  double r = lo - flo * (hi - lo) / (fhi - flo);
  for (int it = 0; it < 2; ++it) {
    const double fr = ut(r);
    if (std::abs(fr) <= 1e-14) break;
    if ((fr < 0.0) == (flo < 0.0)) {
      lo = r;
      flo = fr;
    } else {
      hi = r;
      fhi = fr;
    }
    r = lo - flo * (hi - lo) / (fhi - flo);
  }
  return r;
}

/// U_T at a point as the quasi-steady section sees it (QuasiSteady.cpp): the relative wind
/// w = air - v - e_z x p along minus the chordwise axis of the section frame (exact) or of the
/// flap-lag frame (small angles); over Omega R.
inline double tangential_velocity(const structure::PointKinematics& k, const Eigen::Vector3d& air,
                                  bool small_angle) {
  const Eigen::Vector3d w = air - k.v - Eigen::Vector3d::UnitZ().cross(k.p);
  return -(small_angle ? k.frame.col(1) : k.section.col(1)).dot(w);
}

}  // namespace rotorsweep::rotor
