#pragma once
/// \file TestSystems.hpp
/// Small OdeSystems with known answers, shared by the analysis tests.

#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/core/OdeSystem.hpp"

namespace rotorsweep::testing {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

inline StateInfo displacement(const std::string& name, const std::string& dof, double scale = 1.0) {
  StateInfo s;
  s.name = name;
  s.dof = dof;
  s.blade = 0;
  s.scale = scale;
  return s;
}
inline StateInfo rate(const std::string& name, const std::string& dof, double scale = 1.0) {
  StateInfo s = displacement(name + "_rate", dof, scale);
  s.is_rate = true;
  return s;
}

/// Shared boilerplate: states, period, clone through the copy constructor.
template <class Derived>
class TestSystem : public OdeSystem {
 public:
  int size() const override { return static_cast<int>(states_.size()); }
  const std::vector<StateInfo>& states() const override { return states_; }
  double period() const override { return period_; }
  std::unique_ptr<OdeSystem> clone() const override {
    return std::make_unique<Derived>(static_cast<const Derived&>(*this));
  }

 protected:
  std::vector<StateInfo> states_;
  double period_ = kTwoPi;
};

/// x'' + 2 z w x' + w^2 x = c + f1 cos psi + f2 sin 2 psi   (x, x'), family "flap".
class DampedOscillator : public TestSystem<DampedOscillator> {
 public:
  DampedOscillator(double w, double z, double period = kTwoPi, double c = 0.0, double f1 = 0.0,
                   double f2 = 0.0, double scale = 1.0)
      : w_(w), z_(z), c_(c), f1_(f1), f2_(f2) {
    states_ = {displacement("x", "flap", scale), rate("x", "flap", scale)};
    period_ = period;
  }
  int rhs(double psi, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) override {
    ++rhs_count_;
    xdot[0] = x[1];
    xdot[1] = -2.0 * z_ * w_ * x[1] - w_ * w_ * x[0] + c_ + f1_ * std::cos(psi) +
              f2_ * std::sin(2.0 * psi);
    return 0;
  }
  /// Exact periodic response (x, x') at psi.
  Eigen::Vector2d periodic_solution(double psi) const {
    const std::complex<double> i(0.0, 1.0);
    auto response = [&](double n) { return 1.0 / (w_ * w_ - n * n + 2.0 * i * z_ * w_ * n); };
    // f1 cos psi = Re(f1 e^{i psi}); f2 sin 2 psi = Re(-i f2 e^{2 i psi})
    const std::complex<double> X1 = f1_ * response(1.0) * std::exp(i * psi);
    const std::complex<double> X2 = -i * f2_ * response(2.0) * std::exp(2.0 * i * psi);
    const double x = c_ / (w_ * w_) + X1.real() + X2.real();
    const double v = (i * X1).real() + (2.0 * i * X2).real();
    return {x, v};
  }
  double w_, z_, c_, f1_, f2_;
};

/// REFERENCE section 2: beta'' + (g/8)(1 + 4/3 mu sin psi) beta'
///   + [p^2 + (g/8)(4/3 mu cos psi + mu^2 sin 2 psi)] beta = 0.
class FlappingBlade : public TestSystem<FlappingBlade> {
 public:
  FlappingBlade(double gamma, double p, double mu) : g_(gamma), p_(p), mu_(mu) {
    states_ = {displacement("beta", "flap"), rate("beta", "flap")};
  }
  static void derivative(double g, double p, double mu, double psi, const double* x, double* xd) {
    const double c = (g / 8.0) * (1.0 + (4.0 / 3.0) * mu * std::sin(psi));
    const double k =
        p * p + (g / 8.0) * ((4.0 / 3.0) * mu * std::cos(psi) + mu * mu * std::sin(2.0 * psi));
    xd[0] = x[1];
    xd[1] = -c * x[1] - k * x[0];
  }
  int rhs(double psi, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) override {
    ++rhs_count_;
    derivative(g_, p_, mu_, psi, x.data(), xdot.data());
    return 0;
  }
  double g_, p_, mu_;
};

/// Mathieu equation x'' + (delta + eps cos psi) x = 0.
class Mathieu : public TestSystem<Mathieu> {
 public:
  Mathieu(double delta, double eps) : delta_(delta), eps_(eps) {
    states_ = {displacement("x", "flap"), rate("x", "flap")};
  }
  int rhs(double psi, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) override {
    ++rhs_count_;
    xdot[0] = x[1];
    xdot[1] = -(delta_ + eps_ * std::cos(psi)) * x[0];
    return 0;
  }
  double delta_, eps_;
};

/// Forced Duffing oscillator x'' + 2 z x' + w^2 x + e x^3 = f cos psi.
class Duffing : public TestSystem<Duffing> {
 public:
  Duffing(double w, double z, double e, double f) : w_(w), z_(z), e_(e), f_(f) {
    states_ = {displacement("x", "flap"), rate("x", "flap")};
  }
  int rhs(double psi, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) override {
    ++rhs_count_;
    xdot[0] = x[1];
    xdot[1] = -2.0 * z_ * x[1] - w_ * w_ * x[0] - e_ * x[0] * x[0] * x[0] + f_ * std::cos(psi);
    return 0;
  }
  double w_, z_, e_, f_;
};

/// Weakly coupled oscillators, one family each (e.g. {"flap", "lag", "flap"}), frequencies w_i,
/// damping ratios z_i, symmetric coupling k (x_i'' += -k (1 + a sin psi) x_j for j != i).
/// States: x_0, x_0', x_1, x_1', ...
class CoupledOscillators : public TestSystem<CoupledOscillators> {
 public:
  CoupledOscillators(std::vector<std::string> families, std::vector<double> w,
                     std::vector<double> z, double k, double a = 0.0, double period = kTwoPi)
      : w_(std::move(w)), z_(std::move(z)), k_(k), a_(a) {
    for (std::size_t i = 0; i < families.size(); ++i) {
      std::string name = "q";
      name += std::to_string(i);  // (not "q" + ...: GCC 12 -Wrestrict false positive)
      states_.push_back(displacement(name, families[i]));
      states_.push_back(rate(name, families[i]));
    }
    period_ = period;
  }
  int rhs(double psi, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) override {
    ++rhs_count_;
    const int m = static_cast<int>(w_.size());
    double sum = 0.0;
    for (int i = 0; i < m; ++i) sum += x[2 * i];
    const double kk = k_ * (1.0 + a_ * std::sin(psi));
    for (int i = 0; i < m; ++i) {
      xdot[2 * i] = x[2 * i + 1];
      xdot[2 * i + 1] =
          -2.0 * z_[i] * w_[i] * x[2 * i + 1] - w_[i] * w_[i] * x[2 * i] - kk * (sum - x[2 * i]);
    }
    return 0;
  }
  std::vector<double> w_, z_;
  double k_, a_;
};

/// A 6-state rigid blade (flap, lag, torsion), forward-flight-like periodic coefficients, 1/rev
/// and 2/rev forcing and a weak cubic stiffness: a stand-in for the rotor model in timing and
/// determinism tests.
class RigidBlade6 : public TestSystem<RigidBlade6> {
 public:
  explicit RigidBlade6(double mu = 0.3, double gamma = 5.5) : mu_(mu), g_(gamma) {
    states_ = {displacement("beta", "flap", 0.05),     rate("beta", "flap", 0.05),
               displacement("zeta", "lag", 0.01),      rate("zeta", "lag", 0.01),
               displacement("theta", "torsion", 0.01), rate("theta", "torsion", 0.01)};
  }
  int rhs(double psi, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) override {
    ++rhs_count_;
    const double s = std::sin(psi), c = std::cos(psi), s2 = std::sin(2.0 * psi);
    const double b = x[0], bd = x[1], z = x[2], zd = x[3], t = x[4], td = x[5];
    const double g8 = g_ / 8.0;
    const double ut = 1.0 + (4.0 / 3.0) * mu_ * s;  // tangential velocity factor
    const double theta = 0.14 + 0.02 * c - 0.05 * s + t;
    // flap: aerodynamic damping and stiffness, pitch-flap forcing, lag and torsion coupling
    xdot[0] = bd;
    xdot[1] = -g8 * ut * bd - (1.125 * 1.125 + g8 * ((4.0 / 3.0) * mu_ * c + mu_ * mu_ * s2)) * b +
              g8 * theta * (1.0 + 2.0 * mu_ * s + mu_ * mu_ * s * s) - 0.1 * zd * b -
              0.5 * b * b * b;
    // lag: soft in-plane, small structural and aerodynamic damping, Coriolis coupling 2 beta bd
    xdot[2] = zd;
    xdot[3] = -2.0 * 0.02 * 0.732 * zd - 0.732 * 0.732 * z + 2.0 * b * bd -
              0.05 * g8 * theta * (bd + mu_ * c * b) - 0.002 * ut;
    // torsion: stiff, lightly damped, propeller moment and flap coupling
    xdot[4] = td;
    xdot[5] = -2.0 * 0.03 * 3.17 * td - 3.17 * 3.17 * t - 0.2 * bd - 0.05 * s2 * t;
    return 0;
  }
  double mu_, g_;
};

/// Stays inside its state space until psi_fail, then returns `code` (< 0 fatal) or throws.
class FailingSystem : public TestSystem<FailingSystem> {
 public:
  FailingSystem(double psi_fail, int code, bool throws = false)
      : psi_fail_(psi_fail), code_(code), throws_(throws) {
    states_ = {displacement("x", "flap"), rate("x", "flap")};
  }
  int rhs(double psi, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) override {
    ++rhs_count_;
    if (psi > psi_fail_) {
      if (throws_) throw std::runtime_error("boom: the model exploded");
      return code_;
    }
    xdot[0] = x[1];
    xdot[1] = -x[0];
    return 0;
  }
  double psi_fail_;
  int code_;
  bool throws_;
};

}  // namespace rotorsweep::testing
