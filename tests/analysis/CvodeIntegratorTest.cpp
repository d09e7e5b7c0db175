// CvodeIntegrator and SunContext: accuracy, exact outputs, re-initialisation, failures.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <thread>

#include "engine/core/BudgetExceeded.hpp"
#include "engine/core/CvodeIntegrator.hpp"
#include "engine/core/SpecError.hpp"
#include "engine/core/SunContext.hpp"
#include "tests/analysis/TestSystems.hpp"

namespace rotorsweep {
namespace {

using testing::DampedOscillator;
using testing::FailingSystem;
using testing::kTwoPi;

bool bit_equal(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

/// Exact free response of x'' + 2 z w x' + w^2 x = 0 from (1, 0).
Eigen::Vector2d free_response(double w, double z, double t) {
  const double wd = w * std::sqrt(1.0 - z * z);
  const double e = std::exp(-z * w * t);
  const double x = e * (std::cos(wd * t) + z * w / wd * std::sin(wd * t));
  const double v = -e * (w * w / wd) * std::sin(wd * t);
  return {x, v};
}

TEST(SunContext, OwnsAndMoves) {
  SunContext a;
  ASSERT_NE(a.get(), nullptr);
  SUNContext raw = a.get();
  SunContext b(std::move(a));
  EXPECT_EQ(b.get(), raw);
  EXPECT_EQ(a.get(), nullptr);  // NOLINT(bugprone-use-after-move): documented moved-from state
  SunContext c;
  c = std::move(b);
  EXPECT_EQ(c.get(), raw);
}

// Global error over 3 revolutions at rtol 1e-10, atol 1e-12: a few 1e-10; 1e-8 leaves margin.
TEST(CvodeIntegrator, MatchesAnalyticDampedOscillatorAdamsAndBdf) {
  for (const char* method : {"adams", "bdf"}) {
    for (const char* nls : {"newton", "fixed_point"}) {
      if (std::string(method) == "bdf" && std::string(nls) == "fixed_point") continue;
      DampedOscillator sys(1.3, 0.1);
      IntegratorOptions opt;
      opt.method = method;
      opt.nonlinear_solver = nls;
      CvodeIntegrator integ(sys, opt);
      const Eigen::VectorXd x = integ.integrate(0.0, Eigen::Vector2d(1.0, 0.0), 3.0 * kTwoPi);
      const Eigen::Vector2d exact = free_response(1.3, 0.1, 3.0 * kTwoPi);
      EXPECT_NEAR(x[0], exact[0], 1e-8) << method << " " << nls;
      EXPECT_NEAR(x[1], exact[1], 1e-8) << method << " " << nls;
      EXPECT_GT(integ.rhs_evaluations(), 0);
      EXPECT_GT(integ.steps(), 0);
    }
  }
}

TEST(CvodeIntegrator, SampledOutputsAreAtTheRequestedAzimuths) {
  DampedOscillator sys(0.8, 0.05);
  CvodeIntegrator integ(sys);
  std::vector<double> psi = {0.0, 0.1, 0.1, 1.0, 2.5, kTwoPi};
  std::vector<Eigen::VectorXd> out;
  integ.integrate_sampled(0.0, Eigen::Vector2d(1.0, 0.0), psi, out);
  ASSERT_EQ(out.size(), psi.size());
  EXPECT_TRUE(bit_equal(out[0], Eigen::Vector2d(1.0, 0.0)));
  EXPECT_TRUE(bit_equal(out[1], out[2]));
  for (std::size_t k = 0; k < psi.size(); ++k) {
    const Eigen::Vector2d exact = free_response(0.8, 0.05, psi[k]);
    EXPECT_NEAR(out[k][0], exact[0], 1e-9) << k;
    EXPECT_NEAR(out[k][1], exact[1], 1e-9) << k;
  }
  // Backward integration returns to the start.
  const Eigen::VectorXd back = integ.integrate(kTwoPi, out.back(), 0.0);
  EXPECT_NEAR(back[0], 1.0, 1e-8);
  EXPECT_NEAR(back[1], 0.0, 1e-8);
  EXPECT_THROW(integ.integrate_sampled(0.0, Eigen::Vector2d(1.0, 0.0), {1.0, 0.5}, out),
               std::invalid_argument);
}

// Results depend only on the call's arguments: reusing an integrator after unrelated calls
// gives the same bytes as a fresh one (CVodeReInit at every call).
TEST(CvodeIntegrator, ReinitialisationMakesCallsIndependent) {
  DampedOscillator sys(1.0356, 0.02, kTwoPi, 0.3, 0.5, 0.1);
  const Eigen::VectorXd x0 = Eigen::Vector2d(0.2, -0.1);
  CvodeIntegrator fresh(sys);
  const Eigen::VectorXd a = fresh.integrate(0.0, x0, kTwoPi);
  CvodeIntegrator reused(sys);
  reused.integrate(1.0, Eigen::Vector2d(5.0, 3.0), 20.0);
  std::vector<Eigen::VectorXd> out;
  reused.integrate_sampled(0.0, Eigen::Vector2d(-1.0, 1.0), {0.5, 1.5, 7.0}, out);
  const Eigen::VectorXd b = reused.integrate(0.0, x0, kTwoPi);
  EXPECT_TRUE(bit_equal(a, b));
}

TEST(CvodeIntegrator, FatalRhsRaisesPhysicsErrorWithFlagAndAzimuth) {
  FailingSystem sys(1.0, -3);
  CvodeIntegrator integ(sys);
  try {
    integ.integrate(0.0, Eigen::Vector2d(1.0, 0.0), 2.0);
    FAIL() << "no exception";
  } catch (const PhysicsError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("CV_RHSFUNC_FAIL"), std::string::npos) << what;
    EXPECT_NE(what.find("psi = "), std::string::npos) << what;
    EXPECT_NE(what.find("returned -3"), std::string::npos) << what;
  }
  // The integrator is still usable afterwards (fresh initialisation per call).
  const Eigen::VectorXd x = integ.integrate(0.0, Eigen::Vector2d(1.0, 0.0), 0.9);
  EXPECT_NEAR(x[0], std::cos(0.9), 1e-9);
}

TEST(CvodeIntegrator, ThrowingRhsIsCaughtAndReported) {
  FailingSystem sys(0.5, 0, /*throws=*/true);
  CvodeIntegrator integ(sys);
  try {
    integ.integrate(0.0, Eigen::Vector2d(1.0, 0.0), 1.0);
    FAIL() << "no exception";
  } catch (const PhysicsError& e) {
    EXPECT_NE(std::string(e.what()).find("boom: the model exploded"), std::string::npos)
        << e.what();
  }
}

TEST(CvodeIntegrator, PersistentRecoverableFailureAndStepLimitAreReported) {
  // Recoverable forever beyond psi = 0.5: CVODE shrinks the step towards 0.5 until the step
  // budget is spent (kept small here to keep the test fast).
  FailingSystem sys(0.5, 1);
  IntegratorOptions few;
  few.max_steps = 2000;
  CvodeIntegrator integ(sys, few);
  try {
    integ.integrate(0.0, Eigen::Vector2d(1.0, 0.0), 1.0);
    FAIL() << "no exception";
  } catch (const PhysicsError& e) {
    EXPECT_NE(std::string(e.what()).find("recoverable rhs failures"), std::string::npos)
        << e.what();
  }

  DampedOscillator osc(1.0, 0.0);
  IntegratorOptions opt;
  opt.max_steps = 10;
  CvodeIntegrator limited(osc, opt);
  try {
    limited.integrate(0.0, Eigen::Vector2d(1.0, 0.0), 100.0);
    FAIL() << "no exception";
  } catch (const PhysicsError& e) {
    EXPECT_NE(std::string(e.what()).find("CV_TOO_MUCH_WORK"), std::string::npos) << e.what();
  }
}

TEST(CvodeIntegrator, RejectsInvalidOptionsAndSizes) {
  DampedOscillator sys(1.0, 0.1);
  IntegratorOptions bad;
  bad.method = "rk4";
  EXPECT_THROW(CvodeIntegrator(sys, bad), std::invalid_argument);
  bad = {};
  bad.rtol = 0.0;
  EXPECT_THROW(CvodeIntegrator(sys, bad), std::invalid_argument);
  CvodeIntegrator integ(sys);
  EXPECT_THROW(integ.integrate(0.0, Eigen::Vector3d(1, 2, 3), 1.0), std::invalid_argument);
}

TEST(CvodeIntegrator, MovesAndManyInstancesDoNotLeak) {
  DampedOscillator sys(1.0, 0.1);
  std::vector<CvodeIntegrator> pool;
  for (int i = 0; i < 20; ++i) pool.emplace_back(sys);
  CvodeIntegrator moved = std::move(pool.front());
  const Eigen::VectorXd x = moved.integrate(0.0, Eigen::Vector2d(1.0, 0.0), 1.0);
  EXPECT_NEAR(x[0], free_response(1.0, 0.1, 1.0)[0], 1e-9);
}

// atol is relative to each state's scale: the same relative accuracy for a state in
// micro-units.
TEST(CvodeIntegrator, AbsoluteToleranceFollowsStateScale) {
  const double scale = 1e-6;
  DampedOscillator sys(1.3, 0.1, kTwoPi, 0.0, 0.0, 0.0, scale);
  CvodeIntegrator integ(sys);
  const Eigen::VectorXd x = integ.integrate(0.0, Eigen::Vector2d(scale, 0.0), 3.0 * kTwoPi);
  const Eigen::Vector2d exact = scale * free_response(1.3, 0.1, 3.0 * kTwoPi);
  EXPECT_NEAR(x[0] / scale, exact[0] / scale, 1e-8);
}

// Budgets. An integration that would not end for hours (1e12 rad at steps of at most 0.01)
// must stop because of its budget: if the check failed the test would hang, never pass. No
// assertion on speed: the tests check that it stops, and why.
IntegratorOptions endless_options(const Budget* budget) {
  IntegratorOptions opt;
  opt.max_step = 0.01;
  opt.max_steps = std::numeric_limits<long>::max() / 2;
  opt.budget = budget;
  return opt;
}
constexpr double kEndless = 1e12;

TEST(CvodeIntegratorBudget, RhsLimitStopsAfterExactlyThatManyEvaluations) {
  DampedOscillator sys(1.0, 0.01);
  Budget budget;
  budget.max_rhs = 1000;
  CvodeIntegrator integ(sys, endless_options(&budget));
  try {
    integ.integrate(0.0, Eigen::Vector2d(1.0, 0.0), kEndless);
    FAIL() << "no exception";
  } catch (const BudgetExceeded& e) {
    EXPECT_EQ(e.limit(), BudgetExceeded::Limit::rhs);
    const std::string what = e.what();
    EXPECT_NE(what.find("budget exceeded (right-hand sides)"), std::string::npos) << what;
    EXPECT_NE(what.find("max_rhs = 1000"), std::string::npos) << what;
  }
  EXPECT_EQ(sys.rhs_count(), 1000);  // the 1001st call is refused, not evaluated
  EXPECT_EQ(integ.rhs_evaluations(), 1000);
  // The budget is spent: the next call stops at once, without evaluating anything.
  EXPECT_THROW(integ.integrate(0.0, Eigen::Vector2d(1.0, 0.0), 1.0), BudgetExceeded);
  EXPECT_EQ(sys.rhs_count(), 1000);

  // Right-hand sides spent elsewhere on the same budget count: 900 before, 100 left.
  DampedOscillator sys2(1.0, 0.01);
  IntegratorOptions opt = endless_options(&budget);
  opt.budget_rhs_used = 900;
  CvodeIntegrator second(sys2, opt);
  EXPECT_THROW(second.integrate(0.0, Eigen::Vector2d(1.0, 0.0), kEndless), BudgetExceeded);
  EXPECT_EQ(sys2.rhs_count(), 100);
  // A BudgetExceeded is a PhysicsError: callers that only know PhysicsError still see a failure.
  EXPECT_THROW(second.integrate(0.0, Eigen::Vector2d(1.0, 0.0), kEndless), PhysicsError);

  // A budget large enough changes nothing: same bytes as without one.
  DampedOscillator sys3(1.0, 0.01);
  Budget ample;
  ample.max_rhs = 1000000;
  ample.max_wall_s = 3600.0;
  IntegratorOptions with_budget;
  with_budget.budget = &ample;
  CvodeIntegrator with(sys3, with_budget);
  CvodeIntegrator without(sys3);
  EXPECT_TRUE(bit_equal(with.integrate(0.0, Eigen::Vector2d(1.0, 0.0), 10.0),
                        without.integrate(0.0, Eigen::Vector2d(1.0, 0.0), 10.0)));
}

TEST(CvodeIntegratorBudget, StopFlagFromAnotherThreadStopsTheIntegration) {
  DampedOscillator sys(1.0, 0.01);
  std::atomic<bool> stop{false};
  Budget budget;
  budget.cancel = &stop;
  CvodeIntegrator integ(sys, endless_options(&budget));
  std::thread stopper([&stop] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    stop.store(true);
  });
  const auto t0 = std::chrono::steady_clock::now();
  try {
    integ.integrate(0.0, Eigen::Vector2d(1.0, 0.0), kEndless);
    ADD_FAILURE() << "no exception";
  } catch (const BudgetExceeded& e) {
    EXPECT_EQ(e.limit(), BudgetExceeded::Limit::stop_request);
    EXPECT_NE(std::string(e.what()).find("(stop request)"), std::string::npos) << e.what();
  }
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  stopper.join();
  std::cout << "stopped " << waited - 0.1 << " s after the flag, " << sys.rhs_count()
            << " right-hand sides\n";

