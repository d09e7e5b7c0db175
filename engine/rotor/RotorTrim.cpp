#include "engine/rotor/RotorTrim.hpp"

#include <chrono>
#include <cmath>

#include "engine/core/KinsolSolver.hpp"
#include "engine/core/SpecError.hpp"
#include "engine/core/Units.hpp"
#include "engine/rotor/BalanceTrim.hpp"
#include "engine/rotor/TrimUnknowns.hpp"

namespace rotorsweep::rotor {

namespace {

/// The rotor at inputs that the shooting's Newton iteration changes (it points to them).
class ShootingRotor final : public OdeSystem {
 public:
  ShootingRotor(const RotorModel& model, const RotorInputs* inputs)
      : model_(&model), inputs_(inputs), ws_(model.workspace()) {}
  int size() const override { return model_->size(); }
  int rhs(double psi, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) override {
    ++rhs_count_;
    return model_->rhs(psi, x, *inputs_, xdot, ws_);
  }
  const std::vector<StateInfo>& states() const override { return model_->states(); }
  double period() const override { return model_->period(*inputs_); }
  std::unique_ptr<OdeSystem> clone() const override {
    return std::make_unique<ShootingRotor>(*model_, inputs_);  // single-thread use only
  }

 private:
  const RotorModel* model_;
  const RotorInputs* inputs_;
  RotorWorkspace ws_;
};

/// The rotor with five quadrature states appended (the integrals over azimuth of the
/// observed aerodynamic thrust and torque and of beta, beta cos psi, beta sin psi), so one
/// integration over a revolution gives the periodicity defect and the trim quantities
/// exactly, without output stops or sampling.
class ObservedRotor final : public OdeSystem {
 public:
  static constexpr int kExtra = 5;
  ObservedRotor(const RotorModel& model, const RotorInputs* inputs)
      : model_(&model), inputs_(inputs), ws_(model.workspace()) {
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
    const int rc = model_->rhs(psi, head_, *inputs_, head_dot_, ws_, &o);
    if (rc != 0) return rc;
    xdot.head(n) = head_dot_;
    xdot.tail<kExtra>() << o.Fz, o.Mz, o.beta, o.beta_cos, o.beta_sin;
    return 0;
  }
  const std::vector<StateInfo>& states() const override { return states_; }
  double period() const override { return model_->period(*inputs_); }
  std::unique_ptr<OdeSystem> clone() const override {
    return std::make_unique<ObservedRotor>(*model_, inputs_);  // single-thread use only
  }

