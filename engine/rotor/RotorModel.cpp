#include "engine/rotor/RotorModel.hpp"

#include <cmath>

#include "engine/core/GaussLegendre.hpp"
#include "engine/core/Units.hpp"

namespace rotorsweep::rotor {

using structure::DofMat;
using structure::DofVec;

RotorModel::RotorModel(const RotorConfig& config)
    : config_(config),
      blade_(config.blade),
      section_(config.airfoil, config.aero, config.lock_number, config.blade.chord),
      inflow_(config.inflow, config.advance_ratio, config.shaft_angle) {
  ndof_ = blade_.num_dofs();
  size_ = config_.simulated_blades * 2 * ndof_;
  for (int m = 0; m < config_.simulated_blades; ++m) {
    for (int half = 0; half < 2; ++half) {
      for (int i = 0; i < ndof_; ++i) {
        StateInfo s;
        const std::string& dof = blade_.dof_names()[i];
        s.name = "blade" + std::to_string(m) + "." + dof + (half ? "_rate" : "");
        s.dof = dof;
        s.is_rate = half == 1;
        s.blade = m;
        s.scale = 1.0;
        states_.push_back(s);
      }
    }
  }
  // Lifting span from max(cutout, hinge) to B; drag-only span from B to the tip.
  const double r0 = std::max(config_.root_cutout, config_.blade.hinge_offset);
  const GaussRule lift = gauss_legendre(config_.aero.stations, r0, config_.tip_loss);
  for (int i = 0; i < config_.aero.stations; ++i)
    stations_.push_back({lift.nodes[i], lift.weights[i], true});
  if (config_.tip_loss < 1.0) {
    const int n = std::max(2, config_.aero.stations / 4);
    const GaussRule drag = gauss_legendre(n, config_.tip_loss, 1.0);
    for (int i = 0; i < n; ++i) stations_.push_back({drag.nodes[i], drag.weights[i], false});
  }
}

double RotorModel::period() const {
  const bool constant = config_.advance_ratio == 0.0 && inputs_.theta1c == 0.0 &&
                        inputs_.theta1s == 0.0 && config_.excitation.empty();
  return constant ? 0.0 : units::kTwoPi;
}

std::unique_ptr<OdeSystem> RotorModel::clone() const {
  auto copy = std::make_unique<RotorModel>(*this);
  copy->rhs_count_ = 0;
  return copy;
}

double RotorModel::coefficient_factor() const {
  return units::coefficient_factor(config_.solidity, config_.airfoil.lift_slope,
                                   config_.lock_number);
}

structure::PitchInput RotorModel::pitch_input(double psi_m) const {
  return pitch_input(psi_m, std::cos(psi_m), std::sin(psi_m));
}

structure::PitchInput RotorModel::pitch_input(double psi_m, double c, double s) const {
  structure::PitchInput p;
  p.theta = inputs_.theta0 + inputs_.theta1c * c + inputs_.theta1s * s;
  p.theta_dot = -inputs_.theta1c * s + inputs_.theta1s * c;
  p.theta_ddot = -inputs_.theta1c * c - inputs_.theta1s * s;
  for (const auto& e : config_.excitation) {
    const double arg = e.harmonic * psi_m - e.phase;
    const double n = e.harmonic;
    p.theta += e.amplitude * std::cos(arg);
    p.theta_dot -= e.amplitude * n * std::sin(arg);
    p.theta_ddot -= e.amplitude * n * n * std::cos(arg);
  }
  return p;
}

void RotorModel::blade_equations(double psi_m, const DofVec& q, const DofVec& qd, DofMat& M,
                                 DofVec& f, std::vector<aero::SectionLoads>* loads,
                                 std::vector<structure::PointKinematics>* kin,
                                 Observed* obs) const {
  const double cpsi = std::cos(psi_m), spsi = std::sin(psi_m);
  const auto pose = blade_.pose(blade_.angles(q, qd, pitch_input(psi_m, cpsi, spsi)));
  blade_.structural(pose, q, qd, M, f);
  if (!config_.aerodynamics) return;
  structure::PointKinematics pk;
  const double mu = config_.advance_ratio;
  for (std::size_t k = 0; k < stations_.size(); ++k) {
    const Station& st = stations_[k];
    blade_.point(st.r, 0.0, pose, pk);
    const Eigen::Vector3d air(mu * cpsi, -mu * spsi,
                              -inflow_.lambda(st.r, psi_m, inputs_.lambda_i));
    const aero::SectionLoads L = section_.loads(pk, air, st.lifting);
    f.noalias() += st.weight * (pk.J.transpose() * L.force);
    f.noalias() += (st.weight * L.moment) * pk.pitch_rate_dq.transpose();
    if (L.am_mass != 0.0) {
      const DofVec j = pk.J.transpose() * L.normal;
      const DofVec d = pk.pitch_rate_dq.transpose();
      M.noalias() += (st.weight * L.am_mass) *
                     (j * j.transpose() + L.am_offset * (j * d.transpose() + d * j.transpose()) +
                      L.am_inertia * d * d.transpose());
    }
    if (loads) (*loads)[k] = L;
    if (kin) (*kin)[k] = pk;
    if (obs) {
      // Steady parts only: the apparent-mass acceleration terms average out over a period.
      obs->Fz += st.weight * L.force.z();
      obs->Mz +=
          st.weight * (pk.p.x() * L.force.y() - pk.p.y() * L.force.x() + L.moment * pk.frame(2, 0));
    }
  }
}

int RotorModel::rhs(double psi, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) {
  return evaluate(psi, x, xdot, nullptr);
}

int RotorModel::rhs_observed(double psi, const Eigen::VectorXd& x, Eigen::VectorXd& xdot,
                             Observed& obs) {
  obs = Observed{};
  const int rc = evaluate(psi, x, xdot, &obs);
  const int ib = blade_.dof_index("flap");
  obs.beta = ib >= 0 ? x(ib) : config_.blade.precone;
  obs.beta_cos = obs.beta * std::cos(psi);
  obs.beta_sin = obs.beta * std::sin(psi);
  return rc;
}

int RotorModel::evaluate(double psi, const Eigen::VectorXd& x, Eigen::VectorXd& xdot,
                         Observed* obs) {
  ++rhs_count_;
  DofMat M(ndof_, ndof_);
  DofVec f(ndof_);
  for (int m = 0; m < config_.simulated_blades; ++m) {
    const int off = blade_offset(m);
    const DofVec q = x.segment(off, ndof_);
    const DofVec qd = x.segment(off + ndof_, ndof_);
    const double psi_m = psi + units::kTwoPi * m / config_.blades;
    blade_equations(psi_m, q, qd, M, f, nullptr, nullptr, m == 0 ? obs : nullptr);
    const DofVec qdd = M.llt().solve(f);
    if (!qdd.allFinite()) return 1;  // recoverable: the integrator retries a smaller step
    xdot.segment(off, ndof_) = qd;
    xdot.segment(off + ndof_, ndof_) = qdd;
  }
  return 0;
}

BladeLoads RotorModel::blade_loads(double psi, const Eigen::VectorXd& x, int m) const {
  BladeLoads out;
  const int off = blade_offset(m);
  const DofVec q = x.segment(off, ndof_);
  const DofVec qd = x.segment(off + ndof_, ndof_);
  const double psi_m = psi + units::kTwoPi * m / config_.blades;
  DofMat M(ndof_, ndof_);
  DofVec f(ndof_);
  std::vector<aero::SectionLoads> loads(stations_.size());
  std::vector<structure::PointKinematics> kin(stations_.size());
  blade_equations(psi_m, q, qd, M, f, &loads, &kin);
  const DofVec qdd = M.llt().solve(f);
  const auto ang = blade_.angles(q, qd, pitch_input(psi_m));
  Eigen::Vector3d fi, mi;
  blade_.inertial_resultant(blade_.pose(ang), qdd, fi, mi);
  if (config_.aerodynamics) {
    for (std::size_t k = 0; k < stations_.size(); ++k) {
      const auto& L = loads[k];
      const auto& pk = kin[k];
      Eigen::Vector3d force = L.force;
      double moment = L.moment;
      if (L.am_mass != 0.0) {  // acceleration part of the noncirculatory loads
        const double an = L.normal.dot(pk.J * qdd);
        const double dq = pk.pitch_rate_dq.dot(qdd);
        force -= L.am_mass * (an + L.am_offset * dq) * L.normal;
        moment -= L.am_mass * (L.am_offset * an + L.am_inertia * dq);
      }
      const Eigen::Vector3d span_axis = pk.frame.col(0);
      out.aero_force += stations_[k].weight * force;
      out.aero_moment += stations_[k].weight * (pk.p.cross(force) + moment * span_axis);
    }
  }
  out.inertial_force = fi;
  out.force = out.aero_force - fi;
  out.moment = out.aero_moment - mi;
  out.beta = ang.a(0);
  out.zeta = ang.a(1);
  const int it = blade_.dof_index("torsion");
  out.phi = it >= 0 ? q(it) : 0.0;
  out.pitch = ang.a(2);
  return out;
}

}  // namespace rotorsweep::rotor
