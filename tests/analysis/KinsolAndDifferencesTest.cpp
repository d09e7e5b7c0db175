// KinsolSolver and FiniteDifference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "engine/core/FiniteDifference.hpp"
#include "engine/core/KinsolSolver.hpp"
#include "tests/analysis/TestSystems.hpp"

namespace rotorsweep {
namespace {

using testing::DampedOscillator;

/// F(u) = [u0^2 + u1^2 - 4, exp(u0) + u1 - 1]: a root near (-1.8163, 0.8374).
int circle_exp(const Eigen::VectorXd& u, Eigen::VectorXd& F) {
  F[0] = u[0] * u[0] + u[1] * u[1] - 4.0;
  F[1] = std::exp(u[0]) + u[1] - 1.0;
  return 0;
}

TEST(KinsolSolver, SolvesSmallNonlinearSystem) {
  for (bool central : {true, false}) {
    for (bool line_search : {true, false}) {
      KinsolOptions opt;
      opt.central_differences = central;
      opt.line_search = line_search;
      opt.fd_eps = central ? 1e-6 : 1e-8;
      KinsolSolver solver(2, circle_exp, opt);
      Eigen::VectorXd u = Eigen::Vector2d(-2.0, 1.0);
      const Summary s = solver.solve(u);
      EXPECT_EQ(s.termination, Termination::kOk) << s.message;
      EXPECT_LE(s.residual_norm, 1e-10);
      Eigen::VectorXd F(2);
      circle_exp(u, F);
      EXPECT_LE(F.cwiseAbs().maxCoeff(), 1e-10);
      EXPECT_EQ(solver.residual(), F);
      EXPECT_GT(s.iterations, 0);
      EXPECT_GT(s.rhs_evaluations, s.iterations);
    }
  }
}

// Modified Newton (Jacobian reused) converges to the same root, with fewer Jacobians.
TEST(KinsolSolver, ModifiedNewtonReusesTheJacobian) {
  KinsolOptions full, modified;
  modified.max_setup_calls = 10;
  KinsolSolver a(2, circle_exp, full), b(2, circle_exp, modified);
  Eigen::VectorXd ua = Eigen::Vector2d(-2.0, 1.0), ub = ua;
  EXPECT_EQ(a.solve(ua).termination, Termination::kOk);
  EXPECT_EQ(b.solve(ub).termination, Termination::kOk);
  EXPECT_NEAR((ua - ub).cwiseAbs().maxCoeff(), 0.0, 1e-9);
  EXPECT_LT(b.jacobian_evaluations(), a.jacobian_evaluations());
}

TEST(KinsolSolver, UserJacobianAndDeterministicRepeat) {
  KinsolSolver solver(2, circle_exp);
  solver.set_jacobian([](const Eigen::VectorXd& u, const Eigen::VectorXd&, Eigen::MatrixXd& J) {
    J << 2.0 * u[0], 2.0 * u[1], std::exp(u[0]), 1.0;
    return 0;
  });
  Eigen::VectorXd u1 = Eigen::Vector2d(-2.0, 1.0);
  EXPECT_EQ(solver.solve(u1).termination, Termination::kOk);
  Eigen::VectorXd other = Eigen::Vector2d(1.0, -1.5);  // converges to the other root
  solver.solve(other);
  Eigen::VectorXd u2 = Eigen::Vector2d(-2.0, 1.0);
  solver.solve(u2);
  EXPECT_EQ(std::memcmp(u1.data(), u2.data(), 2 * sizeof(double)), 0);
}

// Scales are typical magnitudes: a problem in micro-units converges like the unit one.
TEST(KinsolSolver, ScaledUnknowns) {
  const double s = 1e-6;
  KinsolOptions opt;
  opt.uscale = Eigen::Vector2d(s, s);
  opt.fscale = Eigen::Vector2d(s * s, 1.0);
  KinsolSolver solver(
      2,
      [s](const Eigen::VectorXd& u, Eigen::VectorXd& F) {
        Eigen::VectorXd v = u / s;
        Eigen::VectorXd G(2);
        circle_exp(v, G);
        F[0] = G[0] * s * s;
        F[1] = G[1];
        return 0;
      },
      opt);
  Eigen::VectorXd u = Eigen::Vector2d(-2.0 * s, 1.0 * s);
  EXPECT_EQ(solver.solve(u).termination, Termination::kOk);
  EXPECT_NEAR(u[0] / s, -1.8162640688, 1e-8);
}

TEST(KinsolSolver, ReportsFailuresWithoutThrowing) {
  KinsolOptions opt;
  opt.max_iterations = 2;
  KinsolSolver slow(2, circle_exp, opt);
  Eigen::VectorXd u = Eigen::Vector2d(-20.0, 10.0);
  EXPECT_EQ(slow.solve(u).termination, Termination::kMaxIterations);

  KinsolSolver failing(2, [](const Eigen::VectorXd&, Eigen::VectorXd&) -> int {
    throw std::runtime_error("residual blew up");
  });
  u = Eigen::Vector2d(1.0, 1.0);
  const Summary s = failing.solve(u);
  EXPECT_EQ(s.termination, Termination::kSolverError);
  EXPECT_NE(s.message.find("residual blew up"), std::string::npos) << s.message;

  // x^2 + 1 = 0 has no root: Newton stalls, reported as an error, not as "ok".
  KinsolSolver none(1, [](const Eigen::VectorXd& x, Eigen::VectorXd& F) {
    F[0] = x[0] * x[0] + 1.0;
    return 0;
  });
  Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 0.5);
  EXPECT_NE(none.solve(x).termination, Termination::kOk);
}

// Central differences of a linear f are exact up to roundoff (steps eps * scale = 1e-8 here):
// the error is about eps_mach |f| / h ~ 1e-16 * 0.1 / 1e-8 = 1e-9, tested at 1e-8.
TEST(FiniteDifference, JacobianAndDirectionalDerivativeOfLinearSystem) {
  const double w = 1.7, z = 0.15;
  DampedOscillator sys(w, z, testing::kTwoPi, 0.0, 0.0, 0.0, 0.01);
  const Eigen::Vector2d x(0.03, -0.02);
  const Eigen::MatrixXd J = FiniteDifference::jacobian(sys, 0.7, x);
  Eigen::Matrix2d exact;
  exact << 0.0, 1.0, -w * w, -2.0 * z * w;
  EXPECT_LE((J - exact).cwiseAbs().maxCoeff(), 1e-8);
  const Eigen::Vector2d v(0.5, -2.0);
  const Eigen::VectorXd Av = FiniteDifference::directional_derivative(sys, 0.7, x, v);
  EXPECT_LE((Av - exact * v).cwiseAbs().maxCoeff(), 1e-8);
  // Step: the perturbation is eps * scale in the largest scaled component.
  EXPECT_DOUBLE_EQ(FiniteDifference::directional_step(sys, v, 1e-6), 1e-6 * 0.01 / 2.0);
  EXPECT_EQ(FiniteDifference::directional_derivative(sys, 0.7, x, Eigen::Vector2d::Zero()),
            Eigen::VectorXd::Zero(2));
}

TEST(FiniteDifference, RhsFailureThrowsPhysicsError) {
  testing::FailingSystem sys(0.0, -1);
  EXPECT_THROW(FiniteDifference::jacobian(sys, 1.0, Eigen::Vector2d(1.0, 0.0)), std::exception);
}

}  // namespace
}  // namespace rotorsweep
