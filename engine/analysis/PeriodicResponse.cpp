#include "engine/analysis/PeriodicResponse.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "engine/analysis/Monodromy.hpp"
#include "engine/core/KinsolSolver.hpp"
#include "engine/core/SpecError.hpp"

namespace rotorsweep {

namespace {

Eigen::VectorXd state_scales(const OdeSystem& sys) {
  const auto& st = sys.states();
  Eigen::VectorXd s(sys.size());
  for (int i = 0; i < sys.size(); ++i) s[i] = st[i].scale;
  return s;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

PeriodicSolution solve_equilibrium(OdeSystem& sys, const Eigen::VectorXd& guess,
                                   const PeriodicOptions& opt, const Eigen::VectorXd& scale) {
  KinsolOptions ko;
  ko.ftol = opt.tolerance;
  ko.max_iterations = opt.max_iterations;
  ko.uscale = scale;
  ko.fscale = scale;
  ko.fd_eps = opt.fd_eps;
  KinsolSolver solver(
      sys.size(),
      [&sys](const Eigen::VectorXd& u, Eigen::VectorXd& F) { return sys.rhs(0.0, u, F); }, ko);
  PeriodicSolution sol;
  sol.x0 = guess;
  sol.summary = solver.solve(sol.x0);
  sol.defect = (solver.residual().array().abs() / scale.array()).maxCoeff();
  sol.converged = sol.summary.termination == "ok" && sol.defect <= opt.tolerance;
  sol.summary.message = "equilibrium (period 0): " + sol.summary.message;
  return sol;
}

}  // namespace

PeriodicSolution solve_periodic(OdeSystem& sys, const Eigen::VectorXd& guess,
                                const PeriodicOptions& opt) {
  const auto start = std::chrono::steady_clock::now();
  const int n = sys.size();
  if (guess.size() != n) throw std::invalid_argument("solve_periodic: guess has the wrong size");
  if (opt.transient_periods < 0 || opt.max_iterations < 0 || !(opt.tolerance > 0.0))
    throw std::invalid_argument("solve_periodic: invalid options");
  const Eigen::VectorXd scale = state_scales(sys);
  if (sys.period() == 0.0) {
    PeriodicSolution sol = solve_equilibrium(sys, guess, opt, scale);
    sol.summary.wall_s = seconds_since(start);
    return sol;
  }
  const double T = sys.period();
  auto scaled_max = [&](const Eigen::VectorXd& g) {
    return (g.array().abs() / scale.array()).maxCoeff();
  };

  PeriodicSolution sol;
  Summary& sum = sol.summary;
  CvodeIntegrator integrator(sys, opt.integ);
  Eigen::VectorXd x = guess;
  for (int p = 0; p < opt.transient_periods; ++p) integrator.integrate(0.0, x, T, x);
  Eigen::VectorXd xT(n), xn(n), xTn(n), G(n), Gn(n), dx(n);
  integrator.integrate(0.0, x, T, xT);
  G = xT - x;
  double d = scaled_max(G);

  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::FullPivLU<Eigen::MatrixXd> lu;
  bool have_jacobian = false, refresh = true, fresh = false;
  int monodromies = 0;
  std::string stop;
  int it = 0;
  while (d > opt.tolerance && it < opt.max_iterations) {
    if (!have_jacobian || refresh) {
      Monodromy mono = compute_monodromy(sys, x, T, opt.integ, opt.fd_eps, opt.threads);
      sum.rhs_evaluations += mono.summary.rhs_evaluations;
      ++monodromies;
      lu.compute(mono.matrix - I);
      have_jacobian = true;
      refresh = false;
      fresh = true;
    }
    dx = -lu.solve(G);
    ++it;
    bool accepted = false;
    double dn = d;
    if (dx.allFinite()) {
      double lambda = 1.0;
      for (int halving = 0; halving <= 8 && !accepted; ++halving, lambda *= 0.5) {
        xn = x + lambda * dx;
        try {
          integrator.integrate(0.0, xn, T, xTn);
        } catch (const PhysicsError&) {
          continue;  // a trial that leaves the integrable region: shorten the step
        }
        Gn = xTn - xn;
        dn = scaled_max(Gn);
        accepted = std::isfinite(dn) && dn < d;
      }
    }
    if (!accepted) {
      if (fresh) {
        stop = "diverged";
        break;
      }
      refresh = true;  // a stale Jacobian: recompute it and try again
      continue;
    }
    const double rate = dn / d;
    x = xn;
    G = Gn;
    d = dn;
    refresh = rate > 0.25;
    fresh = false;
  }

  sol.x0 = x;
  sol.defect = d;
  sol.converged = d <= opt.tolerance;
  sum.iterations = it;
  sum.residual_norm = G.cwiseAbs().maxCoeff();
  sum.rhs_evaluations += integrator.rhs_evaluations();
  sum.termination = sol.converged ? "ok" : (stop.empty() ? "max_iterations" : stop);
  std::ostringstream msg;
  msg.precision(3);
  msg << "periodic shooting: " << it << " Newton iterations, " << monodromies
      << " monodromy evaluations, scaled defect " << d << " (tolerance " << opt.tolerance << ")";
  if (stop == "diverged") msg << "; no decrease of the defect even with a fresh Jacobian";
  sum.message = msg.str();
  sum.wall_s = seconds_since(start);
  return sol;
}

std::vector<Eigen::VectorXd> sample_periodic(OdeSystem& sys, const Eigen::VectorXd& x0,
                                             int n_points, const IntegratorOptions& integ) {
  if (n_points < 1) throw std::invalid_argument("sample_periodic: n_points must be >= 1");
  const double T = sys.period() > 0.0 ? sys.period() : 2.0 * std::numbers::pi;
  std::vector<double> psi(n_points);
  for (int k = 0; k < n_points; ++k) psi[k] = T * k / n_points;
  std::vector<Eigen::VectorXd> out;
  CvodeIntegrator integrator(sys, integ);
  integrator.integrate_sampled(0.0, x0, psi, out);
  return out;
}

}  // namespace rotorsweep
