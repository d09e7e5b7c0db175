#pragma once
/// \file BoundSystem.hpp
/// OdeSystem adapters over a ParametricSystem with its parameters p fixed, so that CVODE,
/// Floquet, the monodromy and sample_periodic work on it unchanged:
///   BoundSystem             x' = f(psi, x; p)
///   OutputQuadratureSystem  [x; q]' = [f(psi, x; p); y(psi, x; p)]   (q = int y dpsi)
///
/// An adapter either refers to a system it does not own (the solvers' use: the rhs calls are
/// counted by that system) or owns one; clone() always gives an adapter that owns a clone of the
/// underlying system (an independent copy for another thread).

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/OdeSystem.hpp"
#include "engine/core/ParametricSystem.hpp"

namespace rotorsweep {

/// x' = f(psi, x; p) with p fixed.
class BoundSystem : public OdeSystem {
 public:
  /// Refers to `sys` (which must outlive the adapter); `period` in rad (0: constant
  /// coefficients).
  BoundSystem(ParametricSystem& sys, Eigen::VectorXd p, double period)
      : sys_(&sys), p_(std::move(p)), period_(period) {}
  /// Owns `sys`.
  BoundSystem(std::unique_ptr<ParametricSystem> sys, Eigen::VectorXd p, double period)
      : owned_(std::move(sys)), sys_(owned_.get()), p_(std::move(p)), period_(period) {}

  int size() const override { return sys_->size(); }
  const std::vector<StateInfo>& states() const override { return sys_->states(); }
  double period() const override { return period_; }
  int rhs(double psi, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) override {
    ++rhs_count_;
    return sys_->rhs(psi, x, p_, xdot, nullptr);
  }
  std::unique_ptr<OdeSystem> clone() const override {
    auto c = std::make_unique<BoundSystem>(sys_->clone(), p_, period_);
    c->set_mode(mode());
    return c;
  }
  int num_events() const override { return sys_->num_events(); }
  int event_direction(int i) const override { return sys_->event_direction(i); }
  int events(double psi, const Eigen::VectorXd& x, Eigen::VectorXd& g) override {
    return sys_->events(psi, x, p_, g);
  }
  bool on_event(double psi, Eigen::VectorXd& x, const std::vector<int>& triggered) override {
    return sys_->on_event(psi, x, p_, triggered);
  }
  std::vector<int> mode() const override { return sys_->mode(); }
  void set_mode(const std::vector<int>& m) override { sys_->set_mode(m); }

  const Eigen::VectorXd& parameters() const { return p_; }
  void set_parameters(const Eigen::VectorXd& p) { p_ = p; }
  ParametricSystem& system() const { return *sys_; }

 private:
  std::unique_ptr<ParametricSystem> owned_;
  ParametricSystem* sys_;
  Eigen::VectorXd p_;
  double period_;
};

/// [x; q]' = [f(psi, x; p); y(psi, x; p)]: the n states followed by the k output quadratures
/// q_i = int y_i dpsi (so <y> = q(T) / T from q(0) = 0). The quadrature states are named
/// "quadrature.<i>", family empty, with scale `quadrature_scale` (CVODE's atol is relative to it).
class OutputQuadratureSystem : public OdeSystem {
 public:
  OutputQuadratureSystem(ParametricSystem& sys, Eigen::VectorXd p, double period,
                         double quadrature_scale = 1.0)
      : sys_(&sys), p_(std::move(p)), period_(period), qscale_(quadrature_scale) {
    init();
  }
  OutputQuadratureSystem(std::unique_ptr<ParametricSystem> sys, Eigen::VectorXd p, double period,
                         double quadrature_scale = 1.0)
      : owned_(std::move(sys)),
        sys_(owned_.get()),
        p_(std::move(p)),
        period_(period),
        qscale_(quadrature_scale) {
    init();
  }

  int size() const override { return n_ + k_; }
  const std::vector<StateInfo>& states() const override { return info_; }
  double period() const override { return period_; }
  int rhs(double psi, const Eigen::VectorXd& xq, Eigen::VectorXd& xqdot) override {
    ++rhs_count_;
    x_ = xq.head(n_);
    const int flag = sys_->rhs(psi, x_, p_, xdot_, k_ > 0 ? &y_ : nullptr);
    if (flag != 0) return flag;
    xqdot.head(n_) = xdot_;
    if (k_ > 0) xqdot.tail(k_) = y_;
    return 0;
  }
  std::unique_ptr<OdeSystem> clone() const override {
    auto c = std::make_unique<OutputQuadratureSystem>(sys_->clone(), p_, period_, qscale_);
    c->set_mode(mode());
    return c;
  }
  /// Events of the system on the first n states (the quadratures never switch).
  int num_events() const override { return sys_->num_events(); }
  int event_direction(int i) const override { return sys_->event_direction(i); }
  int events(double psi, const Eigen::VectorXd& xq, Eigen::VectorXd& g) override {
    x_ = xq.head(n_);
    return sys_->events(psi, x_, p_, g);
  }
  bool on_event(double psi, Eigen::VectorXd& xq, const std::vector<int>& triggered) override {
    x_ = xq.head(n_);
    const bool changed = sys_->on_event(psi, x_, p_, triggered);
    if (changed) xq.head(n_) = x_;
    return changed;
  }
  std::vector<int> mode() const override { return sys_->mode(); }
  void set_mode(const std::vector<int>& m) override { sys_->set_mode(m); }

  const Eigen::VectorXd& parameters() const { return p_; }
  void set_parameters(const Eigen::VectorXd& p) { p_ = p; }
  ParametricSystem& system() const { return *sys_; }

 private:
  void init() {
    n_ = sys_->size();
    k_ = sys_->num_outputs();
    info_ = sys_->states();
    for (int i = 0; i < k_; ++i) {
      std::string name = "quadrature.";
      name += std::to_string(i);  // (not "..." + ...: GCC 12 -Wrestrict false positive)
      StateInfo q;
      q.name = name;
      q.scale = qscale_;
      info_.push_back(q);
    }
    x_.resize(n_);
    xdot_.resize(n_);
    y_.resize(k_);
  }
  std::unique_ptr<ParametricSystem> owned_;
  ParametricSystem* sys_;
  Eigen::VectorXd p_;
  double period_;
  double qscale_;
  int n_ = 0, k_ = 0;
  std::vector<StateInfo> info_;
  Eigen::VectorXd x_, xdot_, y_;
};

}  // namespace rotorsweep
