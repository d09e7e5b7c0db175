/// The elastic blade's fast mode-shape evaluation (structure/ElasticShapes.hpp, closed-form
/// shape functions) against the finite elements' own section map.

#include <gtest/gtest.h>

#include "engine/structure/BeamModes.hpp"
#include "engine/structure/BeamShapeFunctions.hpp"
#include "engine/structure/ElasticShapes.hpp"

namespace rotorsweep::structure {
namespace {

// Consistency (two codings of the same shape functions): at radii inside elements, on their
// boundaries and at the root and tip, ElasticShapes gives the rows of
// BeamFiniteElements::section_rows (beam_section_map) to roundoff (1e-13 of the largest).
TEST(ElasticShapes, ClosedFormRowsMatchTheSectionMap) {
  BeamParams p;
  p.elements = 7;
  p.root = 0.05;
  p.twist = -0.1;
  const BeamFiniteElements fe(p);
  const auto modes = beam_modes(fe, 8);
  Eigen::MatrixXd X(fe.num_dofs(), 8);
  for (int k = 0; k < 8; ++k) X.col(k) = modes[k].shape;
  const ElasticShapes shapes(fe, X);
  const double scale = X.cwiseAbs().maxCoeff();
  for (double r : {0.05, 0.0813, 0.2, 0.05 + 0.95 * 3 / 7.0, 0.6172, 0.93, 0.9999, 1.0}) {
    ModalSection s;
    shapes.at(r, s);
    const auto rows = fe.section_rows(X, r);
    const std::pair<int, const DofRow*> pairs[] = {{kRowU, &s.u},   {kRowV, &s.v},
                                                   {kRowW, &s.w},   {kRowVp, &s.vp},
                                                   {kRowWp, &s.wp}, {kRowPhi, &s.phi}};
    for (const auto& [row, got] : pairs)
      for (int k = 0; k < 8; ++k)
        EXPECT_NEAR((*got)(k), rows(row, k), 1e-13 * scale) << "r " << r << " row " << row;
  }
}

}  // namespace
}  // namespace rotorsweep::structure
