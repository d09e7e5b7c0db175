/// \file events_rotor_test.cpp
/// Switching events of a section model forwarded from every station of the rotor to CVODE's
/// root finding, shooting and the monodromy (issue 7 item 6, issue 11 item 7).
///
/// Validation against closed forms: the verification section aero::RelaySection (a hysteresis
/// relay on the angle of attack with one lift-factor state f' = (F_mode - f) / tau per
/// station) on a blade whose coordinates are all held, in hover with constant inflow lambda
/// and longitudinal cyclic theta1s. With the a.c. at the feathering axis' three-quarter chord
/// (ac_offset 0.5: no pitch-rate term) the angle of attack at station r is exactly
///   alpha(psi) = theta0 + theta1s sin psi - atan(lambda / r),
/// so the relay switches on at psi_a = asin((alpha_on - theta0 + phi) / theta1s) and off at
/// psi_b = pi - asin((alpha_off - theta0 + phi) / theta1s), phi = atan(lambda / r), and the
/// periodic lift factor is the exponential relaxation between them (periodic_f below). The
/// stations are the two Gauss-Legendre points of the lifting span, written here as
/// mid +- half / sqrt(3). The switching surfaces do not depend on the state, so the
/// monodromy is exactly exp(-2 pi / tau) I (no saltation).

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <numbers>
#include <vector>

#include "engine/analysis/Monodromy.hpp"
#include "engine/analysis/PeriodicSolver.hpp"
#include "engine/core/CvodeIntegrator.hpp"
#include "engine/rotor/RotorOde.hpp"
#include "engine/rotor/RotorTrim.hpp"
#include "engine/rotor/TrimSystem.hpp"