  // With the flag set before the call nothing is evaluated; cleared, the integrator works again.
  const long before = sys.rhs_count();
  EXPECT_THROW(integ.integrate(0.0, Eigen::Vector2d(1.0, 0.0), 1.0), BudgetExceeded);
  EXPECT_EQ(sys.rhs_count(), before);
  stop.store(false);
  const Eigen::VectorXd x = integ.integrate(0.0, Eigen::Vector2d(1.0, 0.0), 1.0);
  EXPECT_NEAR(x[0], free_response(1.0, 0.01, 1.0)[0], 1e-9);
}

TEST(CvodeIntegratorBudget, WallTimeLimitStopsTheIntegration) {
  DampedOscillator sys(1.0, 0.01);
  Budget budget;
  budget.max_wall_s = 0.2;
  CvodeIntegrator integ(sys, endless_options(&budget));
  try {
    integ.integrate(0.0, Eigen::Vector2d(1.0, 0.0), kEndless);
    FAIL() << "no exception";
  } catch (const BudgetExceeded& e) {
    EXPECT_EQ(e.limit(), BudgetExceeded::Limit::wall_time);
    const std::string what = e.what();
    EXPECT_NE(what.find("(wall time)"), std::string::npos) << what;
    EXPECT_NE(what.find("max_wall_s = 0.2"), std::string::npos) << what;
  }
  EXPECT_TRUE(budget.out_of_time());  // it stopped because the time was over, not before
}

}  // namespace
}  // namespace rotorsweep
