/// Section loads of the quasi-steady strip theory (aero/QuasiSteady::loads) against the
/// closed forms of thin-airfoil theory written out here (validation, not engine against
/// engine): a flat plate at angle of attack alpha in a relative wind U carries the lift
/// L = (rho/2) U^2 c a alpha normal to the wind at its quarter chord (the angle taken at the
/// three-quarter chord with pitch rate, quasi-steady Theodorsen with C(k) = 1), the drag
/// D = (rho/2) U^2 c cd0 along the wind, and the moment (rho/2) U^2 c^2 cm0. Nondimensional
/// form: (rho/2) c a = gamma / 2 (forces over I_beta Omega^2 / R^2), so L = (gamma/2a) a alpha U^2.
/// Reverse flow (U_T < 0) by mirror symmetry: the plate seen from its trailing edge is the
/// same plate with y -> -y, pitch -> -pitch, pitch rate -> -pitch rate. Thin-airfoil theory
/// would also move the lift to the geometric three-quarter chord and the pitch-rate angle to
/// the geometric quarter chord; the engine keeps both at their forward-flow points (its
/// documented approximation, engine/DESIGN.md), and the closed form below says so.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/aero/QuasiSteady.hpp"

namespace rotorsweep::test {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kGamma = 8.0, kA = 2.0 * std::numbers::pi, kChord = 0.06;

struct Flow {
  double ut, up, theta, theta_rate;  // U_T, U_P (flap-lag frame, over Omega R), pitch, q_theta
};

/// The section moving as `f` (flap-lag frame = rotating frame, section pitched by theta).
structure::PointKinematics kinematics(const Flow& f) {
  structure::PointKinematics k;
  k.J = structure::Jac3::Zero(3, 1);
  k.pitch_rate_dq = structure::DofRow::Zero(1, 1);
  k.pitch = f.theta;
  k.pitch_rate = f.theta_rate;
  const double c = std::cos(f.theta), s = std::sin(f.theta);
  k.section << 1, 0, 0, 0, c, -s, 0, s, c;  // nose-up rotation about the span axis x
  return k;
}

/// Air velocity that gives the relative wind (U_T, U_P) at a section at the hub centre.
Eigen::Vector3d air(const Flow& f) { return {0.0, -f.ut, -f.up}; }

struct Closed {
  double fy, fz, moment;
};

/// Thin-airfoil loads in forward flow (U_T > 0), flap-lag components: y towards the leading
/// edge, z up; moment nose up about the feathering axis, which lies x_A c behind the a.c.
Closed forward(const Flow& f, double xa, double cd0, double cm0, bool pitch_rate_lift) {
  const double q = kGamma / (2.0 * kA);
  const double U2 = f.ut * f.ut + f.up * f.up;
  const double phi = std::atan2(f.up, f.ut);  // inflow angle
  const double d34 = (0.5 - xa) * kChord;     // three-quarter chord behind the axis
  // Angle between the wind at the 3/4 chord and the chord: theta - phi plus the pitch-rate
  // angle theta' d34 / U, written with the section components of the wind.
  const double ut_s = f.ut * std::cos(f.theta) + f.up * std::sin(f.theta);
  const double up_s = f.up * std::cos(f.theta) - f.ut * std::sin(f.theta);
  const double alpha = std::atan2(-(up_s - (pitch_rate_lift ? f.theta_rate * d34 : 0.0)), ut_s);
  const double L = q * kA * alpha * U2, D = q * cd0 * U2;
  Closed out;
  out.fz = L * std::cos(phi) - D * std::sin(phi);
  out.fy = -L * std::sin(phi) - D * std::cos(phi);
  const double normal = out.fz * std::cos(f.theta) - out.fy * std::sin(f.theta);
  out.moment = xa * kChord * normal + q * kChord * cm0 * U2;
  return out;
}

/// Reverse flow (U_T < 0) with cm0 = 0: the mirrored plate in forward flow. The angle is
/// taken where the engine takes it, at the geometric three-quarter chord (x_A c - c/2 ahead of
/// the axis, so d34 *ahead* of it in the mirrored frame), and the whole normal force acts at
/// the quarter chord (the engine's approximation; see the file comment).
Closed reverse(const Flow& f, double xa, double cd0) {
  const double q = kGamma / (2.0 * kA);
  const Flow m{-f.ut, f.up, -f.theta, -f.theta_rate};
  const double U2 = m.ut * m.ut + m.up * m.up;
  const double phi = std::atan2(m.up, m.ut);
  const double d34 = (0.5 - xa) * kChord;
  const double ut_s = m.ut * std::cos(m.theta) + m.up * std::sin(m.theta);
  const double up_s = m.up * std::cos(m.theta) - m.ut * std::sin(m.theta);
  const double alpha = std::atan2(-(up_s + m.theta_rate * d34), ut_s);
  const double L = q * kA * alpha * U2, D = q * cd0 * U2;
  Closed out;
  out.fz = L * std::cos(phi) - D * std::sin(phi);
  out.fy = -(-L * std::sin(phi) - D * std::cos(phi));  // mirror back
  const double normal = out.fz * std::cos(f.theta) - out.fy * std::sin(f.theta);
  out.moment = xa * kChord * normal;
  return out;
}

void expect_loads(const aero::SectionLoads& L, const Closed& c, const char* what) {
  // The engine's exact lift function is a alpha [1 - (2 alpha / pi)^8]: below 10 deg it is
  // linear to 3e-8 (relative); the rest is roundoff. Hence 1e-7 of the load's scale.
  const double scale = std::hypot(c.fy, c.fz);
  EXPECT_NEAR(L.force.y(), c.fy, 1e-7 * scale) << what;
  EXPECT_NEAR(L.force.z(), c.fz, 1e-7 * scale) << what;
  EXPECT_NEAR(L.force.x(), 0.0, 1e-15) << what;
  EXPECT_NEAR(L.moment, c.moment, 1e-7 * scale * kChord) << what;
}

aero::QuasiSteady model(double xa, double cd0, double cm0, bool small, bool pitch_rate_lift,
                        bool reverse_flow = true) {
  aero::AirfoilParams af;
  af.lift_slope = kA;
  af.cd0 = cd0;
  af.cm0 = cm0;
  af.ac_offset = xa;
  aero::AeroOptions opt;
  opt.small_angle = small;
  opt.pitch_rate_lift = pitch_rate_lift;
  opt.reverse_flow = reverse_flow;
  return aero::QuasiSteady(af, opt, kGamma, kChord);
}

TEST(SectionLoads, ExactForwardFlowIsThinAirfoilTheory) {
  const Flow cases[] = {{0.8, 0.05, 8 * kDeg, 0.0},
                        {0.35, -0.02, 2 * kDeg, 0.4},
                        {1.2, 0.09, 10 * kDeg, -0.8},
                        {0.5, 0.04, -3 * kDeg, 0.2}};
  for (double xa : {0.0, 0.12}) {
    for (bool prl : {true, false}) {
      const auto qs = model(xa, 0.011, -0.015, false, prl);
      for (const auto& f : cases)
        expect_loads(qs.loads(kinematics(f), air(f), true), forward(f, xa, 0.011, -0.015, prl),
                     prl ? "pitch-rate lift" : "no pitch-rate lift");
    }
  }
}

// The pitch-rate lift is the three-quarter-chord term of Theodorsen's quasi-steady lift: at
// zero inflow and pitch its angle of attack is theta' (1/2 - a_h) b / U (Bisplinghoff, Ashley
// & Halfman, Aeroelasticity, eq. 5-310 with C = 1), here theta' d34 / U_T to first order.
TEST(SectionLoads, PitchRateLiftIsTheodorsensThreeQuarterChordTerm) {
  const Flow f{0.6, 0.0, 0.0, 0.05};
  const double d34 = 0.5 * kChord, q = kGamma / (2.0 * kA);
  const double on = model(0.0, 0.0, 0.0, false, true).loads(kinematics(f), air(f), true).force.z();
  const double off =
      model(0.0, 0.0, 0.0, false, false).loads(kinematics(f), air(f), true).force.z();
  EXPECT_EQ(off, 0.0);
  const double alpha = f.theta_rate * d34 / f.ut;  // 2.5e-3 rad: atan differs by 2e-6 rel.
  EXPECT_NEAR(on, q * kA * alpha * f.ut * f.ut, 3e-6 * std::abs(on));
}

TEST(SectionLoads, ExactReverseFlowIsTheMirroredPlate) {
  const Flow cases[] = {{-0.2, 0.01, 6 * kDeg, 0.0},
                        {-0.15, -0.005, 3 * kDeg, 0.3},
                        {-0.3, 0.02, 5 * kDeg, -0.2}};  // |alpha| < 10 deg
  for (double xa : {0.0, 0.12}) {
    const auto qs = model(xa, 0.011, 0.0, false, true);
    for (const auto& f : cases) {
      const auto L = qs.loads(kinematics(f), air(f), true);
      expect_loads(L, reverse(f, xa, 0.011), "reverse flow");
      EXPECT_LT(L.tangential_velocity, 0.0);
    }
  }
  // Positive pitch in reverse flow is negative pitch for the mirrored plate: at zero inflow
  // the lift is down.
  const Flow f{-0.2, 0.0, 5 * kDeg, 0.0};
  EXPECT_LT(model(0.0, 0.0, 0.0, false, true).loads(kinematics(f), air(f), true).force.z(), 0.0);
}

// The small-angle strip theory of the textbook (Johnson, Helicopter Theory, section 5.2):
// F_z = (gamma/2)(U_T^2 theta - U_T U_P), F_y = -(gamma/2)(U_T U_P theta - U_P^2) -
// (gamma/2a) cd0 U_T^2, moment x_A c F_z + (gamma/2a) c cm0 U_T^2; in reverse flow
// (reverse_flow true) the mirrored plate: every term changes sign, the lift kept at the
// quarter chord as in forward flow.
TEST(SectionLoads, SmallAngleIsTheTextbookStripTheory) {
  const double xa = 0.1, cd0 = 0.012, cm0 = -0.01, g2 = kGamma / 2.0, q = kGamma / (2.0 * kA);
  const Flow cases[] = {{0.7, 0.04, 7 * kDeg, 0.0}, {-0.25, 0.02, 4 * kDeg, 0.0}};
  for (const auto& f : cases) {
    for (bool reverse_flow : {true, false}) {
      const auto L =
          model(xa, cd0, cm0, true, true, reverse_flow).loads(kinematics(f), air(f), true);
      const double s = (reverse_flow && f.ut < 0.0) ? -1.0 : 1.0;
      const double fz = s * g2 * (f.ut * f.ut * f.theta - f.ut * f.up);
      const double fy = -s * g2 * (f.ut * f.up * f.theta - f.up * f.up) - s * q * cd0 * f.ut * f.ut;
      const double m = xa * kChord * fz + s * q * kChord * cm0 * f.ut * f.ut;
      EXPECT_NEAR(L.force.z(), fz, 1e-15) << f.ut << " " << reverse_flow;
      EXPECT_NEAR(L.force.y(), fy, 1e-15) << f.ut << " " << reverse_flow;
      EXPECT_NEAR(L.moment, m, 1e-16) << f.ut << " " << reverse_flow;
    }
  }
}

// Outboard of the tip-loss radius only the profile drag acts, along the wind.
TEST(SectionLoads, NonLiftingSectionCarriesDragOnly) {
  const Flow f{0.9, 0.03, 6 * kDeg, 0.3};
  const auto L = model(0.0, 0.01, 0.02, false, true).loads(kinematics(f), air(f), false);
  const double q = kGamma / (2.0 * kA), U = std::hypot(f.ut, f.up);
  EXPECT_NEAR(L.force.y(), -q * 0.01 * U * f.ut, 1e-15);
  EXPECT_NEAR(L.force.z(), -q * 0.01 * U * f.up, 1e-15);
  EXPECT_NEAR(L.moment, 0.0, 1e-15);
}

}  // namespace
}  // namespace rotorsweep::test
