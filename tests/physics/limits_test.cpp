/// Limits and invariants a physicist checks: the centrifugal spring limit, conservative in-vacuo
/// dynamics, fixed-frame harmonics, linear range, quadrature convergence, determinism.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "engine/core/SpecError.hpp"
#include "engine/rotor/RotorModel.hpp"
#include "tests/physics/JobFixture.hpp"

namespace rotorsweep::test {
namespace {

// Spring sizing against closed forms: tests/physics/rigid_blade_test.cpp (SpringSizing,
// CentrifugalFrequency); the former check here, that each dof alone has its input
// frequency, held by construction.

// Centrifugal stiffening: a hinged blade with zero spring has nu_beta^2 = 1 + (3/2) e/(1-e)
// (uniform mass) and nu_zeta^2 = (3/2) e/(1-e); asking for less needs a negative spring,
// which is a spec error naming the field.
TEST(SpringSizing, FrequencyBelowCentrifugalIsASpecError) {
  const double e = 0.05;
  auto j = modes_job({"flap"}, e);
  j["rotor"]["blade"]["flap_frequency_per_rev"] = std::sqrt(1.0 + 1.5 * e / (1 - e)) + 1e-9;
  EXPECT_NO_THROW(jobs::validate_job(j));
  j["rotor"]["blade"]["flap_frequency_per_rev"] = std::sqrt(1.0 + 1.5 * e / (1 - e)) - 1e-6;
  try {
    jobs::validate_job(j);
    FAIL() << "expected SpecError";
  } catch (const SpecError& err) {
    EXPECT_EQ(err.pointer(), "/rotor/blade/flap_frequency_per_rev");
  }
  auto l = modes_job({"lag"}, e);
  // (the chordwise mass distribution changes the lag value by ~ k_m^2 c^2 ~ 1e-4)
  l["rotor"]["blade"]["lag_frequency_per_rev"] = std::sqrt(1.5 * e / (1 - e)) - 1e-2;
  EXPECT_THROW(jobs::validate_job(l), SpecError);
}

// In vacuo, undamped, the rotating blade is a conservative gyroscopic system: every
// exponent is purely imaginary even with chordwise cg offset coupling flap, lag and torsion.
TEST(Energy, InVacuoCoupledModesAreUndamped) {
  auto j = modes_job({"flap", "lag", "torsion"}, 0.04);
  j["rotor"]["blade"]["cg_offset_chord"] = 0.1;
  j["rotor"]["blade"]["pitch_radius_of_gyration_chord"] = 0.3;
  j["rotor"]["precone_deg"] = 2.5;
  const auto r = run_ok(j);
  ASSERT_EQ(r.at("modes").size(), 3u);
  for (const auto& m : r.at("modes")) {
    EXPECT_NEAR(m.at("sigma").get<double>(), 0.0, 1e-8) << m.dump();
    EXPECT_GT(m.at("frequency_per_rev").get<double>(), 0.1);
  }
}

// Fixed-frame hub loads from the blade root loads (Johnson, Helicopter Theory, section
// 12.1): blade m sits at psi_m = psi + 2 pi m / N and carries the reference blade's rotating
// root loads at psi_m; the hub sums R(psi_m) f(psi_m) with R the rotation about the shaft
// (x aft, y advancing side), so with the rotating harmonics f = sum (f_nc cos n psi + f_ns
// sin n psi) the fixed-frame harmonic kN gets N f_kN of the vertical force and torque and
// (N/2)(f_(kN-1) +- f_(kN+1)) combinations of the in-plane ones; other harmonics cancel.
// Coefficients: (forces over I_beta Omega^2 / R) x a sigma / (gamma N) per blade. The test
// writes that transfer out from the result's own rotating root-load harmonics and compares
// every fixed-frame harmonic 0..8 of CT, CH, CY, CMx, CMy, CQ: phasing, rotation sense, axis
// and sign conventions and normalisation all enter. Both harmonic sets come from the same
// 72 samples (N divides 72), on which the product-to-sum identities are exact, so the
// agreement is to roundoff (1e-14 of the largest load).
TEST(HubLoads, FixedFrameHarmonicsAreTheRotatingOnesTransferred) {
  auto j = load_example("soft_inplane_mu03.job.json");
  j["analysis"] = "response";
  j["numerics"]["harmonics"] = 12;  // rotating harmonics up to 9 feed fixed ones up to 8
  const auto r = run_ok(j);
  const auto& rotor = j.at("rotor");
  const int N = rotor.at("blades").get<int>();
  const double scale = rotor.at("airfoil").at("lift_slope").get<double>() *
                       rotor.at("solidity").get<double>() /
                       (rotor.at("lock_number").get<double>() * N);  // a sigma / (gamma N)
  const auto& root = r.at("response").at("root_loads");
  const auto& hub = r.at("response").at("hub_loads");
  // Rotating harmonic n of a root component as a complex number c_n = f_nc - i f_ns (n > 0),
  // c_0 = 2 f_0, so that f = Re sum_n c_n e^{i n psi} / (1 + [n == 0]).
  auto rot = [&](const char* c, int n) -> std::complex<double> {
    if (n == 0) return 2.0 * root.at(c).at("mean").get<double>();
    const int a = std::abs(n);
    const std::complex<double> cn(root.at(c).at("cos")[a - 1].get<double>(),
                                  -root.at(c).at("sin")[a - 1].get<double>());
    return n > 0 ? cn : std::conj(cn);
  };
  // With complex amplitudes C_n = c_n / 2 for n != 0 and C_0 = f_0 (two-sided),
  // sum_m f(psi_m) e^{+-i psi_m} has two-sided harmonic K = N sum over n = K -+ 1.
  auto two_sided = [&](const char* c, int n) { return 0.5 * rot(c, n); };
  auto fixed_xy = [&](const char* fx, const char* fy, int K, bool x) {
    // F_x = sum_m fx cos psi_m - fy sin psi_m, F_y = sum_m fx sin psi_m + fy cos psi_m;
    // cos psi = (e^{i psi} + e^{-i psi}) / 2, sin psi = (e^{i psi} - e^{-i psi}) / 2i.
    const std::complex<double> I(0.0, 1.0);
    std::complex<double> C = 0.0;
    const auto X = [&](int n) { return two_sided(fx, n); };
    const auto Y = [&](int n) { return two_sided(fy, n); };
    if (x)
      C = 0.5 * (X(K - 1) + X(K + 1)) - (Y(K - 1) - Y(K + 1)) / (2.0 * I);
    else
      C = (X(K - 1) - X(K + 1)) / (2.0 * I) + 0.5 * (Y(K - 1) + Y(K + 1));
    return std::complex<double>(K % N == 0 ? N : 0) * C;  // two-sided fixed-frame harmonic K
  };
  auto fixed_z = [&](const char* f, int K) {
    return std::complex<double>(K % N == 0 ? N : 0) * two_sided(f, K);
  };
  struct Map {
    const char* hub;
    const char* fx;
    const char* fy;
    int axis;     // 0 x, 1 y, 2 z
    double sign;  // CQ = -Mz
  } maps[] = {{"CH", "Fx", "Fy", 0, 1.0},  {"CY", "Fx", "Fy", 1, 1.0},  {"CT", "Fz", "", 2, 1.0},
              {"CMx", "Mx", "My", 0, 1.0}, {"CMy", "Mx", "My", 1, 1.0}, {"CQ", "Mz", "", 2, -1.0}};
  double largest = 0.0;
  for (const char* c : {"Fx", "Fy", "Fz", "Mx", "My", "Mz"})
    largest = std::max(largest, std::abs(root.at(c).at("mean").get<double>()) * scale * N);
  for (const auto& m : maps) {
    for (int K = 0; K <= 8; ++K) {
      const std::complex<double> C =
          m.sign * scale * (m.axis == 2 ? fixed_z(m.fx, K) : fixed_xy(m.fx, m.fy, K, m.axis == 0));
      // Back to one-sided: mean = C_0 (real), cos = 2 Re C_K, sin = -2 Im C_K.
      if (K == 0) {
        EXPECT_NEAR(hub.at(m.hub).at("mean").get<double>(), C.real(), 1e-14 * largest) << m.hub;
        continue;
      }
      EXPECT_NEAR(hub.at(m.hub).at("cos")[K - 1].get<double>(), 2.0 * C.real(), 1e-14 * largest)
          << m.hub << " harmonic " << K;
      EXPECT_NEAR(hub.at(m.hub).at("sin")[K - 1].get<double>(), -2.0 * C.imag(), 1e-14 * largest)
          << m.hub << " harmonic " << K;
    }
  }
  // The 4/rev vibratory loads are really there (the transfer is not checked on zeros only).
  EXPECT_GT(
      std::hypot(hub.at("CT").at("cos")[3].get<double>(), hub.at("CT").at("sin")[3].get<double>()),
      1e-7);
  // The sampled mean hub thrust (72 samples of force summation) equals the trimmed CT (an
  // exact azimuthal quadrature) to the aliasing error of the samples: the loads have a kink
  // where reverse flow begins, so their harmonics decay only as n^-2 (~1e-8 at n = 72;
  // measured 4.7e-9).
  EXPECT_NEAR(hub.at("CT").at("mean").get<double>(), r.at("trim").at("CT").get<double>(), 2e-8);
}

// Linear range: at small pitch and inflow the exact kinematics and the small-angle model give
// the same flap-lag-torsion exponents to second order in the angles, eps^2 with eps =
// max(theta0, beta0, lambda) ~ 0.012 here (theta0 0.6 deg), so eps^2 ~ 1.5e-4 relative: the
// frequencies (O(1)) to 1e-4 (measured <= 4e-5) and the flap damping (first order, gamma/16)
// to 1e-4 of itself (measured 2.4e-6). The lag and torsion damping are themselves of second
// order here (~1e-5: no drag, the a.c. on the feathering axis, no apparent mass), so the two
// models differ at the order of the value and they are not compared: any tolerance that
// passes would exceed the value.
TEST(LinearRange, SmallAngleAgreesWithExactAtSmallPitch) {
  auto j = load_example("soft_inplane_mu03.job.json");
  j["condition"]["advance_ratio"] = 0.2;
  j["condition"]["CT"] = 0.0005;  // theta0 ~ 0.6 deg
  j["rotor"]["airfoil"]["cd0"] = 0.0;
  auto s = j;
  s["aero"]["small_angle"] = true;
  const auto exact = run_ok(j), small = run_ok(s);
  for (const char* label : {"flap1", "lag1", "torsion1"}) {
    const auto a = mode(exact, label), b = mode(small, label);
    EXPECT_NEAR(a.at("frequency_per_rev").get<double>(), b.at("frequency_per_rev").get<double>(),
                1e-4)
        << label;
  }
  const double fe = mode(exact, "flap1").at("sigma").get<double>();
  EXPECT_NEAR(mode(small, "flap1").at("sigma").get<double>(), fe, 1e-4 * std::abs(fe));
}

// Quadrature convergence. Small angles: the section loads are polynomials in r, so Gauss
// points are exact once there are enough; 12 and 24 stations agree to roundoff. Exact
// kinematics: the inflow angle atan(lambda / r) has complex singularities at r = +- i lambda,
// so Gauss quadrature converges geometrically (error ~ rho^-2n) but not instantly: the change
// per doubling must shrink, and shrink faster each time (6-12-24-48 gave 8e-4, 9e-5, 8e-9 deg).
TEST(Convergence, SpanwiseStations) {
  auto j = load_example("soft_inplane_mu03.job.json");
  j["condition"]["advance_ratio"] = 0.0;
  auto theta0 = [](const nlohmann::json& r) {
    return r.at("trim").at("controls_deg").at("theta0").get<double>();
  };
  auto small = j;
  small["aero"]["small_angle"] = true;
  auto small24 = small;
  small24["aero"]["stations"] = 24;
  const auto a = run_ok(small), b = run_ok(small24);
  for (const char* label : {"flap1", "lag1", "torsion1"}) {
    EXPECT_NEAR(mode(a, label).at("sigma").get<double>(), mode(b, label).at("sigma").get<double>(),
                1e-10);
  }
  EXPECT_NEAR(theta0(a), theta0(b), 1e-10);

  std::vector<double> t;
  for (int n : {6, 12, 24, 48}) {
    auto k = j;
    k["aero"]["stations"] = n;
    t.push_back(theta0(run_ok(k)));
  }
  const double d1 = std::abs(t[1] - t[0]), d2 = std::abs(t[2] - t[1]), d3 = std::abs(t[3] - t[2]);
  EXPECT_GT(d1, 5 * d2);
  EXPECT_GT(d2, 100 * d3);
  EXPECT_LT(d3, 3e-8);  // degrees (measured 8e-9)
}

// Apparent mass on the textbook flap blade in hover: the noncirculatory normal force
// -m_a r beta'' (m_a = pi rho b^2; in the job's units m_a = (gamma / 2a) pi b, b the
// semichord over R; Bisplinghoff, Ashley & Halfman, Aeroelasticity, eq. 5-310, the
// acceleration term) adds m_a / 3 to the flap inertia, so (1 + m_a/3) beta'' + (gamma/8) beta'
// + p^2 beta = 0 and s = [-gamma/8 +- sqrt((gamma/8)^2 - 4 M p^2)] / 2M, M = 1 + m_a / 3.
// The shift in sigma (1.8 %) is 2e4 times the tolerance (the eigen-analysis of a linear
// system, 1e-7 covering the central-difference Jacobian).
TEST(ApparentMass, HoverFlapExponentIsThatOfTheAddedInertia) {
  const double kPi = 3.141592653589793;
  for (double gamma : {6.0, 12.0}) {
    const double p = 1.1, chord = kPi * 0.07 / 4.0;  // c / R = pi sigma / N
    const double ma = gamma / (2.0 * 2.0 * kPi) * kPi * 0.5 * chord;
    const double M = 1.0 + ma / 3.0;
    const std::complex<double> s =
        (-gamma / 8.0 + std::sqrt(std::complex<double>(gamma * gamma / 64.0 - 4.0 * M * p * p))) /
        (2.0 * M);
    auto j = textbook_flap_job(gamma, p, 0.0);
    j["aero"]["apparent_mass"] = true;
    j["numerics"]["stability_method"] = "eigen";
    const auto m = mode(run_ok(j), "flap1");
    EXPECT_NEAR(m.at("sigma").get<double>(), s.real(), 1e-7) << gamma;
    EXPECT_NEAR(m.at("frequency_per_rev").get<double>(), s.imag(), 1e-7) << gamma;
    EXPECT_GT(std::abs(s.real() + gamma / 16.0), 1e3 * 1e-7);  // the effect is resolved
  }
}

// The same job gives byte-identical physics on 1, 2 and 3 OpenMP threads on a path that does
// run in parallel: shooting trim with the variational-equation Floquet analysis (one CVODE
// integration per monodromy column, OpenMP across the 6 columns; 3 threads do not divide
// them evenly).
TEST(Determinism, ShootingFloquetIsByteIdenticalOnOneTwoThreeThreads) {
  auto j = load_example("soft_inplane_mu03.job.json");
  j["numerics"]["periodic_method"] = "shooting";
  j["numerics"]["stability_method"] = "floquet";
  auto a = run_ok(j, 1);
  ASSERT_EQ(a.at("trim").at("method"), "shooting");
  ASSERT_EQ(a.at("damping").at("method"), "floquet");  // variational, not harmonic balance
  a.erase("summary");
  for (int threads : {2, 3}) {
    auto b = run_ok(j, threads);
    b.erase("summary");
    EXPECT_EQ(a.dump(), b.dump()) << threads << " threads";
  }
}

}  // namespace
}  // namespace rotorsweep::test
