#pragma once
/// \file VariationalSystem.hpp
/// The variational (tangent linear) equations of an OdeSystem along its own trajectory.

#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "engine/core/FiniteDifference.hpp"
#include "engine/core/OdeSystem.hpp"

namespace rotorsweep {

/// Augmented system of 2 n states z = [x; phi]:
///   x'   = f(psi, x)
///   phi' = A(psi, x) phi,   A = df/dx,
/// where A phi is the central directional derivative of f (FiniteDifference, step from fd_eps and
/// the state scales), so no explicit Jacobian is needed and a linear f is reproduced to roundoff.
/// Integrated from [x0; e_i] over one period it gives column i of the monodromy matrix.
///
/// Owns a clone of the base system. Scales: x_j keeps scale_j; phi_j gets scale_j / scale_i for
/// the seed column i (set_seed_column), the typical size of d x_j / d x0_i, so integrator
/// tolerances stay meaningful whatever the units. Each rhs costs 3 base rhs evaluations (1 when
/// phi = 0); rhs allocates nothing.
class VariationalSystem final : public OdeSystem {
 public:
  VariationalSystem(const OdeSystem& base, double fd_eps);

  /// Sets the phi scales for the monodromy column `i` (0 <= i < n).
  void set_seed_column(int i);

  /// The initial state [x0; e_i] of column i.
  Eigen::VectorXd seed(const Eigen::VectorXd& x0, int i) const;

  int size() const override { return 2 * n_; }
  int rhs(double psi, const Eigen::VectorXd& z, Eigen::VectorXd& zdot) override;
  const std::vector<StateInfo>& states() const override { return states_; }
  double period() const override { return base_->period(); }
  std::unique_ptr<OdeSystem> clone() const override;

  /// The base system's switching events, on x (the first n states), and its mode, so that the
  /// trajectory of a switching system is followed through its switches. phi is not jumped at
  /// a switch (no saltation matrix): exact where the right-hand side is continuous across the
  /// switch, an approximation otherwise.
  int num_events() const override { return base_->num_events(); }
  int event_direction(int i) const override { return base_->event_direction(i); }
  int events(double psi, const Eigen::VectorXd& z, Eigen::VectorXd& g) override;
  bool on_event(double psi, Eigen::VectorXd& z, const std::vector<int>& triggered) override;
  std::vector<int> mode() const override { return base_->mode(); }
  void set_mode(const std::vector<int>& m) override { base_->set_mode(m); }

  /// Base-system rhs evaluations made through this object.
  long base_evaluations() const { return base_evaluations_; }

 private:
  std::unique_ptr<OdeSystem> base_;
  int n_ = 0;
  double eps_ = 1e-6;
  std::vector<StateInfo> states_;
  Eigen::VectorXd x_, phi_, f_, aphi_;
  FiniteDifference::Workspace ws_;
  long base_evaluations_ = 0;
};

}  // namespace rotorsweep
