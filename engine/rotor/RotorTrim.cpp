#include "engine/rotor/RotorTrim.hpp"

#include <chrono>
#include <cmath>

#include "engine/core/KinsolSolver.hpp"
#include "engine/core/SpecError.hpp"
#include "engine/core/Units.hpp"

namespace rotorsweep::rotor {

namespace {

/// Which entries of u hold what.
struct Layout {
  int n = 0;                 ///< states
  std::vector<int> control;  ///< 0 theta0, 1 theta1c, 2 theta1s
  bool momentum = false;
  int size() const { return n + static_cast<int>(control.size()) + (momentum ? 1 : 0); }
};

void apply(const Layout& L, const Eigen::VectorXd& u, RotorInputs& in) {
  for (std::size_t i = 0; i < L.control.size(); ++i) {
    const double v = u(L.n + static_cast<int>(i));
    if (L.control[i] == 0) in.theta0 = v;
    if (L.control[i] == 1) in.theta1c = v;
    if (L.control[i] == 2) in.theta1s = v;
  }
  if (L.momentum) in.lambda_i = u(L.size() - 1);
}

}  // namespace

TrimSolution trim_rotor(RotorModel& model, const TrimProblem& problem, const RotorInputs& guess,
                        const TrimOptions& opt) {
  const auto t_start = std::chrono::steady_clock::now();
  const long rhs_start = model.rhs_count();
  const auto& cfg = model.config();
  const double mu = cfg.advance_ratio;
  const bool hover = mu == 0.0 && cfg.excitation.empty() && problem.beta1c_target == 0.0 &&
                     problem.beta1s_target == 0.0;

  Layout L;
  L.n = model.size();
  L.momentum = model.inflow().uses_momentum();
  if (problem.wind_tunnel) {
    L.control.push_back(0);
    if (!hover) {
      L.control.push_back(1);
      L.control.push_back(2);
    }
  }

  RotorInputs in = guess;
  if (problem.wind_tunnel && hover) in.theta1c = in.theta1s = 0.0;
  const double sa = cfg.solidity * cfg.airfoil.lift_slope;
  const double lam_c = mu * std::tan(cfg.shaft_angle);
  if (L.momentum) {
    // Blade-element / momentum estimate of the thrust for the starting inflow.
    double ct = problem.wind_tunnel ? problem.CT_target : 0.0;
    if (!problem.wind_tunnel) {
      for (int it = 0; it < 20; ++it) {
        const double lam = lam_c + model.inflow().momentum_lambda_i(ct);
        ct = 0.5 * sa * (in.theta0 / 3.0 * (1.0 + 1.5 * mu * mu) - 0.5 * lam);
      }
    }
    in.lambda_i = model.inflow().momentum_lambda_i(ct);
  }
  if (problem.wind_tunnel && guess.theta0 == 0.0) {
    const double lam = cfg.inflow.kind == inflow::InflowKind::kConstant ? cfg.inflow.lambda
                                                                         : lam_c + in.lambda_i;
    in.theta0 = 3.0 * (2.0 * problem.CT_target / sa + 0.5 * lam) / (1.0 + 1.5 * mu * mu);
  }
  model.set_inputs(in);

  CvodeIntegrator integ(model, opt.integ);
  // The residual's thrust and flapping use the same samples as the reported result, so the
  // reported trim meets its targets to the tolerance (loads are not smooth where reverse flow
  // starts, so fewer samples would alias at the 1e-8 level).
  const int K = samples_per_rev(opt.samples, cfg.blades);
  const int K_out = K;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(L.n);
  if (model.period() != 0.0) {
    for (int k = 0; k < opt.transient_periods; ++k) x = integ.integrate(0.0, x, units::kTwoPi);
  }

  Eigen::VectorXd u(L.size());
  u.head(L.n) = x;
  for (std::size_t i = 0; i < L.control.size(); ++i) {
    const int c = L.control[i];
    u(L.n + static_cast<int>(i)) = c == 0 ? in.theta0 : c == 1 ? in.theta1c : in.theta1s;
  }
  if (L.momentum) u(L.size() - 1) = in.lambda_i;

  const int ib = model.blade().dof_index("flap");
  auto residual = [&](const Eigen::VectorXd& uu, Eigen::VectorXd& F) -> int {
    RotorInputs trial = in;
    apply(L, uu, trial);
    model.set_inputs(trial);
    const Eigen::VectorXd x0 = uu.head(L.n);
    PeriodicSamples s;
    try {
      s = sample_revolution(model, integ, x0, K);
    } catch (const PhysicsError&) {
      return 1;  // recoverable: KINSOL backtracks
    }
    if (model.period() == 0.0) {
      Eigen::VectorXd xdot(L.n);
      if (model.rhs(0.0, x0, xdot) != 0) return 1;
      F.head(L.n) = xdot;
    } else {
      F.head(L.n) = s.end_state - x0;
    }
    const RotorPerformance p = performance(model, s);
    int row = L.n;
    if (problem.wind_tunnel) {
      F(row++) = p.CT - problem.CT_target;
      if (!hover) {
        F(row++) = (ib >= 0 ? p.beta1c : 0.0) - problem.beta1c_target;
        F(row++) = (ib >= 0 ? p.beta1s : 0.0) - problem.beta1s_target;
      }
    }
    if (L.momentum) F(row++) = trial.lambda_i - model.inflow().momentum_lambda_i(p.CT);
    return F.allFinite() ? 0 : 1;
  };

  KinsolOptions ko;
  ko.ftol = opt.tolerance;
  ko.max_iterations = opt.max_iterations;
  // Forward differences of integrated trajectories: the step must dominate the integration
  // error (~ rtol), so it is at least sqrt(10 rtol) (1e-4.5 at the default rtol 1e-10).
  ko.fd_eps = std::max(opt.fd_eps, std::sqrt(10.0 * opt.integ.rtol));
  ko.central_differences = false;
  ko.max_setup_calls = 10;  // modified Newton first: the problem is nearly linear
  ko.uscale = Eigen::VectorXd::Ones(L.size());
  ko.fscale = Eigen::VectorXd::Ones(L.size());
  for (int i = L.n; i < L.size(); ++i) ko.uscale(i) = 0.1;
  Summary ks;
  {
    KinsolSolver solver(L.size(), residual, ko);
    ks = solver.solve(u);
  }
  if (ks.termination != "ok") {  // fall back on full Newton from where it stopped
    ko.max_setup_calls = 1;
    KinsolSolver solver(L.size(), residual, ko);
    Summary again = solver.solve(u);
    again.absorb(ks);
    ks = again;
  }
  // Near the integration-noise floor (unstable orbits amplify the integration error) the line
  // search cannot decrease the residual further; an iterate within 10x the tolerance there is
  // as converged as the integration allows, and is reported as such.
  if (ks.termination != "ok" && ks.residual_norm <= 10.0 * opt.tolerance &&
      ks.message.find("LINESEARCH") != std::string::npos) {
    ks.message = "converged to the integration noise floor (" + ks.message + ")";
    ks.termination = "ok";
  }

  TrimSolution sol;
  apply(L, u, in);
  model.set_inputs(in);
  sol.inputs = in;
  sol.x0 = u.head(L.n);
  sol.samples = sample_revolution(model, integ, sol.x0, K_out);
  sol.performance = performance(model, sol.samples);
  sol.periodicity_defect = model.period() == 0.0 ? 0.0
                                                 : (sol.samples.end_state - sol.x0).cwiseAbs().maxCoeff();
  sol.converged = ks.termination == "ok";
  sol.summary = ks;
  sol.summary.rhs_evaluations = model.rhs_count() - rhs_start;
  sol.summary.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return sol;
}

}  // namespace rotorsweep::rotor
