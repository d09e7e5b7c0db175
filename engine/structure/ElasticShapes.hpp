#pragma once
/// \file ElasticShapes.hpp
/// An elastic blade's mode shapes evaluated at any radius, fast enough for every station of
/// every right-hand side: per element, the modes' 15 local coefficients times the element's
/// shape functions (BeamShapeFunctions.hpp).

#include <Eigen/Dense>
#include <vector>

#include "engine/structure/BeamFiniteElements.hpp"
#include "engine/structure/BeamShapeFunctions.hpp"
#include "engine/structure/BladeKinematics.hpp"

namespace rotorsweep::structure {

/// Deflections per unit modal coordinate at one radius (rows over the modes): u, v, w over
/// R, slopes v', w' (rad), elastic twist phi (rad).
struct ModalSection {
  DofRow u, v, w, vp, wp, phi;
};

class ElasticShapes {
 public:
  ElasticShapes() = default;
  /// The columns of `modes` (free-dof vectors of `beam`).
  ElasticShapes(const BeamFiniteElements& beam, const Eigen::MatrixXd& modes)
      : root_(beam.params().root),
        h_((1.0 - beam.params().root) / beam.params().elements),
        elements_(beam.params().elements) {
    for (const Eigen::MatrixXd& c : beam.element_coefficients(modes)) coef_.emplace_back(c);
  }

  /// The rows at radius r (clamped to [root, 1]). The element's shape functions in closed
  /// form (those of beam_section_map, only the six rows needed: the right-hand side evaluates
  /// this at every station of every call).
  void at(double r, ModalSection& s) const {
    const int e = std::min(elements_ - 1, std::max(0, int((r - root_) / h_)));
    const double x = std::clamp((r - root_) / h_ - e, 0.0, 1.0);
    const double x2 = x * x, x3 = x2 * x, a = x - 1.0 / 3.0, b = x - 2.0 / 3.0, c1 = x - 1.0;
    // Cubic Lagrange on 0, 1/3, 2/3, 1 (axial); quadratic on 0, 1/2, 1 (twist).
    const Eigen::RowVector4d U(-4.5 * a * b * c1, 13.5 * x * b * c1, -13.5 * x * a * c1,
                               4.5 * x * a * b);
    const Eigen::RowVector3d P(2.0 * (x - 0.5) * c1, -4.0 * x * c1, 2.0 * x * (x - 0.5));
    // Cubic Hermite (displacement and slope at each end) and its slope per unit radius.
    const Eigen::RowVector4d H(1 - 3 * x2 + 2 * x3, h_ * (x - 2 * x2 + x3), 3 * x2 - 2 * x3,
                               h_ * (x3 - x2));
    const Eigen::RowVector4d dH((-6 * x + 6 * x2) / h_, 1 - 4 * x + 3 * x2, (6 * x - 6 * x2) / h_,
                                3 * x2 - 2 * x);
    const Coef& c = coef_[e];
    s.u.noalias() = U * c.topRows<4>();
    s.v.noalias() = H * c.middleRows<4>(4);
    s.vp.noalias() = dH * c.middleRows<4>(4);
    s.w.noalias() = H * c.middleRows<4>(8);
    s.wp.noalias() = dH * c.middleRows<4>(8);
    s.phi.noalias() = P * c.bottomRows<3>();
  }

 private:
  using Coef =
      Eigen::Matrix<double, kBeamElementDofs, Eigen::Dynamic, 0, kBeamElementDofs, kMaxBladeDofs>;
  double root_ = 0.0, h_ = 1.0;
  int elements_ = 1;
  std::vector<Coef> coef_;
};

}  // namespace rotorsweep::structure
