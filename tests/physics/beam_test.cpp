/// The beam finite-element model (structure/BeamFiniteElements) against exact and published
/// frequencies: the nonrotating cantilever's bending roots and their convergence order, the
/// rotating cantilever of Wright et al. (REFERENCE section 3), the lag Omega^2 softening, the
/// torsion propeller moment, and the articulated blade's centrifugal frequencies.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "engine/structure/BeamModes.hpp"

namespace rotorsweep::test {
namespace {

using structure::beam_modes;
using structure::BeamField;
using structure::BeamFiniteElements;
using structure::BeamParams;
using structure::BeamRoot;
using structure::BeamSection;

/// A uniform unit beam (m = 1, length 1 from r = 0) with the given flap and lag stiffness;
/// the other fields are chosen so their modes stay apart (labels by energy share) and
/// neither rotary inertia nor the trapeze term enters bending: km1 = 0, small km2, kA = 0.
BeamParams unit_beam(double EI_flap, double EI_lag, double omega, int elements) {
  BeamParams p;
  BeamSection s;
  s.EI_flap = EI_flap;
  s.EI_lag = EI_lag;
  s.GJ = 1.0;
  s.EA = 1.0e6;
  s.mass = 1.0;
  s.km1 = 0.0;
  s.km2 = 1e-4;
  s.kA = 0.0;
  p.properties.sections = {s};
  p.rotation_speed = omega;
  p.elements = elements;
  return p;
}

/// Only the given fields free (the others held), so that a fine mesh stays small.
BeamParams only(BeamParams p, bool flap, bool lag, bool torsion) {
  p.fields = {false, lag, flap, torsion};
  return p;
}

/// Frequencies of the modes of one family, ascending.
std::vector<double> family(const BeamFiniteElements& b, BeamField f) {
  std::vector<double> out;
  for (const auto& m : beam_modes(b, 0))
    if (m.family == f) out.push_back(m.frequency);
  return out;
}

/// The n-th root of cos x cosh x = -1 (clamped-free beam), by Newton from the asymptote.
double cantilever_root(int n) {
  double x = (n - 0.5) * std::numbers::pi;
  if (n == 1) x = 1.875;
  for (int i = 0; i < 50; ++i) {
    const double f = std::cos(x) * std::cosh(x) + 1.0;
    const double df = -std::sin(x) * std::cosh(x) + std::cos(x) * std::sinh(x);
    x -= f / df;
  }
  return x;
}

// Exact: omega = (beta L)^2 sqrt(EI / (m L^4)) with beta L the roots of cos cosh = -1,
// 1.8751, 4.6941, 7.8548 (Euler-Bernoulli). Validation; the cubic Hermite eigenvalue error is
// about (beta h)^4 / 720, so 40 elements meet 1e-5 in beta L for the third mode (4e-6).
TEST(BeamNonrotating, CantileverBendingRoots) {
  EXPECT_NEAR(cantilever_root(1), 1.8751, 5e-5);
  EXPECT_NEAR(cantilever_root(2), 4.6941, 5e-5);
  EXPECT_NEAR(cantilever_root(3), 7.8548, 5e-5);
  const BeamFiniteElements beam(only(unit_beam(1.0, 7.3, 0.0, 40), true, true, false));
  const std::vector<double> flap = family(beam, BeamField::flap);
  ASSERT_GE(flap.size(), 3u);
  for (int n = 1; n <= 3; ++n) EXPECT_NEAR(std::sqrt(flap[n - 1]), cantilever_root(n), 1e-5) << n;
  // The lag bending of a stiffer section: the same roots scaled by sqrt(EI_lag).
  const std::vector<double> lag = family(beam, BeamField::lag);
  for (int n = 1; n <= 3; ++n)
    EXPECT_NEAR(std::sqrt(lag[n - 1] / std::sqrt(7.3)), cantilever_root(n), 1e-5) << n;
}

// Cubic Hermite elements with a consistent mass converge as h^4 in the eigenvalues (Strang and
// Fix 1973, 6.3: error h^(2(k+1-m)), k = 3, m = 2); the quadratic twist (k = 2, m = 1) also as
// h^4. Observed order between 4 and 8 elements within 0.2 of 4.
TEST(BeamNonrotating, ConvergenceOrderWithElementCount) {
  const double exact_bend = std::pow(cantilever_root(1), 4);
  const double exact_twist = std::pow(std::numbers::pi / 2.0, 2) / (1e-4 * 1e-4);
  double err_bend[2], err_twist[2];
  for (int k = 0; k < 2; ++k) {
    const BeamFiniteElements beam(unit_beam(1.0, 7.3, 0.0, 4 << k));
    const double f = family(beam, BeamField::flap)[0];
    err_bend[k] = f * f - exact_bend;
    const double t = family(beam, BeamField::torsion)[0];
    err_twist[k] = t * t - exact_twist;
  }
  EXPECT_GT(err_bend[1], 0.0);  // Rayleigh-Ritz: from above
  EXPECT_NEAR(std::log2(err_bend[0] / err_bend[1]), 4.0, 0.2);
  EXPECT_NEAR(std::log2(err_twist[0] / err_twist[1]), 4.0, 0.2);
}

// REFERENCE section 3 (B, Wright et al. 1982, 4 decimals): omega sqrt(m L^4 / EI) of the
// flapwise rotating cantilever with zero hub radius at lambda^2 = m Omega^2 L^4 / EI. With
// m = EI = L = 1, Omega = lambda. Tolerance 1e-4: the table's rounding (5e-5) plus the
// discretization (1.3e-5 on the third mode with 60 elements; 1e-3 with 20).
TEST(BeamRotating, WrightCantileverFlap) {
  const double table[4][4] = {{0, 3.5160, 22.0345, 61.6972},
                              {2, 4.1373, 22.6149, 62.2732},
                              {4, 5.5850, 24.2734, 63.9668},
                              {12, 13.1702, 37.6031, 79.6145}};
  for (const auto& row : table) {
    const BeamFiniteElements beam(only(unit_beam(1.0, 50.0, row[0], 60), true, false, false));
    const std::vector<double> flap = family(beam, BeamField::flap);
    for (int n = 0; n < 3; ++n) EXPECT_NEAR(flap[n], row[n + 1], 1e-4) << row[0] << " " << n;
  }
}

// Lag bending has the flap operator's centrifugal stiffening minus the in-plane softening
// m Omega^2 v (Hodges and Dowell 1974, the lag equation's -m Omega^2 v): with EI_lag = EI_flap
// = 1, omega_lag^2 = omega_flap^2 - lambda^2 exactly, so Wright's flap values give the lag
// ones. Validation against REFERENCE 3 through that closed form; the tolerance is the table's
// rounding carried through the square root (5e-5 omega_flap / omega_lag) plus the
// discretization (below 2e-5 with 60 elements).
TEST(BeamRotating, LagSofteningAgainstWright) {
  const double table[3][4] = {{2, 4.1373, 22.6149, 62.2732},
                              {4, 5.5850, 24.2734, 63.9668},
                              {12, 13.1702, 37.6031, 79.6145}};
  for (const auto& row : table) {
    const BeamFiniteElements beam(only(unit_beam(40.0, 1.0, row[0], 60), false, true, false));
    const std::vector<double> lag = family(beam, BeamField::lag);
    for (int n = 0; n < 3; ++n) {
      const double W = row[n + 1], expected = std::sqrt(W * W - row[0] * row[0]);
      EXPECT_NEAR(lag[n], expected, 5e-5 * W / expected + 2e-5) << row[0] << " " << n;
    }
  }
}

// Torsion of a uniform cantilever with the propeller moment (Hodges and Dowell 1974: the
// torsion equation's m Omega^2 (km2^2 - km1^2) cos 2 theta phi) and no trapeze term (kA = 0):
// omega_n^2 = ((2n - 1) pi / 2)^2 GJ / (m km^2) + Omega^2 (km2^2 - km1^2) cos 2 theta / km^2,
// km^2 = km1^2 + km2^2, exactly (the propeller stiffness is uniform). Validation at two
// pitches; 20 quadratic elements are within 2e-7 of the continuum.
TEST(BeamRotating, TorsionPropellerMoment) {
  for (double pitch : {0.0, 0.3}) {
    BeamParams p = unit_beam(0.05, 0.2, 1.0, 40);
    p.properties.sections[0].GJ = 0.004;
    p.properties.sections[0].km1 = 0.01;
    p.properties.sections[0].km2 = 0.03;
    p.pitch = pitch;
    const BeamFiniteElements beam(p);
    const std::vector<double> tors = family(beam, BeamField::torsion);
    const double km2 = 0.01 * 0.01 + 0.03 * 0.03;
    for (int n = 1; n <= 2; ++n) {
      const double k = (2 * n - 1) * std::numbers::pi / 2.0;
      const double expected =
          std::sqrt(k * k * 0.004 / km2 + (0.03 * 0.03 - 0.01 * 0.01) * std::cos(2 * pitch) / km2);
      EXPECT_NEAR(tors[n - 1] / expected, 1.0, 2e-7) << pitch << " " << n;
    }
  }
}

// A hinged blade (flap and lag hinges at e, no springs) that is very stiff in bending is the
// rigid articulated blade: nu_beta^2 = 1 + (3/2) e / (1 - e) and nu_zeta^2 = (3/2) e / (1 - e)
// / (1 + 3 km2^2 / (1 - e)^2) for uniform mass (Johnson 1980, 9.2-9.3; the chordwise radius of
// gyration adds to the lag inertia only). Validation. The elastic correction is O(1 / EI):
// the tolerances 3e-4 at EI = 1e3 and 3e-5 at EI = 1e4 check that scaling (the lag frequency
// differs by 1.6e-5 at e = 0.05, EI = 1e4; stiffer beams lose digits to the conditioning of
// K, about EI / h^3).
TEST(BeamHinged, StiffHingedBladeHasTheRigidFrequencies) {
  for (double e : {0.05, 0.15}) {
    for (double EI : {1e3, 1e4}) {
      BeamParams p = unit_beam(EI, EI, 1.0, 10);
      p.root = e;
      p.root_type = BeamRoot::hinged;
      p.properties.sections[0].km2 = 0.02;
      const BeamFiniteElements beam(p);
      const double flap = std::sqrt(1.0 + 1.5 * e / (1 - e));
      const double lag =
          std::sqrt(1.5 * e / (1 - e) / (1.0 + 3 * 0.02 * 0.02 / ((1 - e) * (1 - e))));
      const double tol = 0.3 / EI;
      EXPECT_NEAR(family(beam, BeamField::flap)[0], flap, tol) << e << " " << EI;
      EXPECT_NEAR(family(beam, BeamField::lag)[0], lag, tol) << e << " " << EI;
    }
  }
}

// Precone: a stiff beam with a lag hinge at e and its flap held at the precone angle beta_p
// is the rigid blade's lag about the coned position with the flap held (engine/DESIGN.md,
// rigid blade: nu^2 I_zeta = e S cos beta_p - sin^2 beta_p (I_beta - J_c) without a lag
// spring, from the exact rigid-body kinematics; here I_beta = (1 - e)^3 / 3, S = (1 - e)^2 / 2,
// J_c = m km2^2 (1 - e) the chordwise inertia, I_zeta = I_beta + J_c). Validation of the
// beam's precone geometry (coned axis, tension along it, foreshortening) against the rigid
// closed form; O(1 / EI) as above.
TEST(BeamHinged, PreconedLagWithTheFlapHeld) {
  const double e = 0.15, km2 = 0.02, L = 1 - e;
  for (double beta_p_deg : {3.0, 8.0}) {
    const double bp = beta_p_deg * std::numbers::pi / 180.0;
    BeamParams p = unit_beam(1e4, 1e4, 1.0, 10);
    p.root = e;
    p.root_type = BeamRoot::hinged;
    p.flap_hinge = false;
    p.precone = bp;
    p.properties.sections[0].km2 = km2;
    const BeamFiniteElements beam(only(p, true, true, false));
    const double I = L * L * L / 3.0, S = L * L / 2.0, Jc = km2 * km2 * L;
    const double nu2 = (e * S * std::cos(bp) - std::pow(std::sin(bp), 2) * (I - Jc)) / (I + Jc);
    EXPECT_NEAR(family(beam, BeamField::lag)[0], std::sqrt(nu2), 3e-5) << beta_p_deg;
  }
}

}  // namespace
}  // namespace rotorsweep::test
