/// Hover flap-lag stability of a hingeless blade against Ormiston and Hodges (1972) and
/// Johnson (Helicopter Theory ch. 12; Rotorcraft Aeromechanics ch. 16), REFERENCE section 10.
///
/// Validation: the test writes Ormiston-Hodges' equations itself, finds their equilibrium,
/// linearizes them by hand and takes the eigenvalues; the engine's `small_angle` model must
/// reproduce them, including the classic lag instability of a blade with p_zeta = p_beta.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "engine/core/GaussLegendre.hpp"
#include "tests/physics/JobFixture.hpp"

namespace rotorsweep::test {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kLiftSlope = 2.0 * kPi;  // the engine's default

struct HoverCase {
  double gamma = 5.0, p_beta = 1.15, p_zeta = 1.15, R = 0.0, theta_deg = 15.0;
  double lambda = 0.0842, cd0 = 0.0;
};

/// Ormiston-Hodges' stiffness: hub flexibility (1 - R) D^-1 in series with the blade's,
/// R T^T D^-1 T with T the rotation of the principal bending axes by theta (their eq. for
/// the elastic coupling parameter R), inverted numerically here. D = diag(p_beta^2 - 1,
/// p_zeta^2); u = (beta, zeta) with zeta positive lagging, so that for R = 1 the flap spring
/// acts along beta cos(theta) + zeta sin(theta).
Eigen::Matrix2d oh_stiffness(double kb, double kz, double R, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Eigen::Matrix2d T, Dinv;
  T << c, s, -s, c;
  Dinv << 1.0 / kb, 0.0, 0.0, 1.0 / kz;
  const Eigen::Matrix2d C = (1.0 - R) * Dinv + R * T.transpose() * Dinv * T;
  return C.inverse();
}

/// Eigenvalues (per rev) of the perturbation equations of REFERENCE section 10 about their
/// equilibrium, linearized by hand:
///   beta'' + beta (1 - 2 zeta') + [K u]_0 = gamma/a int r F_n dr
///   zeta'' + 2 beta beta'       + [K u]_1 = gamma/a int r F_d dr
///   U_T = r (1 - zeta'), U_P = lambda + r beta',
///   F_n = (a/2)(U_T^2 theta - U_P U_T), F_d = (a/2)(U_P U_T theta - U_P^2) + (cd0/2) U_T^2.
std::vector<std::complex<double>> oh_eigenvalues(const HoverCase& h, double* beta0 = nullptr) {
  const double g = h.gamma, th = h.theta_deg * kPi / 180.0, lam = h.lambda;
  const Eigen::Matrix2d K = oh_stiffness(h.p_beta * h.p_beta - 1.0, h.p_zeta * h.p_zeta, h.R, th);
  Eigen::Matrix2d S = K;
  S(0, 0) += 1.0;  // centrifugal flap stiffness
  // Equilibrium: the steady aerodynamic moments do not depend on (beta0, zeta0).
  const Eigen::Vector2d rhs(g / 2 * (th / 4 - lam / 3),
                            g / 2 * (lam * th / 3 - lam * lam / 2) + g * h.cd0 / (8 * kLiftSlope));
  const Eigen::Vector2d u0 = S.lu().solve(rhs);
  const double b0 = u0(0);
  if (beta0) *beta0 = b0;
  // Perturbations: dU_T = -r dzeta', dU_P = r dbeta'.
  Eigen::Matrix2d C;
  C(0, 0) = -g / 8;                                    // flap aerodynamic damping
  C(0, 1) = 2 * b0 + g / 2 * (-th / 2 + lam / 3);      // Coriolis + lift change with U_T
  C(1, 0) = -2 * b0 + g / 2 * (th / 4 - 2 * lam / 3);  // Coriolis + induced drag change
  C(1, 1) = -g / 2 * th * lam / 3 - g * h.cd0 / (4 * kLiftSlope);  // lag aerodynamic damping
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A.topRightCorner<2, 2>().setIdentity();
  A.bottomLeftCorner<2, 2>() = -S;
  A.bottomRightCorner<2, 2>() = C;
  const Eigen::Vector4cd ev = A.eigenvalues();
  std::vector<std::complex<double>> out;
  for (int i = 0; i < 4; ++i)
    if (ev(i).imag() > 0) out.push_back(ev(i));
  return out;
}

nlohmann::json hover_job(const HoverCase& h, bool small_angle) {
  return {
      {"schema", "rotorsweep.job/1"},
      {"analysis", "damping"},
      {"rotor",
       {{"blades", 4},
        {"solidity", 0.1},
        {"lock_number", h.gamma},
        {"blade",
         {{"model", "rigid"},
          {"dofs", {"flap", "lag"}},
          {"flap_frequency_per_rev", h.p_beta},
          {"lag_frequency_per_rev", h.p_zeta},
          {"flap_lag_coupling", h.R},
          // OH's blade is a line mass: a chordwise radius of gyration of 1e-3 chord
          // changes the lag inertia by 3 (k_m c)^2 = 2e-8.
          {"pitch_radius_of_gyration_chord", 1e-3}}},
        {"airfoil", {{"cd0", h.cd0}}}}},
      {"aero", {{"model", "quasi_steady"}, {"small_angle", small_angle}, {"reverse_flow", false}}},
      {"inflow", {{"model", "constant"}, {"lambda", h.lambda}}},
      {"condition", {{"advance_ratio", 0.0}}},
      {"trim", {{"type", "fixed_controls"}, {"controls_deg", {{"theta0", h.theta_deg}}}}},
      {"numerics", {{"stability_method", "eigen"}}}};
}

/// The engine's exponent nearest to s (modes matched by eigenvalue, not by label).
std::complex<double> nearest_mode(const nlohmann::json& r, std::complex<double> s) {
  std::complex<double> best(1e9, 1e9);
  for (const auto& m : r.at("damping").at("modes")) {
    const std::complex<double> e(m.at("sigma").get<double>(),
                                 m.at("frequency_per_rev").get<double>());
    if (std::abs(e - s) < std::abs(best - s)) best = e;
  }
  return best;
}

// The classic hingeless case (REFERENCE 10; issue 8 item 1): gamma 5, p_beta = p_zeta = 1.15,
// R = 0, theta0 15 deg, lambda 0.0842, cd0 0.01: Ormiston-Hodges' equations give a weakly unstable
// lag mode, sigma_lag ~ +0.0007. The engine's small-angle model is those equations (a Taylor
// polynomial of second order in the blade angles, U_T and U_P to first order), so the
// exponents agree to the finite-difference Jacobian's error (fd_eps 1e-5: ~1e-8 here).
TEST(FlapLagHover, SmallAngleReproducesOrmistonHodgesLagInstability) {
  HoverCase h;
  h.cd0 = 0.01;
  double b0 = 0.0;
  const auto ref = oh_eigenvalues(h, &b0);
  ASSERT_EQ(ref.size(), 2u);
  // The published point: the lag mode (the lightly damped one) is unstable, sigma ~ +0.0007.
  const auto lag = std::abs(ref[0].real()) < std::abs(ref[1].real()) ? ref[0] : ref[1];
  EXPECT_NEAR(lag.real(), 0.0007, 0.00005);  // the published digit (0.000726 here)
  const auto r = run_ok(hover_job(h, true));
  for (const auto& s : ref) {
    const auto e = nearest_mode(r, s);
    EXPECT_NEAR(e.real(), s.real(), 1e-6) << s;
    EXPECT_NEAR(e.imag(), s.imag(), 1e-6) << s;
  }
}

// The same equations over collective, lag frequency and the three spring arrangements,
// including Ormiston-Hodges' springs in series (R = 0.5), and profile drag. REFERENCE 10:
// issue 8 item 8: at R = 0.5 the engine's former rotation of the springs by R theta is not
// Ormiston-Hodges' series springs (R = 0.5, theta0 14 deg: lag -0.00412 at 1.316/rev against
// their -0.00513 at 1.278/rev); R = 0 and 1 agree either way.
TEST(FlapLagHover, SmallAngleMatchesOrmistonHodgesOverAGrid) {
  for (double R : {0.0, 0.5, 1.0}) {
    for (double pz : {0.7, 1.15, 1.4}) {
      for (double th : {5.0, 14.0}) {
        HoverCase h;
        h.R = R;
        h.p_zeta = pz;
        h.theta_deg = th;
        h.cd0 = 0.01;
        const auto ref = oh_eigenvalues(h);
        const auto r = run_ok(hover_job(h, true));
        for (const auto& s : ref) {
          const auto e = nearest_mode(r, s);
          EXPECT_NEAR(e.real(), s.real(), 1e-6) << "R " << R << " pz " << pz << " th " << th << s;
          EXPECT_NEAR(e.imag(), s.imag(), 1e-6) << "R " << R << " pz " << pz << " th " << th << s;
        }
      }
    }
  }
}

/// The exact model's equations for the centrally hinged line-mass blade, written here from
/// Lagrange's equations (T = (1/2) int m |p' + z x p|^2, p = r (cos b cos z, -sin z,
/// sin b cos z) for the flap-then-lag hinge sequence):
///   flap: b'' cz^2 - 2 b' z' cz sz - sb z' (cz^2 - sz^2 + 1) + sb cb cz^2 + [K u]_0 = Q_b
///   lag:  z'' + sb b' + b'^2 cz sz + sb b' (cz^2 - sz^2) - sb^2 sz cz + [K u]_1 = Q_z
/// and the engine's documented exact strip theory (engine/DESIGN.md): section frame
/// Ry(-b) Rz(-z) Rx(theta), U_T and U_P from the relative air velocity in it (radial
/// component ignored), angle of attack atan(U_P34 / U_T) with the pitch rate b' sin z at the
/// three-quarter chord, lift a g(alpha) (g = alpha [1 - (2 alpha / pi)^8]) normal to the
/// relative flow, drag cd0 along it; Q = int (dp/da) . F dr. Linearized here by central
/// differences about the equilibrium found by Newton.
std::vector<std::complex<double>> exact_eigenvalues(const HoverCase& h, int stations) {
  const double g = h.gamma, th = h.theta_deg * kPi / 180.0, lam = h.lambda;
  const double chord = kPi * 0.1 / 4, d34 = 0.5 * chord, qfac = g / (2 * kLiftSlope);
  const Eigen::Matrix2d K = oh_stiffness(h.p_beta * h.p_beta - 1.0, h.p_zeta * h.p_zeta, h.R, th);
  const GaussRule rule = gauss_legendre(stations, 0.0, 1.0);
  auto accel = [&](const Eigen::Vector4d& x) {
    const double b = x(0), z = x(1), bd = x(2), zd = x(3);
    const double sb = std::sin(b), cb = std::cos(b), sz = std::sin(z), cz = std::cos(z);
    const Eigen::Matrix3d BZ = (Eigen::AngleAxisd(-b, Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(-z, Eigen::Vector3d::UnitZ()))
                                   .toRotationMatrix();
    const Eigen::Matrix3d S =
        BZ * Eigen::AngleAxisd(th, Eigen::Vector3d::UnitX()).toRotationMatrix();
    Eigen::Vector2d Q(0, 0);
    for (int i = 0; i < stations; ++i) {
      const double r = rule.nodes[i];
      const Eigen::Vector3d p = r * Eigen::Vector3d(cb * cz, -sz, sb * cz);
      const Eigen::Vector3d pb = r * Eigen::Vector3d(-sb * cz, 0, cb * cz);
      const Eigen::Vector3d pz = r * Eigen::Vector3d(-cb * sz, -cz, -sb * sz);
      const Eigen::Vector3d v = pb * bd + pz * zd;
      const Eigen::Vector3d w = Eigen::Vector3d(0, 0, -lam) - v - Eigen::Vector3d::UnitZ().cross(p);
      const double ut = -S.col(1).dot(w), up = -S.col(2).dot(w);
      const double up34 = up - bd * sz * d34;
      const double alpha = std::atan2(-up34, ut);
      const double t = 2 * alpha / kPi;
      const double cl = kLiftSlope * alpha * (1 - std::pow(t, 8));
      const double speed = std::hypot(ut, up);
      const double fy = qfac * speed * (-cl * up - h.cd0 * ut);
      const double fz = qfac * speed * (cl * ut - h.cd0 * up);
      const Eigen::Vector3d F = S.col(1) * fy + S.col(2) * fz;
      Q += rule.weights[i] * Eigen::Vector2d(pb.dot(F), pz.dot(F));
    }
    const Eigen::Vector2d Ku = K * Eigen::Vector2d(b, z);
    const double flap =
        -2 * bd * zd * cz * sz - sb * zd * (cz * cz - sz * sz + 1) + sb * cb * cz * cz;
    const double lag =
        sb * bd + bd * bd * cz * sz + sb * bd * (cz * cz - sz * sz) - sb * sb * sz * cz;
    return Eigen::Vector2d((Q(0) - Ku(0) - flap) / (cz * cz), Q(1) - Ku(1) - lag);
  };
  auto rhs = [&](const Eigen::Vector4d& x) {
    const Eigen::Vector2d a = accel(x);
    return Eigen::Vector4d(x(2), x(3), a(0), a(1));
  };
  auto jacobian = [&](const Eigen::Vector4d& x) {
    Eigen::Matrix4d J;
    const double eps = 1e-6;
    for (int i = 0; i < 4; ++i) {
      Eigen::Vector4d a = x, c = x;
      a(i) += eps;
      c(i) -= eps;
      J.col(i) = (rhs(a) - rhs(c)) / (2 * eps);
    }
    return J;
  };
  Eigen::Vector4d x = Eigen::Vector4d::Zero();
  for (int it = 0; it < 30; ++it) x -= jacobian(x).lu().solve(rhs(x));
  EXPECT_LT(rhs(x).norm(), 1e-13);
  const Eigen::Vector4cd ev = jacobian(x).eigenvalues();
  std::vector<std::complex<double>> out;
  for (int i = 0; i < 4; ++i)
    if (ev(i).imag() > 0) out.push_back(ev(i));
  return out;
}

// The full model against its own (exact) equations, written and linearized in the test: the
// classic point and a stiff-in-plane blade with R = 1. Same 24-point Gauss rule on both
// sides; the remaining difference is the engine's finite-difference Jacobian (~1e-8) and the
// 1e-3-chord radius of gyration (2e-8). At the classic point the exact model's lag mode is
// unstable too (issue 8: +0.0008 against Ormiston-Hodges' +0.0007).
TEST(FlapLagHover, FullModelMatchesItsExactEquations) {
  for (double R : {0.0, 1.0}) {
    HoverCase h;
    h.cd0 = 0.01;
    h.R = R;
    if (R == 1.0) h.p_zeta = 1.4;
    const auto ref = exact_eigenvalues(h, 24);
    ASSERT_EQ(ref.size(), 2u);
    auto j = hover_job(h, false);
    j["aero"]["stations"] = 24;
    const auto r = run_ok(j);
    for (const auto& s : ref) {
      const auto e = nearest_mode(r, s);
      EXPECT_NEAR(e.real(), s.real(), 1e-6) << "R " << R << " " << s;
      EXPECT_NEAR(e.imag(), s.imag(), 1e-6) << "R " << R << " " << s;
    }
    if (R == 0.0) {
      const auto lag = std::abs(ref[0].real()) < std::abs(ref[1].real()) ? ref[0] : ref[1];
      EXPECT_NEAR(lag.real(), 0.0008, 0.00005);  // issue 8's figure (0.000814 here)
    }
  }
}

}  // namespace
}  // namespace rotorsweep::test
