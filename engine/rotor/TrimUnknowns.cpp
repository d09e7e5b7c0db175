#include "engine/rotor/TrimUnknowns.hpp"

#include <cmath>

#include "engine/rotor/RotorTrim.hpp"

namespace rotorsweep::rotor {

TrimMeans trim_means(const RotorModel& model, const RotorModel::Observed& a) {
  const double f = model.coefficient_factor();
  TrimMeans m;
  m.CT = f * a.Fz;
  m.CQ = -f * a.Mz;
  m.beta0 = a.beta;
  m.beta1c = 2.0 * a.beta_cos;
  m.beta1s = 2.0 * a.beta_sin;
  return m;
}

TrimUnknowns trim_unknowns(const RotorModel& model, const TrimProblem& problem) {
  const auto& cfg = model.config();
  TrimUnknowns u;
  u.wind_tunnel = problem.wind_tunnel;
  u.hover = cfg.advance_ratio == 0.0 && cfg.excitation.empty() && problem.beta1c_target == 0.0 &&
            problem.beta1s_target == 0.0;
  u.momentum = model.trims_momentum();
  if (problem.wind_tunnel) {
    u.control.push_back(0);
    if (!u.hover) {
      u.control.push_back(1);
      u.control.push_back(2);
    }
  }
  return u;
}

RotorInputs initial_inputs(const RotorModel& model, const TrimProblem& problem,
                           const TrimUnknowns& u, const RotorInputs& guess,
                           double* induced_estimate) {
  const auto& cfg = model.config();
  const double mu = cfg.advance_ratio;
  RotorInputs in = guess;
  if (problem.wind_tunnel && u.hover) in.theta1c = in.theta1s = 0.0;
  const double sa = cfg.solidity * cfg.airfoil.lift_slope;
  const double lam_c = mu * std::tan(cfg.shaft_angle);
  double li = 0.0;  // induced inflow estimate (an input with algebraic inflow, else a guess)
  const bool induced = u.momentum || model.layout().inflow > 0;
  if (induced) {
    // Blade-element / momentum estimate of the thrust for the starting inflow.
    double ct = problem.wind_tunnel ? problem.CT_target : 0.0;
    if (!problem.wind_tunnel) {
      for (int it = 0; it < 20; ++it) {
        const double lam = lam_c + model.momentum().momentum_lambda_i(ct);
        ct = 0.5 * sa * (in.theta0 / 3.0 * (1.0 + 1.5 * mu * mu) - 0.5 * lam);
      }
    }
    li = model.momentum().momentum_lambda_i(ct);
    if (u.momentum) in.lambda_i = li;
  }
  if (problem.wind_tunnel && guess.theta0 == 0.0) {
    const double lam = !induced ? cfg.inflow.lambda : lam_c + li;
    in.theta0 = 3.0 * (2.0 * problem.CT_target / sa + 0.5 * lam) / (1.0 + 1.5 * mu * mu);
  }
  if (induced_estimate) *induced_estimate = li;
  return in;
}

Eigen::VectorXd pack_parameters(const TrimUnknowns& u, const RotorInputs& in) {
  Eigen::VectorXd p(u.size());
  for (std::size_t i = 0; i < u.control.size(); ++i) {
    const int c = u.control[i];
    p(static_cast<int>(i)) = c == 0 ? in.theta0 : c == 1 ? in.theta1c : in.theta1s;
  }
  if (u.momentum) p(u.size() - 1) = in.lambda_i;
  return p;
}

void apply_parameters(const TrimUnknowns& u, const Eigen::Ref<const Eigen::VectorXd>& p,
                      RotorInputs& in) {
  for (std::size_t i = 0; i < u.control.size(); ++i) {
    const double v = p(static_cast<int>(i));
    if (u.control[i] == 0) in.theta0 = v;
    if (u.control[i] == 1) in.theta1c = v;
    if (u.control[i] == 2) in.theta1s = v;
  }
  if (u.momentum) in.lambda_i = p(u.size() - 1);
}

void trim_residuals(const RotorModel& model, const TrimProblem& problem, const TrimUnknowns& u,
                    const RotorInputs& in, const TrimMeans& m, Eigen::Ref<Eigen::VectorXd> out) {
  const bool flap = model.dof_index("flap") >= 0;
  int row = 0;
  if (problem.wind_tunnel) {
    out(row++) = m.CT - problem.CT_target;
    if (!u.hover) {
      out(row++) = (flap ? m.beta1c : 0.0) - problem.beta1c_target;
      out(row++) = (flap ? m.beta1s : 0.0) - problem.beta1s_target;
    }
  }
  if (u.momentum) out(row++) = in.lambda_i - model.momentum().momentum_lambda_i(m.CT);
}

}  // namespace rotorsweep::rotor
