/// The lowest modes of the beam by subspace iteration (structure/BeamModes.cpp, the sparse
/// path of beam_modes(beam, count)) against the dense generalized eigensolver (all modes).

#include <gtest/gtest.h>

#include <cmath>

#include "engine/structure/BeamModes.hpp"

namespace rotorsweep::structure {
namespace {

/// The largest |x_a - s x_b| in the M norm, s = +-1 the sign that aligns them.
double shape_distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                      const Eigen::MatrixXd& M) {
  const double s = a.dot(M * b) < 0.0 ? -1.0 : 1.0;
  const Eigen::VectorXd d = a - s * b;
  return std::sqrt(d.dot(M * d));
}

void expect_same_lowest_modes(const BeamParams& p, int count) {
  const BeamFiniteElements fe(p);
  const auto all = beam_modes(fe, 0);  // dense: every mode
  const auto low = beam_modes(fe, count);
  ASSERT_EQ(int(low.size()), count);
  for (int k = 0; k < count; ++k) {
    EXPECT_EQ(low[k].label, all[k].label);
    EXPECT_NEAR(low[k].frequency / all[k].frequency, 1.0, 1e-9) << all[k].label;
    EXPECT_LT(shape_distance(low[k].shape, all[k].shape, fe.mass()), 1e-7) << all[k].label;
  }
}

// Consistency (two eigensolvers of the same matrices): seed 002's Table 1 blade of 20 elements
// (6 and 12 modes), a coupled blade (pitch, pretwist, precone, cg and tension offsets, 10
// elements) and a hinged blade with a soft control system: frequencies to 1e-9 relative (the
// dense solver's roundoff bound eps ||K|| / lambda_1 ~ 1e-9: the axial stiffness EA = 1e4
// over h^2 against lambda_1 ~ 0.5; they agree to 1.4e-10), mass-normalized shapes to 1e-7.
TEST(ElasticBeamModes, SubspaceIterationMatchesTheDenseSolver) {
  BeamParams table1;
  table1.elements = 20;
  expect_same_lowest_modes(table1, 6);
  expect_same_lowest_modes(table1, 12);
  BeamParams coupled;
  coupled.elements = 10;
  coupled.pitch = 0.2;
  coupled.twist = -0.14;
  coupled.precone = 0.04;
  coupled.properties.sections[0].cg_offset = 0.004;
  coupled.properties.sections[0].tension_offset = 0.0005;
  expect_same_lowest_modes(coupled, 6);
  BeamParams hinged;
  hinged.elements = 12;
  hinged.root = 0.05;
  hinged.root_type = BeamRoot::hinged;
  hinged.control_stiffness = 0.02;
  expect_same_lowest_modes(hinged, 8);
}

}  // namespace
}  // namespace rotorsweep::structure
