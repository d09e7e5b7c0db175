/// Structure of the rigid blade against closed forms: spring sizing, centrifugal frequencies
/// with hinge offset and precone, structural damping of an isolated mode, and the
/// conservative in-vacuo dynamics of the small-angle model with rotated and series springs.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "engine/structure/RigidBlade.hpp"
#include "tests/physics/JobFixture.hpp"

namespace rotorsweep::test {
namespace {

using structure::RigidBlade;
using structure::RigidBladeParams;

constexpr double kDeg = std::numbers::pi / 180.0;

double only_frequency(const nlohmann::json& r) {
  EXPECT_EQ(r.at("modes").size(), 1u);
  return r.at("modes")[0].at("frequency_per_rev").get<double>();
}

/// Uniform blade outboard of e with I_beta = 1: mass M = 3 / (1 - e)^2, first moment about
/// the hinge S = 1.5 / (1 - e), and its chordwise mass moment M (k_m c)^2 about the axis.
struct UniformBlade {
  double e, kmc;
  double mass() const { return 3.0 / ((1 - e) * (1 - e)); }
  double first_moment() const { return 1.5 / (1 - e); }
  double chord_inertia() const { return mass() * kmc * kmc; }
};

// Closed forms (Johnson 1980, 9.2 and 9.3) of the springs that give the rotating frequencies:
// flap nu_beta^2 = 1 + e S + K_beta (I_beta = 1, centrifugal stiffness I_beta + e S), lag
// nu_zeta^2 I_zeta = e S + K_zeta with I_zeta = 1 + M (k_m c)^2 (the chordwise mass adds to the
// lag inertia but not to its centrifugal stiffness), torsion nu_theta^2 I_f = I_f + K_theta
// (the propeller moment), I_f = M (k_m c)^2. Validation of the engine's centrifugal
// stiffness and inertia against the formula; the cg offset and the blade twist are zero.
TEST(SpringSizing, SpringsMatchTheClosedForms) {
  for (double e : {0.0, 0.05, 0.2}) {
    RigidBladeParams p;
    p.hinge_offset = e;
    p.flap_frequency = 1.3;
    p.lag_frequency = 0.732;
    p.torsion_frequency = 3.17;
    p.chord = 0.06;
    p.radius_of_gyration = 0.3;
    const RigidBlade blade(p);
    const UniformBlade u{e, 0.3 * 0.06};
    const double eS = e * u.first_moment();
    EXPECT_NEAR(blade.springs()[0], 1.3 * 1.3 - (1.0 + eS), 1e-12) << e;
    EXPECT_NEAR(blade.springs()[1], 0.732 * 0.732 * (1.0 + u.chord_inertia()) - eS, 1e-12) << e;
    EXPECT_NEAR(blade.springs()[2], (3.17 * 3.17 - 1.0) * u.chord_inertia(), 1e-12) << e;
    EXPECT_NEAR(blade.angle_inertia()[1], 1.0 + u.chord_inertia(), 1e-12) << e;
  }
}

// An articulated blade without springs: nu_beta^2 = 1 + (3/2) e / (1 - e) and
// nu_zeta^2 = (3/2) e / (1 - e) / (1 + M (k_m c)^2) for uniform mass (Johnson 1980, 9.2-9.3).
// Asking for exactly these frequencies leaves the springs at zero, so the in-vacuo
// frequency comes from the exact model's own centrifugal dynamics (its finite-difference
// Jacobian), checked against the formula.
TEST(CentrifugalFrequency, ArticulatedBladeWithHingeOffset) {
  for (double e : {0.04, 0.1}) {
    auto j = modes_job({"lag"}, e);
    const double c = std::numbers::pi * 0.07 / 4.0;  // the example's solidity and blades
    const UniformBlade u{e, 0.25 * c};               // default radius of gyration
    const double lag = std::sqrt(1.5 * e / (1 - e) / (1.0 + u.chord_inertia()));
    j["rotor"]["blade"]["lag_frequency_per_rev"] = lag;
    EXPECT_NEAR(only_frequency(run_ok(j)), lag, 1e-7) << e;
    EXPECT_GT(lag, 0.2);
    auto f = modes_job({"flap"}, e);
    const double flap = std::sqrt(1.0 + 1.5 * e / (1 - e));
    f["rotor"]["blade"]["flap_frequency_per_rev"] = flap;
    EXPECT_NEAR(only_frequency(run_ok(f)), flap, 1e-7) << e;
  }
}

// Springs are sized in the hub plane (beta = zeta = 0, zero pitch), where the inputs are the
// textbook rotating frequencies. With the flap held at a precone beta_p the exact lag
// stiffness about zeta = 0 is e S cos(beta_p) - sin^2(beta_p) (I_beta - M (k_m c)^2) + K_zeta
// (coned blade: centrifugal stiffness of a lag rotation about the tilted hinge), so
//   nu^2 = nu_zeta^2 - [e S (1 - cos beta_p) + sin^2 beta_p (1 - M (k_m c)^2)] / I_zeta
// (issue 8 item 9: 1.2971 for 1.3 at 5 deg). The small-angle model keeps terms to second
// order, and this change is third order: it gives nu_zeta.
TEST(CentrifugalFrequency, LagWithPreconeAndHeldFlap) {
  const double bp = 5.0 * kDeg, nu = 1.3;
  for (double e : {0.0, 0.05}) {
    for (bool small : {false, true}) {
      auto j = modes_job({"lag"}, e);
      j["rotor"]["precone_deg"] = 5.0;
      j["rotor"]["blade"]["lag_frequency_per_rev"] = nu;
      j["aero"]["small_angle"] = small;
      const double c = std::numbers::pi * 0.07 / 4.0;
      const UniformBlade u{e, 0.25 * c};
      const double Iz = 1.0 + u.chord_inertia();
      const double shift = (e * u.first_moment() * (1 - std::cos(bp)) +
                            std::sin(bp) * std::sin(bp) * (1.0 - u.chord_inertia())) /
                           Iz;
      const double expected = small ? nu : std::sqrt(nu * nu - shift);
      EXPECT_NEAR(only_frequency(run_ok(j)), expected, 1e-7) << "e " << e << " small " << small;
    }
  }
}

// Structural damping of an isolated mode in vacuo: M q'' + 2 zeta nu M q' + nu^2 M q = 0 has
// s = -zeta nu +- i nu sqrt(1 - zeta^2): the damping ratio reported equals the input.
TEST(StructuralDamping, IsolatedModeHasTheInputDampingRatio) {
  const struct {
    const char* dof;
    const char* freq;
    double nu;
  } cases[] = {{"flap", "flap_frequency_per_rev", 1.125},
               {"lag", "lag_frequency_per_rev", 0.732},
               {"torsion", "torsion_frequency_per_rev", 3.17}};
  for (const auto& c : cases) {
    for (double zeta : {0.02, 0.3}) {
      auto j = modes_job({c.dof}, 0.05);
      j["rotor"]["blade"]["damping"][c.dof] = zeta;
      const auto r = run_ok(j);
      ASSERT_EQ(r.at("modes").size(), 1u);
      const auto& m = r.at("modes")[0];
      EXPECT_NEAR(m.at("sigma").get<double>(), -zeta * c.nu, 1e-7) << c.dof;
      EXPECT_NEAR(m.at("frequency_per_rev").get<double>(), c.nu * std::sqrt(1 - zeta * zeta), 1e-7)
          << c.dof;
      EXPECT_NEAR(m.at("damping_ratio").get<double>(), zeta, 1e-7) << c.dof;
    }
  }
}

/// Exponents of the blade's in-vacuo equations linearized (central differences, here in
/// the test) about the equilibrium at constant root pitch theta; also returns the stiffness.
Eigen::VectorXcd in_vacuo_exponents(const RigidBlade& b, double theta, Eigen::MatrixXd& K) {
  const int n = b.num_dofs();
  structure::PitchInput pitch;
  pitch.theta = theta;
  auto force = [&](const structure::DofVec& q, const structure::DofVec& qd,
                   structure::DofMat* Mout) {
    structure::DofMat M;
    structure::DofVec f;
    b.structural(b.pose(b.angles(q, qd, pitch)), q, qd, M, f);
    if (Mout) *Mout = M;
    return f;
  };
  const structure::DofVec zero = structure::DofVec::Zero(n);
  auto jac = [&](const structure::DofVec& q, bool rates) {
    Eigen::MatrixXd J(n, n);
    const double h = 1e-6;
    for (int i = 0; i < n; ++i) {
      structure::DofVec a = rates ? zero : q, c = rates ? zero : q;
      a(i) += h;
      c(i) -= h;
      J.col(i) = (rates ? force(q, a, nullptr) - force(q, c, nullptr)
                        : force(a, zero, nullptr) - force(c, zero, nullptr)) /
                 (2 * h);
    }
    return J;
  };
  structure::DofVec q = zero;
  for (int it = 0; it < 20; ++it) q -= jac(q, false).lu().solve(force(q, zero, nullptr));
  EXPECT_LT(force(q, zero, nullptr).norm(), 1e-13);
  structure::DofMat M;
  force(q, zero, &M);
  K = -jac(q, false);
  const Eigen::MatrixXd C = -jac(q, true);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = -M.inverse() * K;
  A.bottomRightCorner(n, n) = -M.inverse() * C;
  return A.eigenvalues();
}

// In vacuo the rotating blade is a conservative gyroscopic system (Lagrangian, time-invariant
// at constant pitch): about its equilibrium the stiffness is symmetric (a Hessian) and every
// exponent imaginary. The small-angle model is the second-order truncation of the exact
// equations, i.e. the equations of the third-order Lagrangian, so it must keep both
// properties, with the springs rotated by the pitch (R = 1) or in series (R = 0.5) and their
// torsion moment kept (issue 8 item 7: it was dropped, leaving an unsymmetric stiffness).
TEST(Energy, InVacuoSmallAngleIsConservativeWithCoupledSprings) {
  for (bool small : {true, false}) {
    for (double R : {0.0, 0.5, 1.0}) {
      RigidBladeParams p;
      p.flap_frequency = 1.15;
      p.lag_frequency = 1.4;
      p.torsion_frequency = 3.5;
      p.hinge_offset = 0.04;
      p.precone = 2.5 * kDeg;
      p.cg_offset = 0.1;
      p.radius_of_gyration = 0.3;
      p.chord = 0.06;
      p.flap_lag_coupling = R;
      p.small_angle = small;
      const RigidBlade blade(p);
      Eigen::MatrixXd K;
      const Eigen::VectorXcd s = in_vacuo_exponents(blade, 8.0 * kDeg, K);
      EXPECT_LT((K - K.transpose()).norm(), 1e-8 * K.norm()) << "small " << small << " R " << R;
      for (int i = 0; i < s.size(); ++i) {
        EXPECT_NEAR(s(i).real(), 0.0, 1e-7) << "small " << small << " R " << R;
        EXPECT_GT(std::abs(s(i).imag()), 0.5);
      }
    }
  }
}

}  // namespace
}  // namespace rotorsweep::test
