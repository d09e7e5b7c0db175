/// \file multiblade_test.cpp
/// Multiblade (Coleman) coordinates of the N-blade rotor (analysis::MultibladeCoordinates).
///
/// Exact (mathematical) relations: N = 3 identical uncoupled blades in hover with frozen
/// inflow: the fixed-frame matrix's eigenvalues are the rotating exponent s_R (collective) and
/// s_R +- i (cyclic), with the labels flap_collective, flap_progressive (omega_R + 1) and
/// flap_regressive (|omega_R - 1|) (Johnson, Helicopter Theory / Rotorcraft Aeromechanics,
/// multiblade coordinates; Hohenemser & Yin 1972).
/// Validation of the transform on the coupled rotor: 4 textbook blades in hover with
/// Pitt-Peters inflow (the cyclic inflow makes the rotating-frame coefficients periodic):
/// the fixed-frame matrix is time-invariant (isotropic rotor) and its eigenvalues equal the
/// Floquet exponents of the engine's N-blade damping analysis (multipliers exp(2 pi s)); the
/// differential mode, which the inflow does not see, keeps the frozen-inflow exponent
/// -gamma / 16 +- i sqrt(p^2 - (gamma / 16)^2) and is labelled flap_differential.

#include "engine/analysis/Multiblade.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <map>
#include <numbers>

#include "engine/core/Units.hpp"
#include "engine/jobs/JobSpec.hpp"
#include "engine/rotor/RotorModel.hpp"
#include "tests/physics/JobFixture.hpp"

