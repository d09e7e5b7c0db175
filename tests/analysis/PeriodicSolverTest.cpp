// The generic periodic solver (engine/analysis/PeriodicSolver.hpp): harmonic balance (dense and
// Krylov), shooting and the equilibrium on ParametricSystems with known answers. Each test says
// whether it is a validation (against an exact or independent value) or a consistency check
// (two methods of the engine against each other).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "engine/analysis/PeriodicSolver.hpp"
#include "engine/core/BoundSystem.hpp"
#include "tests/analysis/ParametricTestSystems.hpp"

namespace rotorsweep {
namespace {

using testing::ForcedOscillator;
using testing::OscillatorChain;
using Con = ForcedOscillator::Constraint;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

PeriodicSolverOptions balance_options(BalanceLinearSolver ls) {
  PeriodicSolverOptions o;
  o.method = PeriodicMethod::kHarmonicBalance;
  o.linear_solver = ls;
  return o;
}

/// REFERENCE.md section 2 with the forcing of uniform inflow and collective pitch (Johnson,
/// Helicopter Theory, 1980, sec. 5.3, no root cutout, no twist):
///   beta'' + (g/8)(1 + 4/3 mu sin psi) beta' + [p^2 + (g/8)(4/3 mu cos psi + mu^2 sin 2 psi)] beta
///     = g [(1/8 + mu/3 sin psi + mu^2/4 sin^2 psi) theta0 - (1/6 + mu/4 sin psi) lambda]
/// No parameters, no outputs.
class ForcedFlap : public ParametricSystem {
 public:
  ForcedFlap(double gamma, double p, double mu, double theta0, double lambda)
      : g_(gamma), p_(p), mu_(mu), th_(theta0), la_(lambda) {
    states_ = {make_state_info("beta", "flap", false, 0, 1.0),
               make_state_info("beta_rate", "flap", true, 0, 1.0)};
  }
  /// The right-hand side, shared with the independent RK4 of the tests.
  static Eigen::Vector2d derivative(double g, double p, double mu, double th, double la, double psi,
                                    const Eigen::Vector2d& x, bool forced) {
    const double s = std::sin(psi);
    const double c = (g / 8.0) * (1.0 + (4.0 / 3.0) * mu * s);
    const double k =
        p * p + (g / 8.0) * ((4.0 / 3.0) * mu * std::cos(psi) + mu * mu * std::sin(2.0 * psi));
    const double F = forced ? g * ((0.125 + mu / 3.0 * s + 0.25 * mu * mu * s * s) * th -
                                   (1.0 / 6.0 + 0.25 * mu * s) * la)
                            : 0.0;
    return {x[1], -c * x[1] - k * x[0] + F};
  }
  int size() const override { return 2; }
  int num_parameters() const override { return 0; }
  int num_outputs() const override { return 0; }
  const std::vector<StateInfo>& states() const override { return states_; }
  int rhs(double psi, const Eigen::VectorXd& x, const Eigen::VectorXd&, Eigen::VectorXd& xdot,
          Eigen::VectorXd*) override {
    ++rhs_count_;
    xdot = derivative(g_, p_, mu_, th_, la_, psi, Eigen::Vector2d(x[0], x[1]), true);
    return 0;
  }
  void constraints(const Eigen::VectorXd&, const Eigen::VectorXd&,
                   Eigen::Ref<Eigen::VectorXd>) const override {}
  std::unique_ptr<ParametricSystem> clone() const override {
    return std::make_unique<ForcedFlap>(*this);
  }
  /// Classical fixed-step RK4 over one period with `steps` steps (independent of the engine).
  Eigen::Vector2d rk4_period(Eigen::Vector2d x, bool forced, int steps) const {
    const double h = kTwoPi / steps;
    for (int i = 0; i < steps; ++i) {
      const double t = h * i;
      auto f = [&](double s, const Eigen::Vector2d& v) {
        return derivative(g_, p_, mu_, th_, la_, s, v, forced);
      };
      const Eigen::Vector2d k1 = f(t, x);
      const Eigen::Vector2d k2 = f(t + 0.5 * h, x + 0.5 * h * k1);
      const Eigen::Vector2d k3 = f(t + 0.5 * h, x + 0.5 * h * k2);
      const Eigen::Vector2d k4 = f(t + h, x + h * k3);
      x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    return x;
  }
  /// The periodic solution at psi = 0 by RK4: x0 = (I - M)^{-1} b with the monodromy M and
  /// b the forced response from rest. `multipliers` receives |eigenvalues of M|.
  Eigen::Vector2d rk4_periodic(int steps, Eigen::Vector2d* multipliers = nullptr) const {
    Eigen::Matrix2d M;
    M.col(0) = rk4_period({1.0, 0.0}, false, steps);
    M.col(1) = rk4_period({0.0, 1.0}, false, steps);
    const Eigen::Vector2d b = rk4_period({0.0, 0.0}, true, steps);
    if (multipliers) *multipliers = M.eigenvalues().cwiseAbs();
    return (Eigen::Matrix2d::Identity() - M).lu().solve(b);
  }

  double g_, p_, mu_, th_, la_;
  std::vector<StateInfo> states_;
};

// Validation (exact): the forced damped oscillator without parameters has the closed-form
// periodic solution; its harmonics are 0, 1 and 2/rev, so the balance with any H >= 2 is exact
// up to the Newton tolerance (the linear problem converges in one or two steps: errors ~1e-12).
// Shooting: the error is (I - M)^{-1} times the period-map error (rtol 1e-10): tested at 1e-9.
TEST(PeriodicSolver, ForcedOscillatorExactByAllMethods) {
  ForcedOscillator sys(1.5, 0.1, 0.3, 0.8, 0.5, Con::kNone);
  const Eigen::VectorXd none(0);
  const Eigen::Vector2d guess(3.0, -2.0);
  for (auto ls : {BalanceLinearSolver::kDense, BalanceLinearSolver::kKrylov}) {
    const PeriodicOrbit o = solve_periodic_orbit(sys, guess, none, balance_options(ls));
    ASSERT_TRUE(o.converged) << o.summary.message;
    EXPECT_EQ(o.method, "harmonic_balance");
    EXPECT_EQ(o.summary.termination, Termination::kOk);
    EXPECT_EQ(o.harmonics, 16);  // adaptive: truncation ~0 at H = 16
    const int M = static_cast<int>(o.fine.size());
    EXPECT_EQ(M, o.oversampling * (2 * o.harmonics + 1));
    for (int j = 0; j < M; j += 7) {
      const Eigen::Vector2d e = sys.periodic_solution(kTwoPi * j / M, 0.0);
      EXPECT_NEAR(o.fine[j][0], e[0], 1e-10) << j;
      EXPECT_NEAR(o.fine[j][1], e[1], 1e-10) << j;
    }
    EXPECT_NEAR(o.ybar[0], 0.3 / 2.25, 1e-10);  // <x> = c / w^2
    EXPECT_LE(o.truncation, 1e-12);
  }
  PeriodicSolverOptions so;
  so.method = PeriodicMethod::kShooting;
  so.transient_periods = 0;  // start far from the orbit: Newton alone must get there
  const PeriodicOrbit s = solve_periodic_orbit(sys, guess, none, so);
  ASSERT_TRUE(s.converged) << s.summary.message;
  EXPECT_EQ(s.method, "shooting");
  const Eigen::Vector2d e = sys.periodic_solution(0.0, 0.0);
  EXPECT_NEAR(s.x0[0], e[0], 1e-9);
  EXPECT_NEAR(s.x0[1], e[1], 1e-9);
  EXPECT_NEAR(s.ybar[0], 0.3 / 2.25, 1e-9);
  EXPECT_LE(s.summary.iterations, 2);  // linear: one Newton step up to integration error
}

// Validation (exact): x'' + 2 z w x' + w^2 x = p + F1 cos psi + F2 sin 2 psi with <x> = target
// gives p = w^2 target; with <x^2> = target, p = w^2 sqrt(target - (|X1|^2 + |X2|^2) / 2)
// (ParametricTestSystems.hpp). Linear in x, so the balance and shooting are exact up to their
// tolerances (1e-8 residual; the parameter errors are that divided by d<y>/dp = 1/w^2 or
// 2 <x> / w^2: 1e-8 times a few, tested at 1e-7 for p ~ 1).
TEST(PeriodicSolver, ParametricOscillatorMeetsMeanConstraints) {
  const double w = 1.4, z = 0.15, f1 = 0.6, f2 = 0.4;
  for (auto con : {Con::kMean, Con::kSquare}) {
    const double target = con == Con::kMean ? 0.25 : 0.2;
    ForcedOscillator sys(w, z, 0.0, f1, f2, con, target);
    const double a1 = sys.amplitude(f1, 1.0), a2 = sys.amplitude(f2, 2.0);
    const double p_exact =
        con == Con::kMean ? w * w * target : w * w * std::sqrt(target - 0.5 * (a1 * a1 + a2 * a2));
    const Eigen::VectorXd p0 = Eigen::VectorXd::Constant(1, 0.3);
    for (int method = 0; method < 3; ++method) {
      PeriodicSolverOptions o;
      if (method < 2) {
        o = balance_options(method == 0 ? BalanceLinearSolver::kDense
                                        : BalanceLinearSolver::kKrylov);
      } else {
        o.method = PeriodicMethod::kShooting;
      }
      // Not from x = 0, where d<x^2>/dx = 0 and the Newton matrix is singular.
      const PeriodicOrbit r = solve_periodic_orbit(sys, Eigen::Vector2d(0.3, 0.0), p0, o);
      ASSERT_TRUE(r.converged) << method << ": " << r.summary.message;
      EXPECT_NEAR(r.p[0], p_exact, 1e-7) << method;
      EXPECT_NEAR(r.ybar[con == Con::kMean ? 0 : 1], target, 1e-8) << method;
      const Eigen::Vector2d e = sys.periodic_solution(0.0, p_exact);
      EXPECT_NEAR(r.x0[0], e[0], 1e-7) << method;
    }
  }
}

// Validation (independent): the flap equation of REFERENCE.md section 2 at gamma 12, p 1,
// mu 2.0 with the constant-inflow forcing (issue 8 defect 4: shooting failed there with the
// default settings: the growing transients carried the start away). The periodic solution is
// computed inside the test by fixed-step RK4 (monodromy and forced response, x0 = (I - M)^{-1} b);
// 20000 and 40000 steps agree to 1e-11, so the RK4 value is exact to the tolerances below. Shooting
// converges to a scaled residual
// <= 1e-8, x0 error ~ |(M - I)^{-1}| 1e-8 (measured 2.5e-9): tested at 1e-8. The orbit is unstable
// (a multiplier outside the unit circle, checked), which is what defeated the transient periods.
TEST(PeriodicSolver, UnstableFlapOrbitAtHighAdvanceRatio) {
  ForcedFlap sys(12.0, 1.0, 2.0, 0.1, 0.05);
  Eigen::Vector2d mult;
  const Eigen::Vector2d ref = sys.rk4_periodic(20000, &mult);
  ASSERT_LE((ref - sys.rk4_periodic(40000)).cwiseAbs().maxCoeff(), 1e-11);
  ASSERT_GT(mult.maxCoeff(), 1.0) << "the premise: an unstable periodic orbit";
  const Eigen::VectorXd none(0);
  // Shooting with the default settings (transient_periods 2).
  PeriodicSolverOptions so;
  so.method = PeriodicMethod::kShooting;
  const PeriodicOrbit s = solve_periodic_orbit(sys, Eigen::Vector2d::Zero(), none, so);
  ASSERT_TRUE(s.converged) << s.summary.message;
  EXPECT_NEAR(s.x0[0], ref[0], 1e-8) << s.summary.message;
  EXPECT_NEAR(s.x0[1], ref[1], 1e-8);
  // Harmonic balance (adaptive H, dense and Krylov): the truncation estimate at H = 16 is
  // ~1.5e-7, so H doubles to 32, where it is ~1e-15 and the residual ~1e-13 (measured error
  // 6e-13): tested at 1e-9.
  for (auto ls : {BalanceLinearSolver::kDense, BalanceLinearSolver::kKrylov}) {
    const PeriodicOrbit b =
        solve_periodic_orbit(sys, Eigen::Vector2d::Zero(), none, balance_options(ls));
    ASSERT_TRUE(b.converged) << b.summary.message;
    EXPECT_EQ(b.harmonics, 32) << b.summary.message;
    EXPECT_NEAR(b.x0[0], ref[0], 1e-9) << b.summary.message;
    EXPECT_NEAR(b.x0[1], ref[1], 1e-9);
  }
}

// Consistency (two engine paths): dense and Krylov balances of a nonlinear parametric problem
// (Duffing term, <x^2> constraint) solve the same AFT equations; at tolerance 1e-11 both
// solutions are within ~1e-11 of the same root, so they agree to 1e-9.
TEST(PeriodicSolver, DenseAndKrylovBalancesAgree) {
  ForcedOscillator sys(1.3, 0.1, 0.1, 0.7, 0.3, Con::kSquare, 0.3, /*e=*/0.5);
  PeriodicSolverOptions o = balance_options(BalanceLinearSolver::kDense);
  o.harmonics = 16;
  o.tolerance = 1e-11;
  const Eigen::VectorXd p0 = Eigen::VectorXd::Constant(1, 0.2);
  const Eigen::Vector2d x0(0.3, 0.0);  // not 0, where d<x^2>/dx vanishes
  const PeriodicOrbit d = solve_periodic_orbit(sys, x0, p0, o);
  o.linear_solver = BalanceLinearSolver::kKrylov;
  const PeriodicOrbit k = solve_periodic_orbit(sys, x0, p0, o);
  ASSERT_TRUE(d.converged) << d.summary.message;
  ASSERT_TRUE(k.converged) << k.summary.message;
  EXPECT_NE(k.summary.message.find("Krylov"), std::string::npos);
  EXPECT_NEAR(d.p[0], k.p[0], 1e-9);
  ASSERT_EQ(d.coarse.size(), k.coarse.size());
  for (std::size_t j = 0; j < d.coarse.size(); ++j)
    EXPECT_LE((d.coarse[j] - k.coarse[j]).cwiseAbs().maxCoeff(), 1e-9) << j;
  EXPECT_NEAR(d.ybar[1], 0.3, 1e-10);
}

// Validation of the Krylov path at scale: a 100-state chain with 1/rev and 2/rev parametric
// stiffness, a cubic spring and two parameters converges (the constraints met to the
// tolerance) and the orbit closes when integrated independently by CVODE (BoundSystem) from
// the solver's x0 over one period: truncation ~3e-12 at H = 16, Newton residual <= 1e-8, CVODE
// rtol 1e-10 (measured 2e-11): tested at 1e-8.
TEST(PeriodicSolver, KrylovBalanceOnHundredStates) {
  OscillatorChain sys(50);
  PeriodicSolverOptions o = balance_options(BalanceLinearSolver::kKrylov);
  o.harmonics = 16;
  const PeriodicOrbit r =
      solve_periodic_orbit(sys, Eigen::VectorXd::Zero(100), Eigen::VectorXd::Zero(2), o);
  ASSERT_TRUE(r.converged) << r.summary.message;
  EXPECT_NEAR(r.ybar[0], sys.t0_, 1e-8);
  EXPECT_NEAR(r.ybar[1], sys.t1_, 1e-8);
  BoundSystem bound(sys, r.p, kTwoPi);
  CvodeIntegrator integ(bound);
  const Eigen::VectorXd xT = integ.integrate(0.0, r.x0, kTwoPi);
  EXPECT_LE((xT - r.x0).cwiseAbs().maxCoeff(), 1e-8) << r.summary.message;
  EXPECT_LE(r.truncation, 1e-10);
}

// Consistency (scale invariance): the same problem in micro-units (states, forcing, target and
// parameter all times 1e-6, StateInfo::scale and parameter_scale 1e-6) takes the same scaled
// iterates, so every method returns the unit-scale answer times 1e-6 (to 1e-9 relative: the
// Newton tolerance). A solver with absolute tolerances would stop at once there.
TEST(PeriodicSolver, ScaledTolerancesMakeUnitsIrrelevant) {
  const double s = 1e-6;
  ForcedOscillator unit(1.4, 0.15, 0.0, 0.6, 0.4, Con::kMean, 0.25);
  ForcedOscillator micro(1.4, 0.15, 0.0, 0.6 * s, 0.4 * s, Con::kMean, 0.25 * s, 0.0, s);
  for (int method = 0; method < 3; ++method) {
    PeriodicSolverOptions o;
    if (method < 2)
      o = balance_options(method == 0 ? BalanceLinearSolver::kDense : BalanceLinearSolver::kKrylov);
    else
      o.method = PeriodicMethod::kShooting;
    const PeriodicOrbit a =
        solve_periodic_orbit(unit, Eigen::Vector2d::Zero(), Eigen::VectorXd::Constant(1, 0.3), o);
    const PeriodicOrbit b = solve_periodic_orbit(micro, Eigen::Vector2d::Zero(),
                                                 Eigen::VectorXd::Constant(1, 0.3 * s), o);
    ASSERT_TRUE(a.converged && b.converged) << method << ": " << b.summary.message;
    EXPECT_NEAR(b.p[0] / s, a.p[0], 1e-9) << method;
    EXPECT_NEAR(b.x0[0] / s, a.x0[0], 1e-9) << method;
    EXPECT_NEAR(b.x0[1] / s, a.x0[1], 1e-9) << method;
  }
}

// The budget ends every method with termination "budget" (max_rhs below one Jacobian).
TEST(PeriodicSolver, BudgetEndsTheSolve) {
  ForcedOscillator sys(1.4, 0.15, 0.0, 0.6, 0.4, Con::kMean, 0.25);
  const Eigen::VectorXd p0 = Eigen::VectorXd::Constant(1, 0.3);
  for (int method = 0; method < 4; ++method) {
    PeriodicSolverOptions o;
    if (method < 2)
      o = balance_options(method == 0 ? BalanceLinearSolver::kDense : BalanceLinearSolver::kKrylov);
    else
      o.method = PeriodicMethod::kShooting;
    if (method == 3) o.period = 0.0;  // equilibrium
    o.budget.max_rhs = 3;             // below one Jacobian of any method
    const PeriodicOrbit r = solve_periodic_orbit(sys, Eigen::Vector2d::Zero(), p0, o);
    EXPECT_FALSE(r.converged) << method;
    EXPECT_EQ(r.summary.termination, Termination::kBudget) << method << ": " << r.summary.message;
  }
}

// Validation (exact): with period 0 the oscillator's equilibrium is x = p / w^2 (no periodic
// forcing), so <x> = x = target gives p = w^2 target, and x^2 = target gives
// p = w^2 sqrt(target). KINSOL converges to max |F| <= 1e-8: errors ~1e-8 / w^-2.
TEST(PeriodicSolver, EquilibriumWithConstraints) {
  const double w = 1.2;
  for (auto con : {Con::kMean, Con::kSquare}) {
    ForcedOscillator sys(w, 0.2, 0.0, 0.0, 0.0, con, 0.49);
    PeriodicSolverOptions o;
    o.period = 0.0;
    const PeriodicOrbit r =
        solve_periodic_orbit(sys, Eigen::Vector2d(0.1, 0.1), Eigen::VectorXd::Constant(1, 0.5), o);
    ASSERT_TRUE(r.converged) << r.summary.message;
    EXPECT_EQ(r.method, "equilibrium");
    const double x = con == Con::kMean ? 0.49 : 0.7;
    EXPECT_NEAR(r.p[0], w * w * x, 1e-7);
    EXPECT_NEAR(r.x0[0], x, 1e-7);
    EXPECT_NEAR(r.x0[1], 0.0, 1e-8);
    EXPECT_LE(r.periodicity_defect, 1e-8);
  }
}

// Validation (exact): orbit_jacobians of the oscillator are [[0, 1], [-w^2 - 3 e x^2, -2 z w]]
// at every point (central differences: exact for the linear part up to roundoff ~1e-10, the
// cubic's truncation (fd_eps)^2 e ~ 1e-12).
TEST(PeriodicSolver, OrbitJacobiansAreExact) {
  ForcedOscillator sys(1.3, 0.1, 0.1, 0.7, 0.3, Con::kNone, 0.0, 0.5);
  std::vector<Eigen::VectorXd> fine;
  for (int j = 0; j < 9; ++j) fine.push_back(Eigen::Vector2d(0.1 * j - 0.4, 0.3));
  const auto A = orbit_jacobians(sys, Eigen::VectorXd(0), fine, 1e-6);
  ASSERT_EQ(A.size(), 9u);
  for (int j = 0; j < 9; ++j) {
    const double x = fine[j][0];
    EXPECT_NEAR(A[j](0, 0), 0.0, 1e-9);
    EXPECT_NEAR(A[j](0, 1), 1.0, 1e-9);
    EXPECT_NEAR(A[j](1, 0), -1.69 - 1.5 * x * x, 1e-9);
    EXPECT_NEAR(A[j](1, 1), -0.26, 1e-9);
  }
}

// BoundSystem and OutputQuadratureSystem: the quadrature of y = (x, x^2) over one period of
// the exact orbit gives the closed-form means (validation, CVODE at rtol 1e-10); clone()
// copies the underlying system (its own rhs count).
TEST(PeriodicSolver, OutputQuadraturesGiveTheMeans) {
  ForcedOscillator sys(1.4, 0.15, 0.0, 0.6, 0.4, Con::kMean, 0.25);
  const Eigen::VectorXd p = Eigen::VectorXd::Constant(1, 0.5);
  OutputQuadratureSystem aug(sys, p, kTwoPi);
  ASSERT_EQ(aug.size(), 4);
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(4);
  const Eigen::Vector2d e0 = sys.periodic_solution(0.0, 0.5);
  x0[0] = e0[0];
  x0[1] = e0[1];
  CvodeIntegrator integ(aug);
  const Eigen::VectorXd xT = integ.integrate(0.0, x0, kTwoPi);
  const double a1 = sys.amplitude(0.6, 1.0), a2 = sys.amplitude(0.4, 2.0);
  const double mean = 0.5 / 1.96;
  EXPECT_NEAR(xT[2] / kTwoPi, mean, 1e-9);
  EXPECT_NEAR(xT[3] / kTwoPi, mean * mean + 0.5 * (a1 * a1 + a2 * a2), 1e-9);
  const auto c = aug.clone();
  Eigen::VectorXd d(4);
  c->rhs(0.0, x0, d);
  EXPECT_EQ(c->rhs_count(), 1);
  EXPECT_GT(sys.rhs_count(), 0);
  BoundSystem b(sys, p, kTwoPi);
  EXPECT_EQ(b.clone()->size(), 2);
}

}  // namespace
}  // namespace rotorsweep