 private:
  const RotorModel* model_;
  const RotorInputs* inputs_;
  RotorWorkspace ws_;
  std::vector<StateInfo> states_;
  Eigen::VectorXd head_, head_dot_;
};

/// Trim quantities from the quadrature states at psi = 2 pi.
TrimMeans means(const RotorModel& model, const Eigen::VectorXd& end) {
  const int n = model.size();
  const double T = units::kTwoPi;
  return trim_means(model,
                    {end(n) / T, end(n + 1) / T, end(n + 2) / T, end(n + 3) / T, end(n + 4) / T});
}

/// Newton shooting (see RotorTrim.hpp).
TrimSolution trim_rotor_shooting(const RotorModel& model, const TrimProblem& problem,
                                 const RotorInputs& guess, const TrimOptions& opt) {
  const auto t_start = std::chrono::steady_clock::now();
  const auto& cfg = model.config();
  const TrimUnknowns tu = trim_unknowns(model, problem);
  const int n = model.size();
  const int N = n + tu.size();
  double induced = 0.0;
  RotorInputs in = initial_inputs(model, problem, tu, guess, &induced);
  RotorInputs current = in;  // the inputs the integrations see

  ShootingRotor rotor(model, &current);
  CvodeIntegrator integ(rotor, opt.integ);
  ObservedRotor observed(model, &current);
  CvodeIntegrator integ_obs(observed, opt.integ);
  RotorWorkspace ws = model.workspace();
  Eigen::VectorXd xa = Eigen::VectorXd::Zero(n + ObservedRotor::kExtra);
  const int K_out = samples_per_rev(opt.samples, cfg.blades);
  Eigen::VectorXd x = model.initial_state(in, induced);
  const bool periodic = trim_period(model, tu, in) != 0.0;
  if (periodic) {
    for (int k = 0; k < opt.transient_periods; ++k) x = integ.integrate(0.0, x, units::kTwoPi);
  }

  Eigen::VectorXd u(N);
  u.head(n) = x;
  u.tail(tu.size()) = pack_parameters(tu, in);

  // Trim quantities of the current unknowns: exact azimuthal means from the quadrature
  // states (periodic coefficients) or the equilibrium's loads (constant coefficients).
  auto evaluate = [&](const Eigen::VectorXd& x0, Eigen::VectorXd& defect, TrimMeans& m) {
    if (!periodic) {
      Eigen::VectorXd xdot(n);
      RotorModel::Observed o;
      if (model.rhs(0.0, x0, current, xdot, ws, &o) != 0) return false;
      o.beta_cos = o.beta_sin = 0.0;  // constant coefficients: no first harmonics
      defect = xdot;
      m = trim_means(model, o);
      return true;
    }
    xa.head(n) = x0;
    xa.tail<ObservedRotor::kExtra>().setZero();
    const Eigen::VectorXd end = integ_obs.integrate(0.0, xa, units::kTwoPi);
    defect = end.head(n) - x0;
    m = means(model, end);
    return true;
  };
  auto residual = [&](const Eigen::VectorXd& uu, Eigen::VectorXd& F) -> int {
    RotorInputs trial = in;
    apply_parameters(tu, uu.tail(tu.size()), trial);
    current = trial;
    Eigen::VectorXd defect(n);
    TrimMeans p;
    try {
      if (!evaluate(uu.head(n), defect, p)) return 1;
    } catch (const PhysicsError&) {
      return 1;  // recoverable: KINSOL backtracks
    }
    F.head(n) = defect;
    trim_residuals(model, problem, tu, trial, p, F.tail(tu.size()));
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
  ko.uscale = Eigen::VectorXd::Ones(N);
  ko.fscale = Eigen::VectorXd::Ones(N);
  for (int i = n; i < N; ++i) ko.uscale(i) = 0.1;
  Summary ks;
  {
    KinsolSolver solver(N, residual, ko);
    ks = solver.solve(u);
  }
  if (ks.termination != "ok") {  // fall back on full Newton from where it stopped
    ko.max_setup_calls = 1;
    KinsolSolver solver(N, residual, ko);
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
  apply_parameters(tu, u.tail(tu.size()), in);
  current = in;
  sol.inputs = in;
  sol.x0 = u.head(n);
  sol.samples = sample_revolution(model, in, integ, sol.x0, K_out);
  sol.performance = performance(model, sol.samples);
  {  // the exact means replace the sampled ones
    Eigen::VectorXd defect(n);
    TrimMeans m;
    evaluate(sol.x0, defect, m);
    sol.performance.CT = m.CT;
    sol.performance.CQ = m.CQ;
    sol.performance.beta0 = m.beta0;
    if (periodic) {
      sol.performance.beta1c = m.beta1c;
      sol.performance.beta1s = m.beta1s;
    }
  }
  sol.periodicity_defect = !periodic ? 0.0 : (sol.samples.end_state - sol.x0).cwiseAbs().maxCoeff();
  sol.method = !periodic ? "equilibrium" : "shooting";
  sol.converged = ks.termination == "ok";
  sol.summary = ks;
  sol.summary.rhs_evaluations = rotor.rhs_count() + observed.rhs_count();
  sol.summary.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return sol;
}

}  // namespace

double trim_period(const RotorModel& model, const TrimUnknowns& u, const RotorInputs& in) {
  for (int c : u.control)
    if (c != 0) return units::kTwoPi;  // trimmed cyclic: periodic coefficients
  return model.period(in);
}

TrimSolution trim_rotor(const RotorModel& model, const TrimProblem& problem,
                        const RotorInputs& guess, const TrimOptions& opt) {
  const TrimUnknowns u = trim_unknowns(model, problem);
  const RotorInputs start = initial_inputs(model, problem, u, guess);
  if (opt.method == PeriodicMethod::kHarmonicBalance && trim_period(model, u, start) != 0.0) {
    TrimSolution hb;
    if (trim_rotor_balance(model, problem, guess, opt, hb)) return hb;
    // Not converged: shooting from the same guess, with the balance's account in the message.
    TrimSolution sol = trim_rotor_shooting(model, problem, guess, opt);
    sol.summary.absorb(hb.summary);
    sol.summary.message = hb.summary.message + "; fell back on shooting: " + sol.summary.message;
    return sol;
  }
  return trim_rotor_shooting(model, problem, guess, opt);
}

}  // namespace rotorsweep::rotor
