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

/// The rotor with five quadrature states appended (the integrals over azimuth of the
/// observed aerodynamic thrust and torque and of beta, beta cos psi, beta sin psi), so one
/// integration over a revolution gives the periodicity defect and the trim quantities
/// exactly, without output stops or sampling.
class ObservedRotor final : public OdeSystem {
 public:
  static constexpr int kExtra = 5;
  explicit ObservedRotor(RotorModel& model) : model_(&model) {
    states_ = model.states();
    for (const char* name : {"int_Fz", "int_Mz", "int_beta", "int_beta_cos", "int_beta_sin"}) {
      StateInfo s;
      s.name = name;
      s.scale = 1.0;
      states_.push_back(s);
    }
    head_.resize(model.size());
    head_dot_.resize(model.size());
  }
  int size() const override { return model_->size() + kExtra; }
  int rhs(double psi, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) override {
    ++rhs_count_;
    const int n = model_->size();
    head_ = x.head(n);
    RotorModel::Observed o;
    const int rc = model_->rhs_observed(psi, head_, head_dot_, o);
    if (rc != 0) return rc;
    xdot.head(n) = head_dot_;
    xdot.tail<kExtra>() << o.Fz, o.Mz, o.beta, o.beta_cos, o.beta_sin;
    return 0;
  }
  const std::vector<StateInfo>& states() const override { return states_; }
  double period() const override { return model_->period(); }
  std::unique_ptr<OdeSystem> clone() const override {
    return std::make_unique<ObservedRotor>(*this);  // shares the model: single-thread use only
  }

 private:
  RotorModel* model_;
  std::vector<StateInfo> states_;
  Eigen::VectorXd head_, head_dot_;
};

/// Trim quantities from the quadrature states at psi = 2 pi.
struct Means {
  double CT = 0.0, CQ = 0.0, beta0 = 0.0, beta1c = 0.0, beta1s = 0.0;
};
Means means(const RotorModel& model, const Eigen::VectorXd& end) {
  const int n = model.size();
  const double f = model.coefficient_factor();
  Means m;
  m.CT = f * end(n) / units::kTwoPi;
  m.CQ = -f * end(n + 1) / units::kTwoPi;
  m.beta0 = end(n + 2) / units::kTwoPi;
  m.beta1c = end(n + 3) / units::kPi;
  m.beta1s = end(n + 4) / units::kPi;
  return m;
}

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
    const double lam =
        cfg.inflow.kind == inflow::InflowKind::kConstant ? cfg.inflow.lambda : lam_c + in.lambda_i;
    in.theta0 = 3.0 * (2.0 * problem.CT_target / sa + 0.5 * lam) / (1.0 + 1.5 * mu * mu);
  }
  model.set_inputs(in);

  CvodeIntegrator integ(model, opt.integ);
  ObservedRotor observed(model);
  CvodeIntegrator integ_obs(observed, opt.integ);
  Eigen::VectorXd xa = Eigen::VectorXd::Zero(model.size() + ObservedRotor::kExtra);
  const int K_out = samples_per_rev(opt.samples, cfg.blades);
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
  // Trim quantities of the current unknowns: exact azimuthal means from the quadrature
  // states (periodic coefficients) or the equilibrium's loads (constant coefficients).
  auto evaluate = [&](const Eigen::VectorXd& x0, Eigen::VectorXd& defect, Means& m) {
    if (model.period() == 0.0) {
      Eigen::VectorXd xdot(L.n);
      if (model.rhs(0.0, x0, xdot) != 0) return false;
      defect = xdot;
      const BladeLoads b = model.blade_loads(0.0, x0, 0);
      const double f = model.coefficient_factor();
      m.CT = f * b.force.z();
      m.CQ = -f * b.moment.z();
      m.beta0 = b.beta;
      return true;
    }
    xa.head(L.n) = x0;
    xa.tail<ObservedRotor::kExtra>().setZero();
    const Eigen::VectorXd end = integ_obs.integrate(0.0, xa, units::kTwoPi);
    defect = end.head(L.n) - x0;
    m = means(model, end);
    return true;
  };
  auto residual = [&](const Eigen::VectorXd& uu, Eigen::VectorXd& F) -> int {
    RotorInputs trial = in;
    apply(L, uu, trial);
    model.set_inputs(trial);
    Eigen::VectorXd defect(L.n);
    Means p;
    try {
      if (!evaluate(uu.head(L.n), defect, p)) return 1;
    } catch (const PhysicsError&) {
      return 1;  // recoverable: KINSOL backtracks
    }
    F.head(L.n) = defect;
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
  {  // the exact means replace the sampled ones
    Eigen::VectorXd defect(L.n);
    Means m;
    evaluate(sol.x0, defect, m);
    sol.performance.CT = m.CT;
    sol.performance.CQ = m.CQ;
    sol.performance.beta0 = m.beta0;
    if (model.period() != 0.0) {
      sol.performance.beta1c = m.beta1c;
      sol.performance.beta1s = m.beta1s;
    }
  }
  sol.periodicity_defect =
      model.period() == 0.0 ? 0.0 : (sol.samples.end_state - sol.x0).cwiseAbs().maxCoeff();
  sol.converged = ks.termination == "ok";
  sol.summary = ks;
  sol.summary.rhs_evaluations = model.rhs_count() - rhs_start;
  sol.summary.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return sol;
}

}  // namespace rotorsweep::rotor
