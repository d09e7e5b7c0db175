#pragma once
/// \file AlgebraicInflow.hpp
/// Inflow models without states: constant, uniform (momentum theory) and linear
/// (first-harmonic, Drees and others). Zero states: the rotor carries the mean induced
/// inflow lambda_i as an input that the trim makes consistent with the thrust.

#include "engine/inflow/InflowParams.hpp"

namespace rotorsweep::inflow {

class AlgebraicInflow {
 public:
  /// \param mu advance ratio; \param shaft_angle alpha_s, rad (positive forward tilt)
  AlgebraicInflow(const InflowParams& params, double mu, double shaft_angle);

  static constexpr int num_states() { return 0; }
  /// Whether lambda_i is an unknown fixed by momentum theory (false for constant).
  bool uses_momentum() const { return params_.kind != InflowKind::kConstant; }

  /// Inflow ratio (positive down through the disk, over Omega R) at radius r and blade
  /// azimuth psi, for the mean induced inflow lambda_i:
  ///   lambda = mu tan(alpha_s) + lambda_i (1 + kx r cos psi + ky r sin psi).
  double lambda(double r, double psi, double lambda_i) const;

  /// Mean induced inflow from momentum theory with Glauert's forward-flight formula:
  /// lambda_i = CT / (2 sqrt(mu^2 + lambda^2)), lambda = mu tan(alpha_s) + lambda_i
  /// (solved by Newton; hover: sign(CT) sqrt(|CT| / 2)).
  double momentum_lambda_i(double CT) const;

  /// Linear-inflow gradients for the given mean induced inflow (REFERENCE section 8).
  void gradients(double lambda_i, double& kx, double& ky) const;

 private:
  InflowParams params_;
  double mu_;
  double shaft_angle_;
  double lambda_climb_;  ///< mu tan(alpha_s)
};

}  // namespace rotorsweep::inflow
