#include "engine/inflow/PittPetersInflow.hpp"

#include <cmath>
#include <numbers>

namespace rotorsweep::inflow {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kCoupling = 15.0 * kPi / 64.0;
}  // namespace

PittPetersInflow::PittPetersInflow(double mu, double shaft_angle, bool constant_L, double nu_ref)
    : mu_(mu),
      lambda_climb_(mu * std::tan(shaft_angle)),
      constant_L_(constant_L),
      nu_ref_(nu_ref) {}

StateInfo PittPetersInflow::state_info(int i) const {
  static constexpr const char* kNames[3] = {"inflow.nu0", "inflow.nus", "inflow.nuc"};
  StateInfo s;
  s.name = kNames[i];
  s.dof = "inflow";
  s.unit = "1 (over Omega R)";
  s.scale = i == 0 ? 0.05 : 0.02;
  s.component = "inflow";
  return s;
}

double PittPetersInflow::lambda(double r, double psi, const double* s) const {
  return lambda_climb_ + s[0] + r * (s[1] * std::sin(psi) + s[2] * std::cos(psi));
}

Eigen::Matrix3d PittPetersInflow::apparent_mass() {
  return Eigen::Vector3d(8.0 / (3.0 * kPi), 16.0 / (45.0 * kPi), 16.0 / (45.0 * kPi)).asDiagonal();
}

Eigen::Matrix3d PittPetersInflow::gain(double X) {
  Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
  L(0, 0) = 0.5;
  L(0, 2) = -kCoupling * X;
  L(1, 1) = 2.0 * (1.0 + X * X);
  L(2, 0) = kCoupling * X;
  L(2, 2) = 2.0 * (1.0 - X * X);
  return L;
}

void PittPetersInflow::flow(double nu0, double& VT, double& V, double& X) const {
  const double lam = lambda_climb_ + nu0;
  VT = std::hypot(mu_, lam);
  V = VT > 0.0 ? (mu_ * mu_ + lam * (lam + nu0)) / VT : 0.0;
  // tan(chi / 2) = sin chi / (1 + cos chi) = mu / (V_T + lam); 0 in axial flow.
  X = mu_ > 0.0 ? mu_ / (VT + lam) : 0.0;
}

void PittPetersInflow::derivative(const InflowForcing& F, const double* s, double* sdot) const {
  double VT = 0.0, V = 0.0, X = 0.0;
  flow(constant_L_ ? nu_ref_ : s[0], VT, V, X);
  // L^-1 in closed form: the (0, c) block [[1/2, -a], [a, c]] and the lateral 1 / b.
  const double a = kCoupling * X, b = 2.0 * (1.0 + X * X), c = 2.0 * (1.0 - X * X);
  const double det = 0.5 * c + a * a;
  const double g0 = (c * s[0] + a * s[2]) / det;
  const double gs = s[1] / b;
  const double gc = (-a * s[0] + 0.5 * s[2]) / det;
  // With constant_L the first row keeps its own state (V_T frozen, nu0 free): the frozen
  // linear model about nu_ref.
  sdot[0] = (3.0 * kPi / 8.0) * (F.CT - VT * g0);
  sdot[1] = (45.0 * kPi / 16.0) * (F.CMx - V * gs);
  sdot[2] = (45.0 * kPi / 16.0) * (-F.CMy - V * gc);
}

}  // namespace rotorsweep::inflow
