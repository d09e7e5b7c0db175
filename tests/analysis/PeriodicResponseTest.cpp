// Periodic shooting and equilibrium (solve_periodic_orbit on OdeSystems without parameters),
// sampling and harmonics.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>

#include "engine/analysis/Floquet.hpp"
#include "engine/analysis/Harmonics.hpp"
#include "engine/analysis/PeriodicResponse.hpp"
#include "engine/analysis/PeriodicSolver.hpp"
#include "tests/analysis/ParametricTestSystems.hpp"
#include "tests/analysis/TestSystems.hpp"

namespace rotorsweep {
namespace {

using namespace rotorsweep::testing;

PeriodicSolverOptions shooting(double period = kTwoPi) {
  PeriodicSolverOptions o;
  o.method = PeriodicMethod::kShooting;
  o.period = period;
  return o;
}
const Eigen::VectorXd kNone(0);

// Forced damped linear oscillator: the periodic solution is known in closed form. The shooting
// error is (I - M)^-1 times the period-map error (rtol 1e-10 on O(1) states, |Lambda| = 0.39):
// a few 1e-10, tested at 1e-9.
TEST(PeriodicResponse, ForcedLinearOscillatorMatchesClosedForm) {
  DampedOscillator sys(1.5, 0.1, kTwoPi, 0.3, 0.8, 0.5);
  AsParametric ps(sys);
  PeriodicSolverOptions opt = shooting();
  opt.tolerance = 1e-9;
  opt.transient_periods = 0;  // start far from the orbit: Newton alone must get there
  const PeriodicOrbit sol = solve_periodic_orbit(ps, Eigen::Vector2d(3.0, -2.0), kNone, opt);
  ASSERT_TRUE(sol.converged) << sol.summary.message;
  EXPECT_EQ(sol.summary.termination, Termination::kOk);
  EXPECT_LE(sol.periodicity_defect, opt.tolerance);
  const Eigen::Vector2d exact = sys.periodic_solution(0.0);
  EXPECT_NEAR(sol.x0[0], exact[0], 1e-9);
  EXPECT_NEAR(sol.x0[1], exact[1], 1e-9);
  EXPECT_LE(sol.summary.iterations, 2);  // linear: one Newton step up to integration error
  EXPECT_GT(sol.summary.rhs_evaluations, 0);

  // Samples over the period and their harmonics: steady c / w^2, the 1/rev and 2/rev response.
  const auto samples = sample_periodic(sys, sol.x0, 36);
  ASSERT_EQ(samples.size(), 36u);
  for (int k = 0; k < 36; ++k) {
    const Eigen::Vector2d e = sys.periodic_solution(kTwoPi * k / 36);
    EXPECT_NEAR(samples[k][0], e[0], 1e-9) << k;
  }
  const auto h = harmonics(samples, 4);
  ASSERT_EQ(h.size(), 2u);
  EXPECT_NEAR(h[0].steady, 0.3 / (1.5 * 1.5), 1e-9);
  const std::complex<double> i(0.0, 1.0);
  const std::complex<double> X1 = 0.8 / (1.5 * 1.5 - 1.0 + 2.0 * i * 0.1 * 1.5);
  EXPECT_NEAR(h[0].cosine[0], X1.real(), 1e-9);
  EXPECT_NEAR(h[0].sine[0], -X1.imag(), 1e-9);
  EXPECT_NEAR(h[0].cosine[2], 0.0, 1e-9);
  EXPECT_NEAR(h[0].evaluate(1.234), sys.periodic_solution(1.234)[0], 1e-9);
}

// Weakly nonlinear forced Duffing oscillator: Newton shooting converges below the tolerance and
// the orbit closes when integrated independently.
TEST(PeriodicResponse, DuffingConverges) {
  Duffing sys(1.3, 0.05, 0.2, 0.5);
  AsParametric ps(sys);
  PeriodicSolverOptions opt = shooting();
  opt.tolerance = 1e-9;
  const PeriodicOrbit sol = solve_periodic_orbit(ps, Eigen::Vector2d::Zero(), kNone, opt);
  ASSERT_TRUE(sol.converged) << sol.summary.message;
  EXPECT_LT(sol.periodicity_defect, opt.tolerance);
  // Chord steps (Jacobian kept while the defect falls >= 4x) count as iterations: 9 measured
  // (the former solve_periodic renewed its monodromy more often and took 8).
  EXPECT_LE(sol.summary.iterations, 12);
  Duffing copy(1.3, 0.05, 0.2, 0.5);
  CvodeIntegrator integ(copy);
  const Eigen::VectorXd xT = integ.integrate(0.0, sol.x0, kTwoPi);
  EXPECT_LE((xT - sol.x0).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT(std::abs(sol.x0[0]), 0.1);  // a genuine forced response, not the origin
}

// Hover (period 0): the equilibrium x = F0 / w^2 of a constant forced system, by Newton.
TEST(PeriodicResponse, HoverEquilibriumOfConstantForcedSystem) {
  DampedOscillator sys(1.2, 0.2, /*period=*/0.0, /*c=*/0.7);
  AsParametric ps(sys);
  PeriodicSolverOptions opt = shooting(0.0);
  opt.tolerance = 1e-9;
  const PeriodicOrbit sol = solve_periodic_orbit(ps, Eigen::Vector2d(1.0, 1.0), kNone, opt);
  ASSERT_TRUE(sol.converged) << sol.summary.message;
  // Converged means |f| / scale <= 1e-9, so |x - x_eq| <= |A^-1| 1e-9 ~ 1e-9 (measured 8e-12:
  // one Newton step with the finite-difference Jacobian, whose roundoff is ~1e-10 relative).
  EXPECT_NEAR(sol.x0[0], 0.7 / 1.44, 1e-9);
  EXPECT_NEAR(sol.x0[1], 0.0, 1e-9);
  EXPECT_LE(sol.periodicity_defect, opt.tolerance);
  EXPECT_LE(sol.summary.iterations, 3);
  // Sampling a constant-coefficient orbit at its equilibrium stays there.
  for (const auto& x : sample_periodic(sys, sol.x0, 8)) EXPECT_NEAR(x[0], 0.7 / 1.44, 1e-9);
}

TEST(PeriodicResponse, ReportsNonConvergence) {
  Duffing sys(1.3, 0.05, 0.2, 0.5);
  AsParametric ps(sys);
  PeriodicSolverOptions opt = shooting();
  opt.transient_periods = 0;
  opt.max_iterations = 1;
  opt.tolerance = 1e-15;  // unattainable at rtol 1e-10
  const PeriodicOrbit sol = solve_periodic_orbit(ps, Eigen::Vector2d(1.0, 0.0), kNone, opt);
  EXPECT_FALSE(sol.converged);
  EXPECT_NE(sol.summary.termination, Termination::kOk);
}

TEST(Harmonics, ExactForTrigonometricPolynomials) {
  const int M = 16;
  std::vector<double> y(M);
  for (int k = 0; k < M; ++k) {
    const double p = kTwoPi * k / M;
    y[k] = 1.5 + 0.3 * std::cos(p) - 0.2 * std::sin(p) + 0.7 * std::sin(3 * p) +
           0.25 * std::cos(8 * p);
  }
  const Harmonics h = harmonics(y, 8);
  EXPECT_NEAR(h.steady, 1.5, 1e-15);
  EXPECT_NEAR(h.cosine[0], 0.3, 1e-15);
  EXPECT_NEAR(h.sine[0], -0.2, 1e-15);
  EXPECT_NEAR(h.sine[2], 0.7, 1e-15);
  EXPECT_NEAR(h.cosine[7], 0.25, 1e-15);  // Nyquist harmonic, factor 1/M
  EXPECT_NEAR(h.cosine[4], 0.0, 1e-15);
  EXPECT_THROW(harmonics(y, 9), std::invalid_argument);
}

// Timing of the whole 6-state periodic response + Floquet job (the target is ~10 ms in a
// release build); printed, not asserted, so sanitizer and debug builds do not fail on it.
TEST(Performance, SixStateTrimAndFloquet) {
  RigidBlade6 sys(0.35);
  AsParametric ps(sys);
  const PeriodicSolverOptions popt = shooting();
  FloquetOptions fopt;
  const auto t0 = std::chrono::steady_clock::now();
  const PeriodicOrbit sol = solve_periodic_orbit(ps, Eigen::VectorXd::Zero(6), kNone, popt);
  const auto t1 = std::chrono::steady_clock::now();
  const FloquetResult r = floquet(sys, sol.x0, fopt);
  const auto t2 = std::chrono::steady_clock::now();
  ASSERT_TRUE(sol.converged) << sol.summary.message;
  EXPECT_EQ(r.modes.size(), 3u);
  const double ms_periodic = std::chrono::duration<double, std::milli>(t1 - t0).count();
  const double ms_floquet = std::chrono::duration<double, std::milli>(t2 - t1).count();
  std::cout << "[ timing   ] 6-state periodic response " << ms_periodic << " ms ("
            << sol.summary.iterations << " Newton, " << sol.summary.rhs_evaluations
            << " rhs), Floquet " << ms_floquet << " ms (" << r.summary.rhs_evaluations << " rhs)\n";
  for (const auto& m : r.modes)
    std::cout << "[ modes    ] " << m.label << " sigma " << m.sigma << " freq "
              << m.frequency_per_rev << " zeta " << m.damping_ratio << "\n";
  RecordProperty("periodic_ms", std::to_string(ms_periodic));
  RecordProperty("floquet_ms", std::to_string(ms_floquet));
}

}  // namespace
}  // namespace rotorsweep