namespace rotorsweep::test {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

struct Case {
  double theta0 = 12.0 * kDeg, theta1s = 8.0 * kDeg, lambda = 0.05;
  double alpha_on = 12.0 * kDeg, alpha_off = 4.0 * kDeg, separated = 0.4, tau = 0.7;
  double cutout = 0.3;
  /// The two Gauss-Legendre stations of [cutout, 1].
  double r(int k) const {
    const double mid = 0.5 * (1.0 + cutout), half = 0.5 * (1.0 - cutout);
    return mid + (k == 0 ? -1.0 : 1.0) * half / std::sqrt(3.0);
  }
  double phi(int k) const { return std::atan2(lambda, r(k)); }
  double psi_on(int k) const { return std::asin((alpha_on - theta0 + phi(k)) / theta1s); }
  double psi_off(int k) const { return kPi - std::asin((alpha_off - theta0 + phi(k)) / theta1s); }
  /// The periodic lift factor at psi in [0, 2 pi): relaxation to 1 (attached) outside
  /// [psi_on, psi_off], to `separated` inside.
  double periodic_f(int k, double psi) const {
    const double a = psi_on(k), b = psi_off(k);
    const double E1 = std::exp(-(b - a) / tau), E0 = std::exp(-(2 * kPi - (b - a)) / tau);
    const double fa = (1.0 + (separated - 1.0) * E0 - separated * E0 * E1) / (1.0 - E0 * E1);
    const double fb = separated + (fa - separated) * E1;
    if (psi < a) return 1.0 + (fb - 1.0) * std::exp(-(psi + 2 * kPi - b) / tau);
    if (psi < b) return separated + (fa - separated) * std::exp(-(psi - a) / tau);
    return 1.0 + (fb - 1.0) * std::exp(-(psi - b) / tau);
  }
  rotor::RotorConfig config() const {
    rotor::RotorConfig c;
    c.blades = 4;
    c.root_cutout = cutout;
    c.blade.dofs = {false, false, false};
    c.airfoil.ac_offset = 0.5;
    c.aero.stations = 2;
    c.inflow.kind = inflow::InflowKind::kConstant;
    c.inflow.lambda = lambda;
    c.relay = {alpha_on, alpha_off, separated, tau};
    return c;
  }
  rotor::RotorInputs inputs() const {
    rotor::RotorInputs in;
    in.theta0 = theta0;
    in.theta1s = theta1s;
    return in;
  }
};

Eigen::VectorXd periodic_start(const Case& c) {
  Eigen::VectorXd x(2);
  x << c.periodic_f(0, 0.0), c.periodic_f(1, 0.0);
  return x;
}

bool bit_equal(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

// The relay's events at both stations are located at the closed-form azimuths over two
// revolutions (to 1e-9 rad), each switches its own station's mode, and the state through the
// switches is the closed-form periodic lift factor (to 1e-8).
TEST(RotorEvents, SwitchingAzimuthsAndPeriodicStateMatchTheClosedForm) {
  const Case c;
  auto model = std::make_shared<const rotor::RotorModel>(c.config());
  ASSERT_EQ(model->size(), 2);
  ASSERT_EQ(model->num_events(), 4);
  rotor::RotorOde ode(model, c.inputs());
  ode.set_initial_modes(0.0, periodic_start(c));
  EXPECT_EQ(ode.mode(), (std::vector<int>{0, 0}));
  CvodeIntegrator integ(ode);
  const Eigen::VectorXd x1 = integ.integrate(0.0, periodic_start(c), 2.0 * 2 * kPi);
  const auto& ev = integ.events_of_last_call();
  ASSERT_EQ(ev.size(), 8u);  // 2 revs x 2 stations x (on, off)
  for (const auto& e : ev) {
    const int k = e.index / 2, j = e.index % 2;
    const double rev = e.psi >= 2 * kPi ? 2 * kPi : 0.0;
    const double expected = rev + (j == 0 ? c.psi_on(k) : c.psi_off(k));
    EXPECT_NEAR(e.psi, expected, 1e-9) << "event " << e.index;
    EXPECT_EQ(e.direction, j == 0 ? +1 : -1);
  }
  EXPECT_EQ(ode.mode(), (std::vector<int>{0, 0}));
  for (int k = 0; k < 2; ++k) EXPECT_NEAR(x1(k), c.periodic_f(k, 0.0), 1e-8);
  // Inside the separated interval of both stations.
  ode.set_mode({0, 0});
  const double psi_mid =
      0.5 * (std::max(c.psi_on(0), c.psi_on(1)) + std::min(c.psi_off(0), c.psi_off(1)));
  const Eigen::VectorXd xm = integ.integrate(0.0, periodic_start(c), psi_mid);
  EXPECT_EQ(ode.mode(), (std::vector<int>{1, 1}));
  for (int k = 0; k < 2; ++k) EXPECT_NEAR(xm(k), c.periodic_f(k, psi_mid), 1e-8);
}

// With every blade simulated, each blade's stations switch at the closed-form azimuths
// shifted by its phase 2 pi m / N (events gathered over every station of every blade).
TEST(RotorEvents, EveryStationOfEverySimulatedBladeSwitches) {
  const Case c;
  rotor::RotorConfig cfg = c.config();
  cfg.simulated_blades = cfg.blades;
  auto model = std::make_shared<const rotor::RotorModel>(cfg);
  const int N = cfg.blades;
  ASSERT_EQ(model->num_events(), N * 2 * 2);
  Eigen::VectorXd x0(2 * N);
  for (int m = 0; m < N; ++m)
    for (int k = 0; k < 2; ++k) x0(2 * m + k) = c.periodic_f(k, 2 * kPi * m / N);
  // The orbit's modes at psi = 0: separated where blade m's azimuth lies between the
  // station's switch-on and switch-off (inside the hysteresis band initial_modes cannot tell).
  std::vector<int> modes(2 * N);
  for (int m = 0; m < N; ++m)
    for (int k = 0; k < 2; ++k) {
      const double psi_m = 2 * kPi * m / N;
      modes[2 * m + k] = psi_m >= c.psi_on(k) && psi_m < c.psi_off(k) ? 1 : 0;
    }
  rotor::RotorOde ode(model, c.inputs());
  ode.set_mode(modes);
  CvodeIntegrator integ(ode);
  const Eigen::VectorXd x1 = integ.integrate(0.0, x0, 2 * kPi);
  EXPECT_EQ(ode.mode(), modes);
  const auto& ev = integ.events_of_last_call();
  ASSERT_EQ(ev.size(), static_cast<std::size_t>(4 * N));
  for (const auto& e : ev) {
    const int j = e.index % 2, k = (e.index / 2) % 2, m = e.index / 4;
    double expected = (j == 0 ? c.psi_on(k) : c.psi_off(k)) - 2 * kPi * m / N;
    if (expected < 0.0) expected += 2 * kPi;
    EXPECT_NEAR(e.psi, expected, 1e-9) << "blade " << m << " station " << k << " event " << j;
  }
  for (int i = 0; i < 2 * N; ++i) EXPECT_NEAR(x1(i), x0(i), 1e-8);
}

// The same (psi0, x0, mode) gives the same bytes, on the instance and on a clone (which
// copies the mode); an integration leaves the system in the mode reached at its end.
TEST(RotorEvents, SameStartAndModeGiveTheSameBytes) {
  const Case c;
  auto model = std::make_shared<const rotor::RotorModel>(c.config());
  rotor::RotorOde ode(model, c.inputs());
  const Eigen::VectorXd x0 = periodic_start(c);
  const std::vector<int> m0 = ode.mode();
  CvodeIntegrator a(ode);
  const Eigen::VectorXd first = a.integrate(0.0, x0, 2.0);  // ends separated
  EXPECT_EQ(ode.mode(), (std::vector<int>{1, 1}));
  ode.set_mode(m0);
  auto copy = ode.clone();
  CvodeIntegrator b(*copy);
  const Eigen::VectorXd again = a.integrate(0.0, x0, 2.0);
  const Eigen::VectorXd cloned = b.integrate(0.0, x0, 2.0);
  EXPECT_TRUE(bit_equal(first, again));
  EXPECT_TRUE(bit_equal(first, cloned));
}

// Shooting through the switches finds the closed-form periodic orbit, also from the wrong
// start mode (it adopts the mode the orbit returns to), and leaves the system in the orbit's
// mode at psi = 0.
TEST(RotorEvents, ShootingFindsThePeriodicOrbitThroughTheSwitches) {
  const Case c;
  auto model = std::make_shared<const rotor::RotorModel>(c.config());
  for (const std::vector<int>& start : {std::vector<int>{0, 0}, std::vector<int>{1, 1}}) {
    rotor::TrimSystem sys(model, rotor::TrimProblem{}, c.inputs());
    ASSERT_EQ(sys.num_parameters(), 0);
    sys.set_mode(start);
    PeriodicSolverOptions opt;
    opt.method = PeriodicMethod::kShooting;
    opt.transient_periods = 0;
    opt.tolerance = 1e-10;
    const PeriodicOrbit orb =
        solve_periodic_orbit(sys, Eigen::VectorXd::Ones(2), Eigen::VectorXd(), opt);
    ASSERT_TRUE(orb.converged) << orb.summary.message;
    EXPECT_EQ(sys.mode(), (std::vector<int>{0, 0}));
    for (int k = 0; k < 2; ++k) EXPECT_NEAR(orb.x0(k), c.periodic_f(k, 0.0), 1e-8);
  }
}

// The monodromy along the switching orbit is exp(-2 pi / tau) I (the switching surfaces do
// not depend on the state, so there is no saltation), and it leaves the system's mode alone.
TEST(RotorEvents, MonodromyThroughTheSwitches) {
  const Case c;
  auto model = std::make_shared<const rotor::RotorModel>(c.config());
  rotor::RotorOde ode(model, c.inputs());
  IntegratorOptions integ;
  const Monodromy mono = compute_monodromy(ode, periodic_start(c), 2 * kPi, integ, 1e-6, 1);
  const double expected = std::exp(-2 * kPi / c.tau);
  EXPECT_NEAR(mono.matrix(0, 0), expected, 1e-8);
  EXPECT_NEAR(mono.matrix(1, 1), expected, 1e-8);
  EXPECT_NEAR(mono.matrix(0, 1), 0.0, 1e-10);
  EXPECT_NEAR(mono.matrix(1, 0), 0.0, 1e-10);
  EXPECT_EQ(ode.mode(), (std::vector<int>{0, 0}));
}

}  // namespace
}  // namespace rotorsweep::test
