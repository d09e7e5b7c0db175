/// Participation factors and one-to-one labels (analysis/ModeLabelling) on linear systems
/// whose answer is known: uncoupled blocks participate 100 % in their own family whatever the
/// state scaling (Perez-Arriaga, Verghese & Schweppe, IEEE Trans. PAS 101, 1982: the
/// participation factor w_i v_i is invariant under state scaling and is the Kronecker delta
/// for a diagonal system).

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>

#include "engine/analysis/ConstantCoefficient.hpp"
#include "engine/analysis/Floquet.hpp"
#include "engine/analysis/ModeLabelling.hpp"
#include "tests/analysis/TestSystems.hpp"

namespace rotorsweep::testing {
namespace {

/// x' = A x with given state infos (constant coefficients).
class LinearSystem : public TestSystem<LinearSystem> {
 public:
  LinearSystem(Eigen::MatrixXd A, std::vector<StateInfo> st) : A_(std::move(A)) {
    states_ = std::move(st);
  }
  int rhs(double, const Eigen::VectorXd& x, Eigen::VectorXd& xd) override {
    xd = A_ * x;
    return 0;
  }
  Eigen::MatrixXd A_;
};

/// Second-order oscillators q_i'' + 2 z_i w_i q_i' + w_i^2 q_i + sum_j K_ij q_j = 0 in states
/// (q_0, q_0', q_1, q_1', ...), the coordinates q_i = c_i y_i rescaled by c_i (the system in y).
LinearSystem oscillators(const std::vector<std::string>& fam, const std::vector<double>& w,
                         const std::vector<double>& z, const Eigen::MatrixXd& K,
                         const std::vector<double>& c) {
  const int m = static_cast<int>(w.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * m, 2 * m);
  for (int i = 0; i < m; ++i) {
    A(2 * i, 2 * i + 1) = 1.0;
    A(2 * i + 1, 2 * i) = -w[i] * w[i];
    A(2 * i + 1, 2 * i + 1) = -2.0 * z[i] * w[i];
    for (int j = 0; j < m; ++j) A(2 * i + 1, 2 * j) -= K(i, j);
  }
  Eigen::VectorXd s(2 * m);
  for (int i = 0; i < m; ++i) s[2 * i] = s[2 * i + 1] = c[i];
  const Eigen::MatrixXd Ay = s.cwiseInverse().asDiagonal() * A * s.asDiagonal();
  std::vector<StateInfo> st;
  for (int i = 0; i < m; ++i) {
    std::string name = "q";
    name += std::to_string(i);  // (not "q" + ...: GCC 12 -Wrestrict false positive)
    st.push_back(displacement(name, fam[i]));
    st.push_back(rate(name, fam[i]));
  }
  return LinearSystem(Ay, st);
}

const StabilityMode& by_label(const FloquetResult& r, const std::string& label) {
  for (const auto& m : r.modes)
    if (m.label == label) return m;
  ADD_FAILURE() << "no mode " << label;
  return r.modes.front();
}

// Uncoupled flap, lag and torsion: each mode is 100 % its own family, for any scaling of the
// coordinates (here the torsion coordinate 1/1350 of the others, as the rigid blade's twist
// inertia is, and the lag one 1e3), by eigen-analysis and by Floquet.
TEST(ModeLabelling, UncoupledModesParticipateOnlyInTheirOwnFamily) {
  const Eigen::MatrixXd K0 = Eigen::MatrixXd::Zero(3, 3);
  for (const auto& c : {std::vector<double>{1, 1, 1}, std::vector<double>{1, 1e3, 1.0 / 1350}}) {
    auto sys = oscillators({"flap", "lag", "torsion"}, {1.15, 0.7, 3.5}, {0.2, 0.01, 0.05}, K0, c);
    const FloquetResult eig = constant_coefficient_modes(sys, Eigen::VectorXd::Zero(6));
    const FloquetResult flo = floquet(sys, Eigen::VectorXd::Zero(6));
    for (const FloquetResult* r : {&eig, &flo}) {
      ASSERT_EQ(r->modes.size(), 3u);
      for (const char* f : {"flap", "lag", "torsion"}) {
        const auto& m = by_label(*r, std::string(f) + "1");
        EXPECT_NEAR(m.participation.at(f), 1.0, 1e-9) << f;
        double total = 0.0;
        for (const auto& [family, share] : m.participation) total += share;
        EXPECT_NEAR(total, 1.0, 1e-14);
      }
      EXPECT_NEAR(by_label(*r, "lag1").frequency_per_rev, 0.7 * std::sqrt(1 - 1e-4), 1e-7);
      EXPECT_NEAR(by_label(*r, "torsion1").frequency_per_rev, 3.5 * std::sqrt(1 - 0.0025), 1e-7);
    }
  }
}

// Coupled: participations are the same whatever the scaling of the coordinates (the raw
// displacement amplitudes are not: with the torsion coordinate 1/1350 of the flap one, both
// modes of a flap-torsion pair look like torsion), and the labels stay one-to-one.
TEST(ModeLabelling, CoupledParticipationIsScaleFree) {
  Eigen::MatrixXd K(2, 2);
  K << 0.0, 0.4, 0.3, 0.0;  // flap-torsion coupling (non-symmetric, as aerodynamics makes it)
  const auto a = oscillators({"flap", "torsion"}, {1.15, 1.6}, {0.1, 0.02}, K, {1.0, 1.0});
  auto b = oscillators({"flap", "torsion"}, {1.15, 1.6}, {0.1, 0.02}, K, {1.0, 1.0 / 1350});
  auto ac = a;
  const FloquetResult ra = constant_coefficient_modes(ac, Eigen::VectorXd::Zero(4));
  const FloquetResult rb = constant_coefficient_modes(b, Eigen::VectorXd::Zero(4));
  ASSERT_EQ(ra.modes.size(), 2u);
  ASSERT_EQ(rb.modes.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(ra.modes[k].label, rb.modes[k].label);
    for (const char* f : {"flap", "torsion"})
      EXPECT_NEAR(ra.modes[k].participation.at(f), rb.modes[k].participation.at(f), 1e-8) << f;
  }
  EXPECT_EQ(ra.modes[0].label, "flap1");
  EXPECT_EQ(ra.modes[1].label, "torsion1");
  // Coupled for real: neither mode is pure.
  EXPECT_LT(ra.modes[0].participation.at("flap"), 0.99);
  EXPECT_GT(ra.modes[0].participation.at("flap"), 0.5);
}

// Participation of the 2 x 2 system x' = [[a, b], [c, d]] x in closed form: for the
// eigenvalue s, p_1 = (s - d) / (2 s - a - d) (the left-times-right product of the first
// state, Perez-Arriaga et al. 1982), the rest p_2 = 1 - p_1.
TEST(ModeLabelling, ParticipationOfATwoByTwoSystem) {
  Eigen::Matrix2d A;
  A << -0.3, 2.0, -1.5, -0.1;  // complex pair
  const Eigen::Matrix2d S = Eigen::Vector2d(1.0, 1e-3).asDiagonal();
  for (const Eigen::Matrix2d& M : {Eigen::Matrix2d(A), Eigen::Matrix2d(S.inverse() * A * S)}) {
    LinearSystem sys(M, {displacement("x", "flap"), displacement("y", "lag")});
    const FloquetResult r = constant_coefficient_modes(sys, Eigen::VectorXd::Zero(2));
    ASSERT_EQ(r.modes.size(), 1u);
    const std::complex<double> s(r.modes[0].sigma, r.modes[0].frequency_per_rev);
    const double p1 = std::abs((s - A(1, 1)) / (2.0 * s - A(0, 0) - A(1, 1)));
    const double p2 = std::abs((s - A(0, 0)) / (2.0 * s - A(0, 0) - A(1, 1)));
    EXPECT_NEAR(r.modes[0].participation.at("flap"), p1 / (p1 + p2), 1e-9);
    EXPECT_NEAR(r.modes[0].participation.at("lag"), p2 / (p1 + p2), 1e-9);
    // (A complex pair of a 2 x 2 system participates equally, |s - d| = |s - a|.)
    EXPECT_NEAR(r.modes[0].participation.at("flap"), 0.5, 1e-12);
    EXPECT_TRUE(r.modes[0].label == "flap1" || r.modes[0].label == "lag1") << r.modes[0].label;
  }
}

// Capacity: an overdamped lag dof gives two real modes; both are lag (lag1, lag2) and the
// flap pair is flap1, whatever the order by frequency.
TEST(ModeLabelling, RealModesShareTheirFamilysSlots) {
  const Eigen::MatrixXd K = Eigen::MatrixXd::Constant(2, 2, 0.01);
  auto sys = oscillators({"flap", "lag"}, {1.1, 0.7}, {0.05, 2.0}, K, {1.0, 1.0});
  const FloquetResult r = constant_coefficient_modes(sys, Eigen::VectorXd::Zero(4));
  ASSERT_EQ(r.modes.size(), 3u);
  EXPECT_EQ(r.modes[0].label, "lag1");
  EXPECT_EQ(r.modes[1].label, "lag2");
  EXPECT_EQ(r.modes[2].label, "flap1");
  EXPECT_EQ(r.modes[0].frequency_per_rev, 0.0);
  EXPECT_FALSE(r.modes[0].pair);
  EXPECT_TRUE(r.modes[2].pair);
}

}  // namespace
}  // namespace rotorsweep::testing