namespace rotorsweep::test {
namespace {

constexpr double kPi = std::numbers::pi;

/// The model of a job, its hover equilibrium (Newton on x' = 0 at psi = 0) and A(psi).
struct HoverRotor {
  rotor::RotorModel model;
  rotor::RotorInputs in;
  Eigen::VectorXd x;
  explicit HoverRotor(const nlohmann::json& job)
      : model(jobs::rotor_config(jobs::parse_job_spec(job))) {
    in.theta0 = units::deg(job["trim"]["controls_deg"]["theta0"].get<double>());
    x = model.initial_state(in, 0.03);
    auto ws = model.workspace();
    Eigen::VectorXd f(model.size());
    for (int it = 0; it < 30; ++it) {
      model.rhs(0.0, x, in, f, ws);
      const Eigen::MatrixXd A = jacobian(0.0);
      const Eigen::VectorXd step = A.partialPivLu().solve(f);
      x -= step;
      if (step.norm() < 1e-14) break;
    }
  }
  Eigen::MatrixXd jacobian(double psi) const {
    auto ws = model.workspace();
    Eigen::MatrixXd A;
    long evals = 0;
    model.jacobian(psi, x, in, 1e-6, A, ws, evals);
    return A;
  }
};

TEST(Multiblade, ThreeUncoupledBladesShiftByOnePerRev) {
  auto job = textbook_flap_job(6.0, 1.1, 0.0);  // constant inflow: blades uncoupled
  job["rotor"]["blades"] = 3;
  job["numerics"] = {{"simulated_blades", "all"}};
  const HoverRotor h(job);
  ASSERT_EQ(h.model.size(), 6);
  const analysis::MultibladeCoordinates mbc(h.model.states());
  EXPECT_EQ(mbc.coordinates()[0], "flap.collective");
  const Eigen::MatrixXd A = h.jacobian(0.0);
  // The rotating exponent of one blade (its 2 x 2 block).
  const Eigen::Matrix2d B = A.block(0, 0, 2, 2);
  const auto eb = Eigen::EigenSolver<Eigen::Matrix2d>(B).eigenvalues();
  const std::complex<double> sR = eb(0).imag() > 0 ? eb(0) : eb(1);
  const auto modes = mbc.modes(mbc.fixed_frame_matrix(A, 0.4));
  ASSERT_EQ(modes.size(), 3u);
  int found = 0;
  for (const auto& m : modes) {
    const std::complex<double> s = m.exponent;
    if (m.label == "flap_collective") {
      EXPECT_LT(std::abs(s - sR), 1e-10);
      ++found;
    }
    if (m.label == "flap_progressive") {
      EXPECT_LT(std::abs(s - (sR + std::complex<double>(0.0, 1.0))), 1e-10);
      ++found;
    }
    if (m.label == "flap_regressive") {  // omega_R > 1: |omega_R - 1| = omega_R - 1
      EXPECT_LT(std::abs(s - (sR - std::complex<double>(0.0, 1.0))), 1e-10);
      ++found;
    }
  }
  EXPECT_EQ(found, 3);
}

TEST(Multiblade, HoverFixedFrameEigenvaluesAreTheFloquetExponents) {
  const double gamma = 6.0, p = 1.1;
  auto job = textbook_flap_job(gamma, p, 0.0);
  job["inflow"] = {{"model", "pitt_peters"}};
  job["aero"]["stations"] = 8;
  job["trim"]["controls_deg"]["theta0"] = 8.0;
  job["numerics"] = {{"stability_method", "floquet"}};
  const auto r = run_ok(job);
  ASSERT_EQ(r.at("status"), "ok");
  const HoverRotor h(job);
  ASSERT_EQ(h.model.size(), 4 * 2 + 3);
  const analysis::MultibladeCoordinates mbc(h.model.states());
  const Eigen::MatrixXd F0 = mbc.fixed_frame_matrix(h.jacobian(0.0), 0.0);
  const Eigen::MatrixXd F1 = mbc.fixed_frame_matrix(h.jacobian(0.9), 0.9);
  EXPECT_LT((F0 - F1).norm(), 1e-7 * F0.norm());  // time-invariant in the fixed frame
  auto distance = [&](std::complex<double> s) { return multiplier_distance(r, s); };
  const auto modes = mbc.modes(F0);
  int labelled = 0;
  std::string all;
  for (const auto& m : modes) {
    all += m.label + " ";
    EXPECT_LT(distance(m.exponent), 1e-6) << m.label << " " << m.exponent;
    if (m.label == "flap_differential") {
      EXPECT_NEAR(m.exponent.real(), -gamma / 16.0, 1e-7);
      EXPECT_NEAR(m.exponent.imag(), std::sqrt(p * p - gamma * gamma / 256.0), 1e-7);
    }
    for (const char* l :
         {"flap_collective", "flap_progressive", "flap_regressive", "flap_differential"})
      labelled += m.label == l;
  }
  EXPECT_EQ(labelled, 4) << all;
}

// Validation of the fixed-frame labels of the result (damping.modes[].fixed_frame): 4 flap-lag
// textbook blades (soft in-plane, lag 0.7/rev) in hover with Pitt-Peters inflow. The isotropic
// rotor's fixed-frame matrix A_F is time-invariant, so each Floquet mode is an eigenvalue of
// A_F with the fixed-frame frequency omega_F (Johnson, Rotorcraft Aeromechanics, 15.4;
// Hohenemser & Yin 1972): the result's label and omega_F (from the rotating-frame Floquet
// eigenvector and exponent) must equal those of A_F's eigenvector and eigenvalue, computed
// independently here, to the Floquet accuracy. The relations omega_F = omega_R + 1
// (progressive), |omega_R - 1| (regressive) are those of the uncoupled blades of
// ThreeUncoupledBladesShiftByOnePerRev; the soft-in-plane lag_regressive is 1 - omega_lag.
TEST(Multiblade, HoverFloquetModesCarryTheirFixedFrameLabels) {
  auto job = textbook_flap_job(6.0, 1.1, 0.0);
  job["rotor"]["blade"]["dofs"] = {"flap", "lag"};
  job["rotor"]["blade"]["lag_frequency_per_rev"] = 0.7;
  job["inflow"] = {{"model", "pitt_peters"}};
  job["aero"]["stations"] = 8;
  job["trim"]["controls_deg"]["theta0"] = 8.0;
  job["numerics"] = {{"stability_method", "floquet"}};
  const auto r = run_ok(job);
  ASSERT_EQ(r.at("status"), "ok");
  const HoverRotor h(job);
  ASSERT_EQ(h.model.size(), 4 * 4 + 3);
  const analysis::MultibladeCoordinates mbc(h.model.states());
  const auto fixed = mbc.modes(mbc.fixed_frame_matrix(h.jacobian(0.0), 0.0));
  std::map<std::string, int> seen;
  for (const auto& m : r["damping"]["modes"]) {
    ASSERT_TRUE(m.contains("fixed_frame")) << m.dump();
    const std::string label = m["fixed_frame"]["label"];
    const double omega_F = m["fixed_frame"]["frequency_per_rev"];
    const double sigma = m["sigma"];
    // The eigenvalue of A_F nearest the result's fixed-frame exponent, and its label. The
    // two cyclic inflow modes have |nu_c| = |nu_s| by symmetry, so only "inflow_" is compared.
    const std::complex<double> sF(sigma, omega_F);
    const analysis::FixedFrameMode* near = nullptr;
    for (const auto& f : fixed)
      if (!near || std::abs(f.exponent - sF) < std::abs(near->exponent - sF)) near = &f;
    ASSERT_NE(near, nullptr);
    EXPECT_LT(std::abs(near->exponent - sF), 1e-6) << label << " " << sF;
    if (label.rfind("inflow_", 0) == 0)
      EXPECT_EQ(near->label.rfind("inflow_", 0), 0u) << near->label;
    else
      EXPECT_EQ(near->label, label) << sF;
    ++seen[label];
    const double omega_R = m["frequency_per_rev"];
    if (label == "lag_regressive") {
      EXPECT_NEAR(omega_F, 1.0 - omega_R, 1e-12);
    }
    if (label == "flap_progressive") {
      EXPECT_NEAR(omega_F, omega_R + 1.0, 1e-12);
    }
  }
  for (const char* l :
       {"flap_collective", "flap_progressive", "flap_regressive", "flap_differential",
        "lag_collective", "lag_progressive", "lag_regressive", "lag_differential"})
    EXPECT_EQ(seen[l], 1) << l;
  int inflow = 0;
  for (const auto& [l, n] : seen) inflow += l.rfind("inflow_", 0) == 0 ? n : 0;
  int inflow_F = 0;
  for (const auto& f : fixed) inflow_F += f.label.rfind("inflow_", 0) == 0;
  EXPECT_EQ(inflow, inflow_F);
  EXPECT_GE(inflow, 2);  // nu0 and the cyclic inflow
  // Soft in-plane: the regressive lag mode is below 1/rev in the fixed frame, near 1 - 0.7.
  for (const auto& m : r["damping"]["modes"])
    if (m["fixed_frame"]["label"] == "lag_regressive") {
      EXPECT_NEAR(m["fixed_frame"]["frequency_per_rev"].get<double>(), 0.3, 0.05);
    }
}

}  // namespace
}  // namespace rotorsweep::test
