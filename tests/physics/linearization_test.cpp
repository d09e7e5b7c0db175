/// The rigid blade's in-vacuo structural linearization (M, G, K about a state and pitch):
/// frequencies and Coriolis coupling against closed forms (validation) and the matrices
/// against finite differences of the structural right-hand side q'' = M^-1 f (consistency).

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "engine/structure/BladeModel.hpp"

namespace rotorsweep::test {
namespace {

using structure::DofMat;
using structure::DofVec;
using structure::PitchInput;
using structure::RigidBlade;
using structure::RigidBladeParams;
using structure::StructuralMatrices;

constexpr double kDeg = std::numbers::pi / 180.0;

/// Damped natural frequencies (/rev, ascending) of M x'' + G x' + K x = 0.
std::vector<double> frequencies(const StructuralMatrices& s) {
  const int n = int(s.M.rows());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = -s.M.ldlt().solve(s.K);
  A.bottomRightCorner(n, n) = -s.M.ldlt().solve(s.G);
  const Eigen::VectorXcd ev = A.eigenvalues();
  std::vector<double> f;
  for (int i = 0; i < 2 * n; ++i)
    if (ev(i).imag() > 0.0) f.push_back(ev(i).imag());
  std::sort(f.begin(), f.end());
  return f;
}

StructuralMatrices at_rest(const RigidBlade& b) {
  const DofVec z = DofVec::Zero(b.num_dofs());
  return b.linearize(z, z, PitchInput{});
}

// Hub plane, zero pitch, no cg offset or twist: flap, lag and torsion are uncoupled (the
// chordwise mass points have no flap-torsion product of inertia and the Coriolis flap-lag
// coupling vanishes at zero coning), so the in-vacuo frequencies of (M, G, K) are those the
// springs were sized for. Without springs they are the closed forms of the uniform blade
// (Johnson 1980, 9.2-9.3 and 9.4): nu_beta^2 = 1 + (3/2) e / (1 - e), nu_zeta^2 =
// (3/2) e / (1 - e) / (1 + M (k_m c)^2), M = 3 / (1 - e)^2, and the propeller moment
// nu_theta^2 = 1 of a thin section. Validation of the exact and small-angle matrices.
TEST(Linearization, HoverFrequenciesMatchTheSpringSizingAndTheClosedForms) {
  for (bool small : {false, true}) {
    for (double e : {0.0, 0.05, 0.15}) {
      RigidBladeParams p;
      p.small_angle = small;
      p.hinge_offset = e;
      p.chord = 0.06;
      p.radius_of_gyration = 0.3;
      p.flap_frequency = 1.2;
      p.lag_frequency = 0.73;
      p.torsion_frequency = 3.17;
      std::vector<double> f = frequencies(at_rest(RigidBlade(p)));
      ASSERT_EQ(f.size(), 3u);
      EXPECT_NEAR(f[0], 0.73, 1e-10) << small << " " << e;
      EXPECT_NEAR(f[1], 1.2, 1e-10) << small << " " << e;
      EXPECT_NEAR(f[2], 3.17, 1e-10) << small << " " << e;

      const double kmc = 0.3 * 0.06, mass = 3.0 / ((1 - e) * (1 - e));
      const double flap = std::sqrt(1.0 + 1.5 * e / (1 - e));
      const double lag = std::sqrt(1.5 * e / (1 - e) / (1.0 + mass * kmc * kmc));
      p.flap_frequency = flap;
      p.lag_frequency = lag;
      p.torsion_frequency = 1.0;
      const RigidBlade free(p);
      ASSERT_NEAR(free.springs()[0] + free.springs()[1] + free.springs()[2], 0.0, 1e-12);
      const StructuralMatrices s = at_rest(free);
      EXPECT_NEAR(std::sqrt(s.K(0, 0) / s.M(0, 0)), flap, 1e-12) << small << " " << e;
      EXPECT_NEAR(std::sqrt(std::max(0.0, s.K(1, 1)) / s.M(1, 1)), lag, 1e-12) << small;
      EXPECT_NEAR(s.K(2, 2) / s.M(2, 2), 1.0, 1e-12) << small << " " << e;
      EXPECT_NEAR(s.M(1, 1), 1.0 + mass * kmc * kmc, 1e-12) << small << " " << e;
    }
  }
}

// Central hinge, negligible chord (k_m c = 2.5e-6: its inertia is 1e-11 of I_beta), flap and
// lag about a coned state beta0 at rest. The lag hinge turns with the flap (T = Ry(-beta)
// Rz(-zeta)), so the line mass's kinetic energy is (1/2)[zeta'^2 + beta'^2 + 1 - 2 zeta' cos
// beta - (sin beta cos zeta + beta' sin zeta)^2] and Lagrange's equations linearized about
// (beta0, 0) give M = I, the Coriolis coupling G_zeta,beta = -G_beta,zeta = 2 sin beta0, the
// flap stiffness cos 2 beta0 + K_beta and the lag stiffness K_zeta - sin^2 beta0. The
// small-angle model's equations beta'' + beta (1 - 2 zeta') and zeta'' + 2 beta beta'
// (Ormiston and Hodges 1972) give G = 2 beta0, K = 1 + K_beta and K_zeta. Validation against
// these closed forms (derived here; the exact model's to all orders in beta0).
TEST(Linearization, CoriolisCouplingOfTheConedBlade) {
  for (bool small : {false, true}) {
    for (double beta0 : {2.0 * kDeg, 6.0 * kDeg}) {
      RigidBladeParams p;
      p.small_angle = small;
      p.dofs.torsion = false;
      p.chord = 1e-5;
      p.flap_frequency = 1.1;
      p.lag_frequency = 0.3;
      p.precone = beta0;
      const RigidBlade b(p);
      const double kb = b.springs()[0];
      ASSERT_NEAR(kb, 0.21, 1e-9);
      DofVec q(2), qd = DofVec::Zero(2);
      q << beta0, 0.0;
      const StructuralMatrices s = b.linearize(q, qd, PitchInput{});
      const double g = small ? 2.0 * beta0 : 2.0 * std::sin(beta0);
      const double kz = b.springs()[1];
      EXPECT_NEAR(s.G(1, 0), g, 1e-9) << small << " " << beta0;
      EXPECT_NEAR(s.G(0, 1), -g, 1e-9) << small << " " << beta0;
      EXPECT_NEAR(s.M(0, 0), 1.0, 1e-9);
      EXPECT_NEAR(s.M(1, 1), 1.0, 1e-9);
      EXPECT_NEAR(s.K(1, 1), kz - (small ? 0.0 : std::pow(std::sin(beta0), 2)), 1e-9);
      EXPECT_NEAR(s.K(0, 0), (small ? 1.0 : std::cos(2.0 * beta0)) + kb, 1e-9);
      EXPECT_NEAR(s.K(1, 0), 0.0, 1e-9);
      EXPECT_NEAR(s.K(0, 1), 0.0, 1e-9);
    }
  }
}

/// q'' = M(q)^-1 f(q, q') of the blade at the pitch input.
DofVec free_acceleration(const RigidBlade& b, const DofVec& q, const DofVec& qd,
                         const PitchInput& pitch) {
  DofMat M;
  DofVec f;
  b.structural(b.pose(b.angles(q, qd, pitch)), q, qd, M, f);
  return M.ldlt().solve(f);
}

// Consistency (two computations of the engine): d q''/dq = -M^-1 K and d q''/dq' = -M^-1 G
// against central differences of the structural right-hand side, at a general state (coned,
// lagged, twisted, moving, with hinge offset, cg offset, twist, series springs, pitch-flap
// and pitch-lag couplings, dampers, time-varying pitch) of the exact and small-angle models.
// Central differences with h = 1e-5 are accurate to about h^2 |q''''| + eps / h, 1e-10 here.
TEST(Linearization, MatchesFiniteDifferencesOfTheStructuralRightHandSide) {
  for (bool small : {false, true}) {
    RigidBladeParams p;
    p.small_angle = small;
    p.hinge_offset = 0.08;
    p.twist = -8.0 * kDeg;
    p.chord = 0.07;
    p.cg_offset = 0.05;
    p.radius_of_gyration = 0.28;
    p.flap_lag_coupling = 0.6;
    p.pitch_flap = 0.2;
    p.pitch_lag = -0.1;
    p.precone = 3.0 * kDeg;
    p.flap_frequency = 1.15;
    p.lag_frequency = 0.7;
    p.torsion_frequency = 3.5;
    p.damping_flap = 0.01;
    p.damping_lag = 0.02;
    p.damping_torsion = 0.03;
    const RigidBlade b(p);
    DofVec q(3), qd(3);
    q << 0.09, -0.04, 0.03;
    qd << 0.1, -0.05, 0.2;
    const PitchInput pitch{0.15, 0.05, -0.02};
    const StructuralMatrices s = b.linearize(q, qd, pitch);
    const Eigen::MatrixXd dq = -s.M.ldlt().solve(s.K), dqd = -s.M.ldlt().solve(s.G);
    const double h = 1e-5;
    for (int j = 0; j < 3; ++j) {
      DofVec qp = q, qm = q, vp = qd, vm = qd;
      qp(j) += h;
      qm(j) -= h;
      vp(j) += h;
      vm(j) -= h;
      const Eigen::VectorXd fd_q =
          (free_acceleration(b, qp, qd, pitch) - free_acceleration(b, qm, qd, pitch)) / (2 * h);
      const Eigen::VectorXd fd_v =
          (free_acceleration(b, q, vp, pitch) - free_acceleration(b, q, vm, pitch)) / (2 * h);
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(dq(i, j), fd_q(i), 1e-8 * (1.0 + std::abs(fd_q(i)))) << small << i << j;
        EXPECT_NEAR(dqd(i, j), fd_v(i), 1e-8 * (1.0 + std::abs(fd_v(i)))) << small << i << j;
      }
    }
    // The family's member gives the same matrices.
    const structure::BladeModel model = b;
    const auto viaFamily = structure::linearize(model, q, qd, pitch);
    ASSERT_TRUE(viaFamily.has_value());
    EXPECT_EQ((viaFamily->K - s.K).norm(), 0.0);
  }
}

}  // namespace
}  // namespace rotorsweep::test
