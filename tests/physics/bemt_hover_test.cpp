/// Hover thrust and torque with twist, root cutout and tip loss against blade-element
/// momentum theory computed here (validation: Johnson, Helicopter Theory, 1980, sections
/// 2.4 and 2.6; Leishman, Principles of Helicopter Aerodynamics, section 3.2): blade elements
///   dCT = (sigma / 2) U^2 (c_l cos phi - c_d sin phi) dr,
///   dCQ = (sigma / 2) U^2 (c_l sin phi + c_d cos phi) r dr,
/// c_l = a (theta - phi) from the root cutout r0 to the tip-loss radius B, c_l = 0 outboard
/// of B (profile drag only), theta = theta0 + theta_tw r, phi = atan(lambda / r), and the
/// inflow uniform from momentum theory over the whole disk, lambda = sqrt(CT / 2) (the engine's
/// `uniform` inflow: the tip loss removes lift, not momentum area).
/// Small angles (phi ~ lambda / r, U ~ r): dCT = (sigma a / 2)(theta r^2 - lambda r) dr and
/// CQ = CT lambda + sigma cd0 (1 - r0^4) / 8 exactly.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "tests/physics/JobFixture.hpp"

namespace rotorsweep::test {
namespace {

constexpr double kPi = std::numbers::pi, kDeg = kPi / 180.0;
constexpr double kSigma = 0.08, kA = 2 * kPi, kCd0 = 0.011, kTwist = -10 * kDeg, kR0 = 0.15,
                 kB = 0.97, kCT = 0.006;

nlohmann::json hover_job(bool small) {
  nlohmann::json j = textbook_flap_job(6.0, 1.1, 0.0);
  j["analysis"] = "response";
  j["rotor"]["solidity"] = kSigma;
  j["rotor"]["twist_deg"] = kTwist / kDeg;
  j["rotor"]["root_cutout"] = kR0;
  j["rotor"]["tip_loss"] = kB;
  j["rotor"]["airfoil"]["cd0"] = kCd0;
  j["aero"]["small_angle"] = small;
  j["aero"]["stations"] = 24;
  j["inflow"] = {{"model", "uniform"}};
  j["condition"]["CT"] = kCT;
  // The residual acceleration of an equilibrium met to the trim tolerance reaches the hub
  // through the inertial force (force summation): about 0.13 x residual in CT. A tolerance of
  // 1e-12 (residual ~1e-13) puts that below the comparisons' 1e-11.
  j["trim"] = {{"type", "wind_tunnel"}, {"tolerance", 1e-12}};
  return j;
}

/// Gauss-Legendre nodes and weights on [lo, hi] (Golub-Welsch).
void gauss(int n, double lo, double hi, Eigen::VectorXd& x, Eigen::VectorXd& w) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
  for (int i = 1; i < n; ++i) J(i, i - 1) = J(i - 1, i) = i / std::sqrt(4.0 * i * i - 1.0);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(J);
  x = 0.5 * (hi - lo) * (es.eigenvalues().array() + 1.0) + lo;
  w = (hi - lo) * es.eigenvectors().row(0).transpose().array().square();
}

struct Bemt {
  double CT = 0.0, CQ = 0.0;
};

/// Exact blade elements on a blade coned by beta0 (its sections at r cos beta0 from the
/// shaft see U_T = r cos beta0 and U_P = lambda cos beta0, their force normal to the span
/// reaches the shaft axis times cos beta0; phi itself does not change).
Bemt exact_bemt(double theta0, double lambda, double beta0) {
  Bemt out;
  const double cb = std::cos(beta0);
  for (int part = 0; part < 2; ++part) {
    Eigen::VectorXd x, w;
    gauss(60, part == 0 ? kR0 : kB, part == 0 ? kB : 1.0, x, w);
    for (int i = 0; i < x.size(); ++i) {
      const double r = x[i], phi = std::atan2(lambda, r);
      const double U2 = (r * r + lambda * lambda) * cb * cb;
      const double cl = part == 0 ? kA * (theta0 + kTwist * r - phi) : 0.0;
      out.CT += w[i] * 0.5 * kSigma * U2 * (cl * std::cos(phi) - kCd0 * std::sin(phi)) * cb;
      out.CQ += w[i] * 0.5 * kSigma * U2 * (cl * std::sin(phi) + kCd0 * std::cos(phi)) * r * cb;
    }
  }
  return out;
}

// Small-angle model (the textbook strip theory): closed-form integrals of the blade-element
// forms, evaluated at the engine's collective and inflow. The blade elements must give the
// engine's CT and CP to roundoff (24 Gauss points integrate these polynomials exactly) and
// the trim residual (below): 1e-12. The momentum and thrust equations are trim residuals met
// to the trim tolerance (1e-12), which bounds lambda - sqrt(CT / 2) and CT - target.
TEST(BemtHover, SmallAngleTwistCutoutTipLoss) {
  const auto r = run_ok(hover_job(true));
  const auto& t = r.at("trim");
  const double CT = t.at("CT").get<double>(), lambda = t.at("lambda_mean").get<double>();
  const double th0 = t.at("controls_deg").at("theta0").get<double>() * kDeg;
  const double ct =
      0.5 * kSigma * kA *
      (th0 * (std::pow(kB, 3) - std::pow(kR0, 3)) / 3.0 +
       kTwist * (std::pow(kB, 4) - std::pow(kR0, 4)) / 4.0 - lambda * (kB * kB - kR0 * kR0) / 2.0);
  EXPECT_NEAR(CT, ct, 1e-12);
  const double CQ = CT * lambda + kSigma * kCd0 * (1.0 - std::pow(kR0, 4)) / 8.0;
  EXPECT_NEAR(t.at("CP").get<double>(), CQ, 1e-12);
  // The hub torque of the response (force summation through the small-angle model's root
  // loads, which equal the generalized forces of its second-order equations) differs from the
  // first-order blade-element torque by terms of fourth order in the angles: the torque is
  // already second order (drag and lift times inflow angle), and the coning enters it at
  // O(beta0^2) relative. Bound: beta0^2 CQ (measured 1.2e-3 CQ at beta0 = 3.6 deg).
  const double beta0 = t.at("flapping_deg").at("beta0").get<double>() * kDeg;
  EXPECT_NEAR(r.at("response").at("hub_loads").at("CQ").at("mean").get<double>(), CQ,
              beta0 * beta0 * CQ);
  EXPECT_NEAR(CT, kCT, 1e-11);
  EXPECT_NEAR(lambda, std::sqrt(CT / 2.0), 1e-11);
}

// Exact kinematics: blade elements with phi = atan(lambda / r), lift normal to the resultant
// and the blade's coning, integrated by 60-point Gauss-Legendre quadrature (converged to
// roundoff) at the engine's collective, inflow and coning (the coning enters only through
// cos beta0). The engine's lift function departs from a alpha by (2 alpha / pi)^8 < 1e-8 here
// (|alpha| < 9 deg) and its 24 Gauss stations integrate atan(lambda / r), whose
// singularities r = +- i lambda lie outside the Bernstein ellipse of [r0, B] with rho ~ 2.3
// (error ~ rho^-48 ~ 1e-17): 1e-11 absolute (CT ~ 6e-3, CP ~ 4e-4) covers the trim
// residual's share (see hover_job).
TEST(BemtHover, ExactKinematicsTwistCutoutTipLoss) {
  const auto r = run_ok(hover_job(false));
  const auto& t = r.at("trim");
  const double CT = t.at("CT").get<double>(), lambda = t.at("lambda_mean").get<double>();
  const double th0 = t.at("controls_deg").at("theta0").get<double>() * kDeg;
  const double beta0 = t.at("flapping_deg").at("beta0").get<double>() * kDeg;
  const Bemt ref = exact_bemt(th0, lambda, beta0);
  EXPECT_NEAR(CT, ref.CT, 1e-11);
  EXPECT_NEAR(t.at("CP").get<double>(), ref.CQ, 1e-11);
  EXPECT_NEAR(CT, kCT, 1e-11);
  EXPECT_NEAR(lambda, std::sqrt(CT / 2.0), 1e-11);
  // The small-angle collective differs by the second-order terms in phi: per element
  // c_l cos phi - c_d sin phi and U^2 = r^2 + lambda^2 change the thrust by ~ phi^2 / 2 of
  // its size and the angle by phi^3 / 3, together ~ (lambda / 0.75)^2 = 0.5 % of theta0
  // (0.09 deg here): small but resolved, and within twice that estimate.
  const double small =
      run_ok(hover_job(true)).at("trim").at("controls_deg").at("theta0").get<double>();
  const double d = std::abs(small - th0 / kDeg);
  const double estimate = std::pow(lambda / 0.75, 2) * th0 / kDeg;
  EXPECT_GT(d, 1e-3 * estimate);
  EXPECT_LT(d, 2.0 * estimate);
}

}  // namespace
}  // namespace rotorsweep::test
