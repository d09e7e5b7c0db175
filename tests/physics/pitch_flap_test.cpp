/// Pitch-flap dynamics of the rigid blade in hover against Johnson (Helicopter Theory 1980,
/// ch. 12 and Rotorcraft Aeromechanics 2013, ch. 16; REFERENCE section 10): the delta-3 flap
/// frequency, and the flutter and divergence of a blade with cg and aerodynamic-center offsets.
///
/// Validation: the test writes the textbook equations, linearizes them itself and compares
/// the engine's (small-angle, quasi-steady) exponents with their eigenvalues.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "tests/physics/JobFixture.hpp"

namespace rotorsweep::test {
namespace {

constexpr double kPi = std::numbers::pi;

// Pitch-flap coupling K_P = tan(delta3) adds the aerodynamic spring (gamma/8) K_P to the flap
// equation (Johnson 1980, 12.1): beta'' + C beta' + (p^2 + (gamma/8) K_P) beta = 0. The
// engine's lift also sees the pitch rate theta' = -K_P beta' at the three-quarter chord,
// d = c/2 behind the axis (Greenberg; issue 8 item 3 asks for a switch), which adds
// (gamma/2) (d/3) K_P to the damping: C = (gamma/8)(1 + 4 d K_P / 3). So
// s = -C/2 +- i sqrt(p^2 + gamma K_P / 8 - C^2/4). The pitch inertia the coupling drags along
// (K_P^2 I_f) is made negligible with k_m = 1e-3 chord (I_f = 9e-12).
TEST(Delta3, FlapFrequencyWithPitchFlapCoupling) {
  for (double kp : {-0.5, 0.0, 0.4, 1.0}) {  // delta3 from -27 to 45 deg
    for (double p : {1.0, 1.15}) {
      const double gamma = 8.0;
      auto j = textbook_flap_job(gamma, p, 0.0);
      j["rotor"]["blade"]["pitch_flap_coupling"] = kp;
      j["rotor"]["blade"]["pitch_radius_of_gyration_chord"] = 1e-3;
      j["numerics"]["stability_method"] = "eigen";
      const auto r = run_ok(j);
      const auto m = mode(r, "flap1");
      const double d = 0.5 * kPi * 0.07 / 4;  // half the chord (sigma 0.07, 4 blades)
      const double damping = gamma / 8.0 * (1.0 + 4.0 * d * kp / 3.0);
      const double sigma = -damping / 2.0;
      const double omega = std::sqrt(p * p + gamma * kp / 8.0 - sigma * sigma);
      EXPECT_NEAR(m.at("sigma").get<double>(), sigma, 1e-7) << "K_P " << kp << " p " << p;
      EXPECT_NEAR(m.at("frequency_per_rev").get<double>(), omega, 1e-7)
          << "K_P " << kp << " p " << p;
    }
  }
}

struct PitchFlapCase {
  double gamma = 8.0, p_beta = 1.1, nu_theta = 4.0;
  double x_I = 0.0, x_A = 0.0, k_m = 0.3;  // over the chord, positive toward the LE
  double chord = kPi * 0.1 / 4;            // sigma 0.1, 4 blades
};

/// Johnson's rigid pitch-flap blade in hover (zero offset, uniform mass, I_beta = 1, zero
/// collective and inflow so the equilibrium is beta = theta = 0):
///   beta'' + p^2 beta + I_x (theta'' + theta) = gamma M_beta
///   I_f (theta'' + nu_theta^2 theta) + I_x (beta'' + beta) = gamma M_theta
/// with I_x = int m r x_I c dr = 1.5 x_I c, I_f = 3 k_m^2 c^2, and quasi-steady lift at the
/// feathering axis with the pitch rate at the three-quarter chord (d = (1/2 - x_A) c behind
/// the axis): gamma M_beta = (gamma/2)(theta/4 - beta'/4 + d theta'/3),
/// gamma M_theta = (gamma/2) x_A c (theta/3 - beta'/3 + d theta'/2).
std::vector<std::complex<double>> pitch_flap_eigenvalues(const PitchFlapCase& k) {
  const double c = k.chord, g = k.gamma;
  const double Ix = 1.5 * k.x_I * c, If = 3.0 * k.k_m * k.k_m * c * c;
  const double d = (0.5 - k.x_A) * c, xa = k.x_A * c;
  Eigen::Matrix2d M, K, C;
  M << 1.0, Ix, Ix, If;
  K << k.p_beta * k.p_beta, Ix - g / 8.0, Ix, If * k.nu_theta * k.nu_theta - g / 2.0 * xa / 3.0;
  C << g / 8.0, -g / 2.0 * d / 3.0, g / 2.0 * xa / 3.0, -g / 2.0 * xa * d / 2.0;
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A.topRightCorner<2, 2>().setIdentity();
  A.bottomLeftCorner<2, 2>() = -M.inverse() * K;
  A.bottomRightCorner<2, 2>() = -M.inverse() * C;
  const Eigen::Vector4cd ev = A.eigenvalues();
  std::vector<std::complex<double>> out;
  for (int i = 0; i < 4; ++i)
    if (ev(i).imag() >= 0) out.push_back(ev(i));
  return out;
}

nlohmann::json pitch_flap_job(const PitchFlapCase& k) {
  return {{"schema", "rotorsweep.job/1"},
          {"analysis", "damping"},
          {"rotor",
           {{"blades", 4},
            {"solidity", 0.1},
            {"lock_number", k.gamma},
            {"blade",
             {{"model", "rigid"},
              {"dofs", {"flap", "torsion"}},
              {"flap_frequency_per_rev", k.p_beta},
              {"torsion_frequency_per_rev", k.nu_theta},
              {"cg_offset_chord", k.x_I},
              {"ac_offset_chord", k.x_A},
              {"pitch_radius_of_gyration_chord", k.k_m}}},
            {"airfoil", {{"cd0", 0.0}}}}},
          {"aero", {{"model", "quasi_steady"}, {"small_angle", true}, {"reverse_flow", false}}},
          {"inflow", {{"model", "constant"}, {"lambda", 0.0}}},
          {"condition", {{"advance_ratio", 0.0}}},
          {"trim", {{"type", "fixed_controls"}, {"controls_deg", {{"theta0", 0.0}}}}},
          {"numerics", {{"stability_method", "eigen"}}}};
}

/// Every engine exponent (sigma, frequency >= 0) matched to the nearest reference one.
void expect_same_exponents(const nlohmann::json& r, const std::vector<std::complex<double>>& ref,
                           double tol, const char* what) {
  for (const auto& m : r.at("damping").at("modes")) {
    const std::complex<double> e(m.at("sigma").get<double>(),
                                 std::abs(m.at("frequency_per_rev").get<double>()));
    std::complex<double> best = ref.front();
    for (const auto& s : ref)
      if (std::abs(s - e) < std::abs(best - e)) best = s;
    EXPECT_NEAR(e.real(), best.real(), tol) << what << " " << m.dump();
    EXPECT_NEAR(e.imag(), best.imag(), tol) << what << " " << m.dump();
  }
}

double max_sigma(const std::vector<std::complex<double>>& ev) {
  double s = -1e9;
  for (const auto& e : ev) s = std::max(s, e.real());
  return s;
}

/// Largest exponent of the non-oscillatory modes (-1e9 when there are none).
double max_real_mode(const std::vector<std::complex<double>>& ev) {
  double s = -1e9;
  for (const auto& e : ev)
    if (std::abs(e.imag()) < 1e-9) s = std::max(s, e.real());
  return s;
}

// Divergence (Johnson): the static determinant vanishes at
//   nu_theta^2 = [gamma x_A c / 6 + I_x (I_x - gamma/8) / p^2] / I_f,
// below which a real exponent is positive. The engine's exponents equal the textbook
// equations' on both sides (1 % from the boundary) and its real exponent changes sign there.
// (With the cg behind the aerodynamic center the blade also flutters above the boundary.)
TEST(PitchFlap, DivergenceBoundary) {
  for (double x_I : {0.0, 0.05}) {
    PitchFlapCase k;
    k.x_A = 0.2;
    k.x_I = x_I;
    const double c = k.chord, Ix = 1.5 * k.x_I * c, If = 3.0 * k.k_m * k.k_m * c * c;
    const double nu2 =
        (k.gamma * k.x_A * c / 6.0 + Ix * (Ix - k.gamma / 8.0) / (k.p_beta * k.p_beta)) / If;
    ASSERT_GT(nu2, 1.0);
    for (double f : {0.99, 1.01}) {
      k.nu_theta = std::sqrt(nu2) * f;
      const auto ref = pitch_flap_eigenvalues(k);
      const auto r = run_ok(pitch_flap_job(k));
      expect_same_exponents(r, ref, 1e-6, "divergence");
      std::vector<std::complex<double>> engine;
      for (const auto& m : r.at("damping").at("modes"))
        engine.emplace_back(m.at("sigma").get<double>(), m.at("frequency_per_rev").get<double>());
      if (f < 1.0) {
        EXPECT_GT(max_real_mode(engine), 1e-4) << "x_I " << x_I;
        EXPECT_GT(max_real_mode(ref), 1e-4);
      } else {
        EXPECT_LT(max_real_mode(engine), -1e-4) << "x_I " << x_I;
        EXPECT_LT(max_real_mode(ref), -1e-4);
      }
    }
  }
}

// Flutter (Johnson): without apparent mass the boundary lies near x_I = x_A; a cg behind the
// aerodynamic center flutters. Sweeping the cg through x_A = 0, the engine's exponents equal
// the textbook equations' and the torsion pair changes from damped to growing.
TEST(PitchFlap, FlutterWithCgBehindTheAerodynamicCenter) {
  bool stable = false, flutter = false;
  for (double x_I : {0.1, 0.02, -0.02, -0.1, -0.2}) {
    PitchFlapCase k;
    k.x_I = x_I;
    k.nu_theta = 2.0;
    const auto ref = pitch_flap_eigenvalues(k);
    const auto r = run_ok(pitch_flap_job(k));
    expect_same_exponents(r, ref, 1e-6, "flutter");
    const double s = max_sigma(ref);
    if (x_I > 0.0) {
      EXPECT_LT(s, 0.0) << "x_I " << x_I;
      stable = true;
    }
    if (x_I < -0.05 && s > 0.0) flutter = true;
  }
  EXPECT_TRUE(stable);
  EXPECT_TRUE(flutter);
}

}  // namespace
}  // namespace rotorsweep::test
