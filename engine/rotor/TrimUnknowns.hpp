#pragma once
/// \file TrimUnknowns.hpp
/// What a trim solves for and the residuals beyond periodicity, shared by the shooting
/// and harmonic-balance solvers (through TrimSystem).

#include <Eigen/Dense>
#include <vector>

#include "engine/rotor/RotorModel.hpp"

namespace rotorsweep::rotor {

struct TrimProblem;

/// Azimuthal means that enter the trim residuals.
struct TrimMeans {
  double CT = 0.0;      ///< thrust coefficient (all blades)
  double CQ = 0.0;      ///< torque (= power) coefficient
  double beta0 = 0.0;   ///< rad
  double beta1c = 0.0;  ///< rad
  double beta1s = 0.0;  ///< rad
};

/// Trim means from the azimuthal averages of the rotor's observed quantities
/// (RotorModel::Observed: Fz, Mz, beta, beta cos psi, beta sin psi): CT = f <Fz>,
/// CQ = -f <Mz> with f = coefficient_factor(), beta0 = <beta>, beta1c = 2 <beta cos psi>,
/// beta1s = 2 <beta sin psi>. `averages` is laid out like Observed.
TrimMeans trim_means(const RotorModel& model, const RotorModel::Observed& averages);

/// The trim parameters p beyond the states: which controls are trimmed and whether the
/// momentum inflow is an unknown. p = [controls (theta0, theta1c, theta1s subset); lambda_i].
struct TrimUnknowns {
  std::vector<int> control;  ///< 0 theta0, 1 theta1c, 2 theta1s
  bool momentum = false;     ///< lambda_i is the last parameter
  bool wind_tunnel = false;
  bool hover = false;  ///< hover with zero flapping targets: no cyclic (constant coefficients)
  int size() const { return static_cast<int>(control.size()) + (momentum ? 1 : 0); }
};

/// The unknowns of `problem` for `model`.
TrimUnknowns trim_unknowns(const RotorModel& model, const TrimProblem& problem);

/// Starting inputs from `guess`: momentum inflow of the blade-element thrust and, for a
/// wind-tunnel trim without a collective guess, the collective of uniform-inflow theory.
/// `induced_estimate`, when non-null, receives the momentum estimate of the mean induced
/// inflow (the starting value of inflow states).
RotorInputs initial_inputs(const RotorModel& model, const TrimProblem& problem,
                           const TrimUnknowns& u, const RotorInputs& guess,
                           double* induced_estimate = nullptr);

/// p of `inputs`, and `inputs` with p applied.
Eigen::VectorXd pack_parameters(const TrimUnknowns& u, const RotorInputs& inputs);
void apply_parameters(const TrimUnknowns& u, const Eigen::Ref<const Eigen::VectorXd>& p,
                      RotorInputs& inputs);

/// The trim residuals beyond periodicity (u.size() entries): thrust and flapping targets
/// (wind tunnel) and the momentum balance, for the means `m` of a solution at `inputs`.
void trim_residuals(const RotorModel& model, const TrimProblem& problem, const TrimUnknowns& u,
                    const RotorInputs& inputs, const TrimMeans& m, Eigen::Ref<Eigen::VectorXd> out);

}  // namespace rotorsweep::rotor
