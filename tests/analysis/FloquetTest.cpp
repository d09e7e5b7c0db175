// Floquet analysis and constant-coefficient eigen-analysis on systems with known answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstring>

#include "engine/analysis/Assignment.hpp"
#include "engine/analysis/AveragedJacobian.hpp"
#include "engine/analysis/ConstantCoefficient.hpp"
#include "engine/analysis/Floquet.hpp"
#include "engine/core/SpecError.hpp"
#include "tests/analysis/TestSystems.hpp"

namespace rotorsweep {
namespace {

using namespace rotorsweep::testing;

/// The mode with the largest frequency (single-oscillator systems have one oscillatory mode).
const StabilityMode& oscillatory(const FloquetResult& r) {
  EXPECT_FALSE(r.modes.empty());
  return r.modes.back();
}

/// Independent monodromy of the flapping equation: classical fixed-step RK4, `steps` per rev.
/// With h = 2 pi / 20000 the global error is O(h^4) ~ 1e-14, far below the 1e-8 tested.
Eigen::Matrix2d rk4_flapping_monodromy(double g, double p, double mu, int steps) {
  Eigen::Matrix2d M;
  const double h = kTwoPi / steps;
  for (int col = 0; col < 2; ++col) {
    double x[2] = {col == 0 ? 1.0 : 0.0, col == 1 ? 1.0 : 0.0};
    for (int k = 0; k < steps; ++k) {
      const double t = k * h;
      double k1[2], k2[2], k3[2], k4[2], tmp[2];
      FlappingBlade::derivative(g, p, mu, t, x, k1);
      for (int i = 0; i < 2; ++i) tmp[i] = x[i] + 0.5 * h * k1[i];
      FlappingBlade::derivative(g, p, mu, t + 0.5 * h, tmp, k2);
      for (int i = 0; i < 2; ++i) tmp[i] = x[i] + 0.5 * h * k2[i];
      FlappingBlade::derivative(g, p, mu, t + 0.5 * h, tmp, k3);
      for (int i = 0; i < 2; ++i) tmp[i] = x[i] + h * k3[i];
      FlappingBlade::derivative(g, p, mu, t + h, tmp, k4);
      for (int i = 0; i < 2; ++i) x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    M(0, col) = x[0];
    M(1, col) = x[1];
  }
  return M;
}

// x'' + 2 z w x' + w^2 x = 0: s = -z w +- i w sqrt(1 - z^2). The eigen-analysis of the exact
// (central differences of a linear f) Jacobian is good to roundoff: 1e-10. Floquet goes through
// CVODE at rtol 1e-10 over one period and a logarithm: 1e-8. w = 1.0356 and 2.3 exceed 1/2 and
// 1 per rev, so the frequency must be resolved from the averaged Jacobian, not taken from
// arg(Lambda) alone.
TEST(Floquet, DampedOscillatorExponentsBothMethods) {
  for (const auto& [w, z] : std::vector<std::pair<double, double>>{
           {1.0356, 0.05}, {0.6, 0.3}, {2.3, 0.02}, {0.45, 0.0}, {1.5, 0.7}}) {
    DampedOscillator sys(w, z);
    const double sigma = -z * w, omega = w * std::sqrt(1.0 - z * z);
    const FloquetResult eig = constant_coefficient_modes(sys, Eigen::Vector2d::Zero());
    ASSERT_EQ(eig.modes.size(), 1u);
    EXPECT_NEAR(eig.modes[0].sigma, sigma, 1e-10) << w;
    EXPECT_NEAR(eig.modes[0].frequency_per_rev, omega, 1e-10) << w;
    EXPECT_NEAR(eig.modes[0].damping_ratio, z, 1e-10) << w;
    EXPECT_EQ(eig.modes[0].label, "flap1");

    const FloquetResult flo = floquet(sys, Eigen::Vector2d::Zero());
    ASSERT_EQ(flo.modes.size(), 1u) << w;
    const StabilityMode& m = flo.modes[0];
    EXPECT_NEAR(m.sigma, sigma, 1e-8) << w;
    EXPECT_NEAR(m.frequency_per_rev, omega, 1e-8) << w;
    EXPECT_NEAR(m.damping_ratio, z, 1e-8) << w;
    EXPECT_EQ(m.label, "flap1");
    // Multiplier and matrix: CVODE's global error over one period, up to 14.5 rad of phase
    // (w = 2.3) at rtol 1e-10, is a few 1e-9.
    EXPECT_NEAR(std::abs(m.multiplier - std::exp(kTwoPi * std::complex<double>(sigma, omega))), 0.0,
                1e-8);
    // The hover eigen-analysis' monodromy exp(2 pi A) is Floquet's.
    EXPECT_LE((eig.monodromy - flo.monodromy).cwiseAbs().maxCoeff(), 1e-8) << w;
  }
}

// Liouville (REFERENCE 2, class A): det Phi(2 pi) = exp(-gamma pi / 4) for every mu.
// Conditioning: det = M00 M11 - M01 M10 cancels; at mu = 1.6, gamma = 8 the entries reach 2.45
// for a determinant of 1.9e-3, so the entry error (~1e-10 relative at rtol 1e-10) becomes
// ~1e-9 absolute in the determinant (measured 1.04e-9). The 1e-9 check therefore runs at
// rtol 1e-11 (measured <= 4e-11 there); at the default rtol 1e-10 the relative error is checked
// at 1e-6 (measured <= 5.6e-7 at mu = 1.6, <= 7e-9 for mu <= 1).
TEST(Floquet, FlappingDeterminantIsLiouvilleForAllAdvanceRatios) {
  for (double gamma : {6.0, 8.0}) {
    for (double mu : {0.0, 0.5, 1.0, 1.6}) {
      FlappingBlade sys(gamma, 1.0, mu);
      const double exact = std::exp(-gamma * kPi / 4.0);
      FloquetOptions tight;
      tight.integ.rtol = 1e-11;
      tight.integ.atol = 1e-13;
      const FloquetResult r = floquet(sys, Eigen::Vector2d::Zero(), tight);
      EXPECT_NEAR(r.determinant, exact, 1e-9) << gamma << " " << mu;
      EXPECT_LE(r.summary.residual_norm, 1e-7);  // Liouville defect |ln det - T tr Abar|
      EXPECT_EQ(r.summary.termination, Termination::kOk);
      EXPECT_GT(r.summary.rhs_evaluations, 0);
      const FloquetResult d = floquet(sys, Eigen::Vector2d::Zero());
      EXPECT_NEAR(d.determinant / exact, 1.0, mu > 1.0 ? 1e-6 : 1e-8) << gamma << " " << mu;
    }
  }
}

// Hover (REFERENCE 2): s = -gamma/16 +- i sqrt(p^2 - (gamma/16)^2), from both methods; for
// p = 1.15 the frequency exceeds 1/rev and Floquet must resolve k = 1.
TEST(Floquet, HoverFlappingExponents) {
  for (double p : {1.0, 1.15}) {
    for (double gamma : {6.0, 8.0}) {
      FlappingBlade sys(gamma, p, 0.0);
      const double sigma = -gamma / 16.0;
      const double omega = std::sqrt(p * p - sigma * sigma);
      const FloquetResult flo = floquet(sys, Eigen::Vector2d::Zero());
      EXPECT_NEAR(oscillatory(flo).sigma, sigma, 1e-8);
      EXPECT_NEAR(oscillatory(flo).frequency_per_rev, omega, 1e-8) << p << " " << gamma;
      const FloquetResult eig = constant_coefficient_modes(sys, Eigen::Vector2d::Zero());
      EXPECT_NEAR(oscillatory(eig).sigma, sigma, 1e-8);
      EXPECT_NEAR(oscillatory(eig).frequency_per_rev, omega, 1e-8);
    }
  }
  // The reference's printed value: p = 1, gamma = 8 gives -0.5 +- 0.86603 i.
  FlappingBlade sys(8.0, 1.0, 0.0);
  EXPECT_NEAR(oscillatory(floquet(sys, Eigen::Vector2d::Zero())).frequency_per_rev, 0.86603, 1e-5);
}

// Forward flight: multipliers against an independent RK4 of the same equation (20000 steps per
// rev, error ~1e-14). CVODE at rtol 1e-10 agrees to 1e-8 on the matrix and on the multipliers
// (well separated eigenvalues: their condition number is O(1)).
TEST(Floquet, ForwardFlightMultipliersMatchIndependentRk4) {
  for (double mu : {0.5, 1.0, 1.6}) {
    for (const auto& [gamma, p] : std::vector<std::pair<double, double>>{{8.0, 1.0}, {6.0, 1.15}}) {
      FlappingBlade sys(gamma, p, mu);
      const FloquetResult r = floquet(sys, Eigen::Vector2d::Zero());
      const Eigen::Matrix2d M = rk4_flapping_monodromy(gamma, p, mu, 20000);
      EXPECT_LE((r.monodromy - M).cwiseAbs().maxCoeff(), 1e-8) << mu;
      const Eigen::VectorXcd ref = Eigen::EigenSolver<Eigen::Matrix2d>(M).eigenvalues();
      for (const StabilityMode& m : r.modes) {
        double best = 1e300;
        for (int i = 0; i < ref.size(); ++i) best = std::min(best, std::abs(m.multiplier - ref[i]));
        EXPECT_LE(best, 1e-8) << "mu " << mu << " multiplier " << m.multiplier;
        // exponent consistent with the multiplier: exp(s T) = Lambda
        EXPECT_NEAR(std::abs(std::exp(kTwoPi * std::complex<double>(m.sigma, m.frequency_per_rev)) -
                             m.multiplier),
                    0.0, 1e-12);
      }
    }
  }
}

// Mathieu x'' + (delta + eps cos psi) x = 0: the first tongue leaves delta = 1/4 (1/2 rev),
// where a multiplier is real, negative and |Lambda| > 1. A point between tongues has |Lambda| = 1
// (undamped: det = 1 exactly, to integration accuracy 1e-9).
TEST(Floquet, MathieuStabilityChart) {
  {
    Mathieu sys(0.25, 0.2);
    const FloquetResult r = floquet(sys, Eigen::Vector2d::Zero());
    double largest = 0.0;
    for (const auto& m : r.modes) largest = std::max(largest, std::abs(m.multiplier));
    EXPECT_GT(largest, 1.2);  // sigma ~ eps / 4 per rev: |Lambda| ~ exp(2 pi 0.05 * 2) ~ 1.37
    EXPECT_NEAR(r.determinant, 1.0, 1e-9);
    for (const auto& m : r.modes) {
      EXPECT_LT(m.multiplier.real(), 0.0);
      EXPECT_NEAR(m.multiplier.imag(), 0.0, 0.0);
      EXPECT_DOUBLE_EQ(m.frequency_per_rev, 0.5);
    }
  }
  {
    Mathieu sys(0.6, 0.2);
    const FloquetResult r = floquet(sys, Eigen::Vector2d::Zero());
    ASSERT_EQ(r.modes.size(), 1u);
    EXPECT_NEAR(std::abs(r.modes[0].multiplier), 1.0, 1e-9);
    EXPECT_NEAR(r.modes[0].sigma, 0.0, 1e-9);
    EXPECT_NEAR(r.determinant, 1.0, 1e-9);
    // Near sqrt(0.6) = 0.775 (the averaged frequency), not 1 - 0.775.
    EXPECT_NEAR(r.modes[0].frequency_per_rev, std::sqrt(0.6), 0.02);
  }
}

bool bit_equal(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

// Monodromy and modes are byte-identical for 1, 2 and 3 threads (columns computed in a
// different order and on different integrators).
TEST(Floquet, ThreadCountDoesNotChangeAnyBit) {
  RigidBlade6 sys(0.35);
  Eigen::VectorXd x0(6);
  x0 << 0.05, 0.01, -0.004, 0.001, 0.002, -0.003;
  FloquetOptions opt;
  opt.threads = 1;
  const FloquetResult one = floquet(sys, x0, opt);
  for (int threads : {2, 3, 6}) {
    opt.threads = threads;
    const FloquetResult many = floquet(sys, x0, opt);
    EXPECT_TRUE(bit_equal(one.monodromy, many.monodromy)) << threads;
    ASSERT_EQ(one.modes.size(), many.modes.size());
    EXPECT_EQ(std::memcmp(&one.determinant, &many.determinant, sizeof(double)), 0);
    EXPECT_EQ(one.summary.rhs_evaluations, many.summary.rhs_evaluations);
    for (std::size_t i = 0; i < one.modes.size(); ++i) {
      const auto &a = one.modes[i], &b = many.modes[i];
      EXPECT_EQ(a.label, b.label);
      EXPECT_EQ(std::memcmp(&a.multiplier, &b.multiplier, sizeof(a.multiplier)), 0);
      EXPECT_EQ(std::memcmp(&a.sigma, &b.sigma, sizeof(double)), 0);
      EXPECT_EQ(std::memcmp(&a.frequency_per_rev, &b.frequency_per_rev, sizeof(double)), 0);
      EXPECT_EQ(std::memcmp(a.eigenvector.data(), b.eigenvector.data(),
                            sizeof(std::complex<double>) * a.eigenvector.size()),
                0);
      EXPECT_EQ(a.participation, b.participation);
    }
  }
}

// Labelling by participation: weakly coupled flap (1.12/rev), lag (0.7/rev) and a second flap
// dof (2.8/rev), with periodic coupling; modes come out by frequency as lag1, flap1, flap2.
TEST(Floquet, LabelsWeaklyCoupledFamilies) {
  CoupledOscillators sys({"flap", "lag", "flap"}, {1.12, 0.7, 2.8}, {0.1, 0.02, 0.05}, 0.02, 0.5);
  const FloquetResult flo = floquet(sys, Eigen::VectorXd::Zero(6));
  const FloquetResult eig = constant_coefficient_modes(sys, Eigen::VectorXd::Zero(6));
  for (const FloquetResult* r : {&flo, &eig}) {
    ASSERT_EQ(r->modes.size(), 3u);
    EXPECT_EQ(r->modes[0].label, "lag1");
    EXPECT_EQ(r->modes[1].label, "flap1");
    EXPECT_EQ(r->modes[2].label, "flap2");
    EXPECT_NEAR(r->modes[0].frequency_per_rev, 0.7, 0.01);
    EXPECT_NEAR(r->modes[1].frequency_per_rev, 1.12, 0.01);
    EXPECT_NEAR(r->modes[2].frequency_per_rev, 2.8, 0.01);
    EXPECT_GT(r->modes[0].participation.at("lag"), 0.99);
    EXPECT_GT(r->modes[1].participation.at("flap"), 0.99);
    for (const auto& m : r->modes) {
      double total = 0.0;
      for (const auto& [family, share] : m.participation) total += share;
      EXPECT_NEAR(total, 1.0, 1e-14);
      EXPECT_NEAR(m.eigenvector.norm(), 1.0, 1e-14);
    }
  }
}

// Unnamed families are labelled "mode"; a first-order (real) state gives a frequency-0 mode.
TEST(Floquet, EmptyFamilyIsMode) {
  class FirstOrder : public TestSystem<FirstOrder> {
   public:
    FirstOrder() {
      StateInfo s;
      s.name = "lambda";
      states_ = {s};
    }
    int rhs(double, const Eigen::VectorXd& x, Eigen::VectorXd& xd) override {
      xd[0] = -0.3 * x[0];
      return 0;
    }
  };
  FirstOrder sys;
  const FloquetResult r = floquet(sys, Eigen::VectorXd::Zero(1));
  ASSERT_EQ(r.modes.size(), 1u);
  EXPECT_EQ(r.modes[0].label, "mode1");
  EXPECT_NEAR(r.modes[0].sigma, -0.3, 1e-9);
  EXPECT_EQ(r.modes[0].frequency_per_rev, 0.0);
  EXPECT_NEAR(r.modes[0].damping_ratio, 1.0, 1e-15);
}

// The averaged Jacobian of the flapping equation is the hover one (the 1/rev and 2/rev
// coefficients average out exactly with 64 points).
TEST(Floquet, AveragedJacobianOfFlappingEquation) {
  FlappingBlade sys(8.0, 1.1, 0.8);
  const Eigen::MatrixXd Abar =
      averaged_jacobian(sys, Eigen::Vector2d::Zero(), kTwoPi, IntegratorOptions{}, 1e-6);
  Eigen::Matrix2d exact;
  exact << 0.0, 1.0, -1.1 * 1.1, -1.0;
  EXPECT_LE((Abar - exact).cwiseAbs().maxCoeff(), 1e-9);
}

// A failing column surfaces as PhysicsError naming the lowest failing column, for any thread
// count (no exception may leave the OpenMP region).
TEST(Floquet, FailingColumnRaisesPhysicsError) {
  for (int threads : {1, 2}) {
    FailingSystem sys(3.0, -2);
    FloquetOptions opt;
    opt.threads = threads;
    try {
      floquet(sys, Eigen::Vector2d(1.0, 0.0), opt);
      FAIL() << "no exception";
    } catch (const PhysicsError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("monodromy column 0"), std::string::npos) << what;
      EXPECT_NE(what.find("CV_RHSFUNC_FAIL"), std::string::npos) << what;
    }
  }
}

TEST(Assignment, HungarianFindsTheOptimum) {
  Eigen::MatrixXd W(3, 3);
  W << 0.9, 0.8, 0.0, 0.85, 0.1, 0.0, 0.0, 0.0, 1.0;  // greedy would take (0,0) and lose
  const std::vector<int> p = max_weight_assignment(W);
  EXPECT_EQ(p, (std::vector<int>{1, 0, 2}));
}

}  // namespace
}  // namespace rotorsweep
