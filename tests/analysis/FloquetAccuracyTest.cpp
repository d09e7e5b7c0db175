/// The sigma error estimate and the refinement of engine/analysis/FloquetAccuracy.hpp on a
/// sampled periodic Jacobian with a known exact Floquet exponent.
///
/// A(psi) = a(psi) I + B, B = [[0, 1], [-w^2, 0]], commutes with itself at every azimuth, so
/// Phi(2 pi) = exp(int_0^{2 pi} a) exp(2 pi B) exactly and the exponents are mean(a) +- i w.
/// With a(psi) = c0 - c1 |sin psi| (kinks at 0 and pi, as the reverse-flow boundary gives),
/// mean(a) = c0 - 2 c1 / pi, here -1e-4: a lightly damped mode, target 1e-6. The monodromy of the
/// trigonometric interpolant of M samples has sigma = the M-point average of a (the interpolant's
/// mean), whose error for the kinked |sin psi| decays only as M^-2: a slow sampling the estimator
/// must see.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "engine/analysis/FloquetAccuracy.hpp"

namespace rotorsweep {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kC1 = 0.05, kC0 = 2.0 * kC1 / kPi - 1e-4, kW = 1.3;

std::vector<Eigen::MatrixXd> kinked_samples(int M) {
  std::vector<Eigen::MatrixXd> A(M);
  for (int j = 0; j < M; ++j) {
    const double psi = 2.0 * kPi * j / M;
    const double a = kC0 - kC1 * std::abs(std::sin(psi));
    A[j] = Eigen::Matrix2d{{a, 1.0}, {-kW * kW, a}};
  }
  return A;
}

std::vector<StateInfo> states() {
  return {make_state_info("x", "flap", false, -1, 1.0),
          make_state_info("x_rate", "flap", true, -1, 1.0)};
}

constexpr double kSigmaExact = kC0 - 2.0 * kC1 / kPi;

// The estimate bounds the actual error and shrinks with M like it (M^-2: x 1/9 per tripling).
TEST(FloquetAccuracy, EstimateBoundsTheSamplingError) {
  double previous = 0.0;
  for (int M : {27, 81, 243}) {
    const FloquetResult r = sampled_floquet(kinked_samples(M), states(), 1e-12);
    ASSERT_EQ(r.modes.size(), 1u);
    const auto& m = r.modes[0];
    EXPECT_NEAR(m.frequency_per_rev, kW, 1e-9);
    const double err = std::abs(m.sigma - kSigmaExact);
    EXPECT_GE(m.sigma_error, err) << "M=" << M;
    // Not grossly pessimistic either: the coarse (M / 3) error is ~9x the fine one.
    EXPECT_LE(m.sigma_error, 20.0 * err + 1e-10) << "M=" << M;
    if (previous > 0.0) {
      EXPECT_LT(m.sigma_error, previous / 5.0);
    }
    previous = m.sigma_error;
  }
}

// Where the estimate misses max(1e-6, 1 % |sigma|), the samples are tripled and a warning says
// so; what still misses after the last refinement is a warning too. M0 = 9: estimate ~3e-4,
// x 1/9 per tripling, so two refinements still miss 1e-6 and five meet it.
TEST(FloquetAccuracy, RefinesWhereTheEstimateMissesAndSaysSo) {
  std::vector<int> asked;
  const JacobianSampler sample = [&](int M) {
    asked.push_back(M);
    return kinked_samples(M);
  };
  const FloquetResult r = refined_sampled_floquet(sample, 9, states(), 1e-12, 2);
  EXPECT_EQ(asked, (std::vector<int>{9, 27, 81}));
  int refined = 0, missed = 0;
  for (const auto& w : r.summary.warnings) {
    if (w.find("refined to") != std::string::npos) ++refined;
    if (w.find("exceeds") != std::string::npos) ++missed;
  }
  EXPECT_EQ(refined, 2);
  const auto& m = r.modes.at(0);
  const double err = std::abs(m.sigma - kSigmaExact);
  EXPECT_GE(m.sigma_error, err);
  EXPECT_GT(m.sigma_error, damping_accuracy_target(m.sigma));
  EXPECT_EQ(missed, 1);

  // Enough refinements meet the target and then stop refining.
  asked.clear();
  const FloquetResult ok = refined_sampled_floquet(sample, 9, states(), 1e-12, 6);
  EXPECT_LE(ok.modes.at(0).sigma_error, damping_accuracy_target(ok.modes.at(0).sigma));
  EXPECT_LE(std::abs(ok.modes.at(0).sigma - kSigmaExact), ok.modes.at(0).sigma_error);
  EXPECT_LT(asked.size(), 7u);
}

}  // namespace
}  // namespace rotorsweep
