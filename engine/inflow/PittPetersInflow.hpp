#pragma once
/// \file PittPetersInflow.hpp
/// Pitt-Peters three-state dynamic inflow (Pitt & Peters, Vertica 5, 1981; Peters, Nikolsky
/// Lecture, JAHS 54(1), 2009; REFERENCE section 7), states shared by all blades:
///
///   lambda(r, psi) = mu tan(alpha_s) + nu0 + nus r sin psi + nuc r cos psi,
///   [M] nu' + diag(V_T, V, V) [L(X)]^-1 nu = F,   nu = (nu0, nus, nuc),
///
/// with psi the blade azimuth from downstream (Johnson), F = (CT, CMx, -CMy) the rotor's
/// instantaneous aerodynamic thrust, rolling moment (advancing side up positive) and
/// the moment int L r cos psi (minus the pitching moment, nose up positive): Peters'
/// {CT, -CL, -CM}. [M] = diag(8 / 3 pi, 16 / 45 pi, 16 / 45 pi); with the wake skew
/// chi = atan(mu / (lambda_c + nu0)) and X = tan(chi / 2) = mu / (V_T + lambda_c + nu0),
///   [L] = [[1/2, 0, -(15 pi / 64) X], [0, 2 (1 + X^2), 0], [(15 pi / 64) X, 0, 2 (1 - X^2)]],
/// V_T = sqrt(mu^2 + (lambda_c + nu0)^2) (the first row: momentum theory, 2 V_T nu0 = CT),
/// V = (mu^2 + (lambda_c + nu0)(lambda_c + 2 nu0)) / V_T = d(V_T nu0)/d nu0 (the mass-flow
/// parameter with the induced-flow feedback). Signs: a thrust in skewed flow raises the
/// inflow at the rear of the disk (nuc > 0: Coleman), and lift on the rear lowers the mean.
/// `constant_L`: V, V_T and X frozen at a reference induced inflow (seed 004, the momentum
/// value of the target thrust) instead of following nu0.

#include <Eigen/Dense>

#include "engine/core/OdeSystem.hpp"
#include "engine/inflow/InflowForcing.hpp"

namespace rotorsweep::inflow {

class PittPetersInflow {
 public:
  /// \param mu advance ratio; \param shaft_angle alpha_s, rad (positive forward tilt);
  /// \param constant_L freeze V, V_T and L at \param nu_ref (mean induced inflow).
  PittPetersInflow(double mu, double shaft_angle, bool constant_L = false, double nu_ref = 0.0);

  static constexpr int num_states() { return 3; }
  StateInfo state_info(int i) const;
  /// Inflow ratio at radius r (over R) and blade azimuth psi (rad), states s.
  double lambda(double r, double psi, const double* s) const;
  /// s' = M^-1 (F - diag(V_T, V, V) L^-1 s).
  void derivative(const InflowForcing& F, const double* s, double* sdot) const;

  /// The apparent-mass matrix [M] (dimensionless).
  static Eigen::Matrix3d apparent_mass();
  /// The gain matrix [L] for X = tan(chi / 2).
  static Eigen::Matrix3d gain(double X);
  /// Mass-flow parameters for the mean induced inflow nu0: V_T, V and X.
  void flow(double nu0, double& VT, double& V, double& X) const;

 private:
  double mu_;
  double lambda_climb_;  ///< mu tan(alpha_s)
  bool constant_L_;
  double nu_ref_;
};

}  // namespace rotorsweep::inflow
