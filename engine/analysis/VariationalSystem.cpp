#include "engine/analysis/VariationalSystem.hpp"

#include <stdexcept>

namespace rotorsweep {

VariationalSystem::VariationalSystem(const OdeSystem& base, double fd_eps)
    : base_(base.clone()), n_(base.size()), eps_(fd_eps) {
  if (!(fd_eps > 0.0)) throw std::invalid_argument("VariationalSystem: fd_eps must be > 0");
  const auto& info = base_->states();
  if (static_cast<int>(info.size()) != n_)
    throw std::invalid_argument("VariationalSystem: states() does not match size()");
  states_.reserve(2 * n_);
  for (const auto& s : info) states_.push_back(s);
  for (const auto& s : info) {
    StateInfo d = s;
    d.name = "d(" + s.name + ")/dx0";
    states_.push_back(d);
  }
  x_.setZero(n_);
  phi_.setZero(n_);
  f_.setZero(n_);
  aphi_.setZero(n_);
  ws_.resize(n_);
  set_seed_column(0);
}

void VariationalSystem::set_seed_column(int i) {
  if (i < 0 || i >= n_) throw std::out_of_range("VariationalSystem: seed column out of range");
  const auto& info = base_->states();
  for (int j = 0; j < n_; ++j) states_[n_ + j].scale = info[j].scale / info[i].scale;
}

Eigen::VectorXd VariationalSystem::seed(const Eigen::VectorXd& x0, int i) const {
  Eigen::VectorXd z = Eigen::VectorXd::Zero(2 * n_);
  z.head(n_) = x0;
  z[n_ + i] = 1.0;
  return z;
}

int VariationalSystem::rhs(double psi, const Eigen::VectorXd& z, Eigen::VectorXd& zdot) {
  ++rhs_count_;
  x_ = z.head(n_);
  phi_ = z.tail(n_);
  ++base_evaluations_;
  int rc = base_->rhs(psi, x_, f_);
  if (rc != 0) return rc;
  const bool zero = phi_.isZero(0.0);
  rc = FiniteDifference::directional_derivative(*base_, psi, x_, phi_, eps_, aphi_, ws_);
  if (!zero) base_evaluations_ += 2;
  if (rc != 0) return rc;
  zdot.head(n_) = f_;
  zdot.tail(n_) = aphi_;
  return 0;
}

int VariationalSystem::events(double psi, const Eigen::VectorXd& z, Eigen::VectorXd& g) {
  x_ = z.head(n_);
  return base_->events(psi, x_, g);
}

bool VariationalSystem::on_event(double psi, Eigen::VectorXd& z,
                                 const std::vector<int>& triggered) {
  x_ = z.head(n_);
  const bool changed = base_->on_event(psi, x_, triggered);
  if (changed) z.head(n_) = x_;
  return changed;
}

std::unique_ptr<OdeSystem> VariationalSystem::clone() const {
  auto c = std::make_unique<VariationalSystem>(*base_, eps_);
  c->states_ = states_;
  return c;
}

}  // namespace rotorsweep
