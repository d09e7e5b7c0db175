#pragma once
/// \file ParametricTestSystems.hpp
/// Small ParametricSystems with known answers, shared by the periodic-solver tests and the
/// benchmark.

#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "engine/core/ParametricSystem.hpp"

namespace rotorsweep::testing {

/// x'' + 2 z w x' + w^2 x + e x^3 = c + p_0 + f1 cos psi + f2 sin 2 psi, states (x, x'),
/// outputs y = (x, x^2). Constraint (m = 1, unless kNone: m = 0, p empty):
///   kMean:   <x> - target = 0
///   kSquare: <x^2> - target = 0
/// Linear (e = 0) closed forms: <x> = (c + p) / w^2 and
/// <x^2> = ((c + p) / w^2)^2 + (|X1|^2 + |X2|^2) / 2, X_n = f_n / (w^2 - n^2 + 2 i z w n).
class ForcedOscillator : public ParametricSystem {
 public:
  enum class Constraint { kNone, kMean, kSquare };
  ForcedOscillator(double w, double z, double c, double f1, double f2, Constraint con,
                   double target = 0.0, double e = 0.0, double scale = 1.0)
      : w_(w), z_(z), c_(c), f1_(f1), f2_(f2), e_(e), target_(target), con_(con) {
    states_ = {make_state_info("x", "flap", false, 0, scale),
               make_state_info("x_rate", "flap", true, 0, scale)};
  }
  int size() const override { return 2; }
  int num_parameters() const override { return con_ == Constraint::kNone ? 0 : 1; }
  int num_outputs() const override { return 2; }
  const std::vector<StateInfo>& states() const override { return states_; }
  /// The parameter is a force per unit mass: the state scale times 1/rad^2.
  double parameter_scale(int) const override { return states_[0].scale; }
  int rhs(double psi, const Eigen::VectorXd& x, const Eigen::VectorXd& p, Eigen::VectorXd& xdot,
          Eigen::VectorXd* y) override {
    ++rhs_count_;
    const double force =
        c_ + (p.size() > 0 ? p[0] : 0.0) + f1_ * std::cos(psi) + f2_ * std::sin(2.0 * psi);
    xdot[0] = x[1];
    xdot[1] = -2.0 * z_ * w_ * x[1] - w_ * w_ * x[0] - e_ * x[0] * x[0] * x[0] + force;
    if (y) {
      (*y)[0] = x[0];
      (*y)[1] = x[0] * x[0];
    }
    return 0;
  }
  void constraints(const Eigen::VectorXd& ybar, const Eigen::VectorXd&,
                   Eigen::Ref<Eigen::VectorXd> g) const override {
    if (con_ == Constraint::kMean) g[0] = ybar[0] - target_;
    if (con_ == Constraint::kSquare) g[0] = ybar[1] - target_;
  }
  std::unique_ptr<ParametricSystem> clone() const override {
    auto c = std::make_unique<ForcedOscillator>(*this);
    c->rhs_count_ = 0;
    return c;
  }
  /// Linear response amplitude |X_n| of the forcing f at n/rev.
  double amplitude(double f, double n) const {
    return std::abs(f / std::complex<double>(w_ * w_ - n * n, 2.0 * z_ * w_ * n));
  }
  /// Exact periodic (x, x') at psi for e = 0 and total constant forcing c + p.
  Eigen::Vector2d periodic_solution(double psi, double p) const {
    const std::complex<double> i(0.0, 1.0);
    auto response = [&](double n) { return 1.0 / (w_ * w_ - n * n + 2.0 * i * z_ * w_ * n); };
    const std::complex<double> X1 = f1_ * response(1.0) * std::exp(i * psi);
    const std::complex<double> X2 = -i * f2_ * response(2.0) * std::exp(2.0 * i * psi);
    return {(c_ + p) / (w_ * w_) + X1.real() + X2.real(), (i * X1).real() + (2.0 * i * X2).real()};
  }

