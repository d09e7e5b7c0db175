#pragma once
/// \file LaggedMomentumInflow.hpp
/// A verification inflow model with one state shared by all blades: the uniform induced
/// inflow nu follows Glauert's momentum value with a first-order lag of time constant tau
/// (rad of azimuth),
///   nu' = (CT / (2 sqrt(mu^2 + lambda^2)) - nu) / tau,   lambda = mu tan(alpha_s) + nu,
/// driven by the instantaneous rotor thrust of every simulated blade. Its steady state is
/// uniform momentum inflow, so one state reproduces momentum theory. It is not Pitt-Peters
/// (the inflow issue brings the physical dynamic models); it exists so that inflow states
/// shared by the blades (layout, two-pass right-hand side, trim, Floquet) are tested against
/// an independent computation of the same small system. Only C++ code builds it.

#include <cmath>

#include "engine/core/OdeSystem.hpp"
#include "engine/inflow/InflowForcing.hpp"

namespace rotorsweep::inflow {

class LaggedMomentumInflow {
 public:
  /// \param mu advance ratio; \param shaft_angle alpha_s, rad; \param tau rad of azimuth (> 0)
  LaggedMomentumInflow(double mu, double shaft_angle, double tau)
      : mu_(mu), lambda_climb_(mu * std::tan(shaft_angle)), tau_(tau) {}

  int num_states() const { return 1; }
  StateInfo state_info(int /*i*/) const {
    StateInfo s;
    s.name = "inflow.nu0";
    s.dof = "inflow";
    s.unit = "1 (over Omega R)";
    s.scale = 0.05;
    s.component = "inflow";
    return s;
  }
  /// lambda(r, psi) = mu tan(alpha_s) + nu (uniform).
  double lambda(double /*r*/, double /*psi*/, const double* s) const {
    return lambda_climb_ + s[0];
  }
  void derivative(const InflowForcing& F, const double* s, double* sdot) const {
    const double lam = lambda_climb_ + s[0];
    sdot[0] = (F.CT / (2.0 * std::sqrt(mu_ * mu_ + lam * lam)) - s[0]) / tau_;
  }
  double tau() const { return tau_; }

 private:
  double mu_;
  double lambda_climb_;
  double tau_;
};

}  // namespace rotorsweep::inflow