  double w_, z_, c_, f1_, f2_, e_, target_;
  Constraint con_;
  std::vector<StateInfo> states_;
};

/// A chain of N coupled damped oscillators with 1/rev and 2/rev parametric stiffness and a
/// weak cubic spring (n = 2 N states: q_0, q_0', q_1, ...):
///   q_i'' + 2 z w_i q_i' + w_i^2 (1 + a cos psi + b sin 2 psi) q_i + e q_i^3
///     + k (2 q_i - q_{i-1} - q_{i+1}) = f cos(psi + i) + [i = 0] p_0 + [i = N-1] p_1
/// w_i = 1.3 + 1.5 i / N; outputs y = (q_0, q_{N-1}); constraints <q_0> = t0, <q_{N-1}> = t1.
/// Each rhs costs O(N).
class OscillatorChain : public ParametricSystem {
 public:
  explicit OscillatorChain(int oscillators, double a = 0.3, double b = 0.2, double e = 0.1)
      : N_(oscillators), a_(a), b_(b), e_(e) {
    for (int i = 0; i < N_; ++i) {
      std::string name = "q";
      name += std::to_string(i);  // (not "q" + ...: GCC 12 -Wrestrict false positive)
      states_.push_back(make_state_info(name, "flap", false, -1, 1.0));
      name += "_rate";
      states_.push_back(make_state_info(name, "flap", true, -1, 1.0));
      w_.push_back(1.3 + 1.5 * i / N_);
    }
  }
  int size() const override { return 2 * N_; }
  int num_parameters() const override { return 2; }
  int num_outputs() const override { return 2; }
  const std::vector<StateInfo>& states() const override { return states_; }
  int rhs(double psi, const Eigen::VectorXd& x, const Eigen::VectorXd& p, Eigen::VectorXd& xdot,
          Eigen::VectorXd* y) override {
    ++rhs_count_;
    const double mod = 1.0 + a_ * std::cos(psi) + b_ * std::sin(2.0 * psi);
    for (int i = 0; i < N_; ++i) {
      const double q = x[2 * i], qd = x[2 * i + 1];
      const double left = i > 0 ? x[2 * (i - 1)] : 0.0;
      const double right = i + 1 < N_ ? x[2 * (i + 1)] : 0.0;
      double force = f_ * std::cos(psi + i);
      if (i == 0) force += p[0];
      if (i == N_ - 1) force += p[1];
      xdot[2 * i] = qd;
      xdot[2 * i + 1] = -2.0 * z_ * w_[i] * qd - w_[i] * w_[i] * mod * q - e_ * q * q * q -
                        k_ * (2.0 * q - left - right) + force;
    }
    if (y) {
      (*y)[0] = x[0];
      (*y)[1] = x[2 * (N_ - 1)];
    }
    return 0;
  }
  void constraints(const Eigen::VectorXd& ybar, const Eigen::VectorXd&,
                   Eigen::Ref<Eigen::VectorXd> g) const override {
    g[0] = ybar[0] - t0_;
    g[1] = ybar[1] - t1_;
  }
  std::unique_ptr<ParametricSystem> clone() const override {
    auto c = std::make_unique<OscillatorChain>(*this);
    c->rhs_count_ = 0;
    return c;
  }

  int N_;
  double a_, b_, e_;
  double z_ = 0.05, k_ = 0.2, f_ = 0.3, t0_ = 0.1, t1_ = -0.05;
  std::vector<double> w_;
  std::vector<StateInfo> states_;
};

}  // namespace rotorsweep::testing

namespace rotorsweep::testing {

/// An OdeSystem seen as a ParametricSystem without parameters or outputs (m = k = 0), so that
/// the OdeSystems of TestSystems.hpp run through solve_periodic_orbit. Refers to `sys`.
class AsParametric : public ParametricSystem {
 public:
  explicit AsParametric(OdeSystem& sys) : sys_(&sys) {}
  int size() const override { return sys_->size(); }
  int num_parameters() const override { return 0; }
  int num_outputs() const override { return 0; }
  const std::vector<StateInfo>& states() const override { return sys_->states(); }
  int rhs(double psi, const Eigen::VectorXd& x, const Eigen::VectorXd&, Eigen::VectorXd& xdot,
          Eigen::VectorXd*) override {
    ++rhs_count_;
    return sys_->rhs(psi, x, xdot);
  }
  void constraints(const Eigen::VectorXd&, const Eigen::VectorXd&,
                   Eigen::Ref<Eigen::VectorXd>) const override {}
  /// Shares the OdeSystem (tests are single-threaded).
  std::unique_ptr<ParametricSystem> clone() const override {
    return std::make_unique<AsParametric>(*sys_);
  }

 private:
  OdeSystem* sys_;
};

}  // namespace rotorsweep::testing
