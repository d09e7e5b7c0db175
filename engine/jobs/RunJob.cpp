#include "engine/jobs/RunJob.hpp"

#include <sundials/sundials_config.h>

#include <Eigen/Core>
#include <chrono>
#include <cmath>
#include <new>

#include "engine/analysis/ConstantCoefficient.hpp"
#include "engine/analysis/Floquet.hpp"
#include "engine/analysis/FloquetAccuracy.hpp"
#include "engine/analysis/Harmonics.hpp"
#include "engine/analysis/Multiblade.hpp"
#include "engine/analysis/PeriodicSolver.hpp"
#include "engine/analysis/SampledMonodromy.hpp"
#include "engine/analysis/TrigInterpolant.hpp"
#include "engine/core/Budget.hpp"
#include "engine/core/KinsolSolver.hpp"
#include "engine/core/SpecError.hpp"
#include "engine/core/Units.hpp"
#include "engine/jobs/ElasticBladeJob.hpp"
#include "engine/jobs/ElasticModesTrim.hpp"
#include "engine/jobs/InflowJson.hpp"
#include "engine/jobs/JobDefaults.hpp"
#include "engine/jobs/JobSpec.hpp"
#include "engine/jobs/SchemaValidator.hpp"
#include "engine/jobs/SectionJob.hpp"
#include "engine/rotor/RotorOde.hpp"
#include "engine/rotor/RotorTrim.hpp"
#include "engine/rotor/TrimSystem.hpp"
#include "engine/structure/RigidBlade.hpp"
#include "rotorsweep/BuildInfo.hpp"

namespace rotorsweep::jobs {

namespace {

using nlohmann::json;
using units::to_deg;

IntegratorOptions integrator_options(const NumericsSpec& n) {
  IntegratorOptions o;
  o.rtol = n.rtol;
  o.atol = n.atol;
  o.method = n.bdf ? "bdf" : "adams";

  return o;
}

json harmonics_json(const std::vector<double>& samples, int n, double scale = 1.0) {
  std::vector<double> y(samples);
  for (double& v : y) v *= scale;
  const int nmax = std::min<int>(n, static_cast<int>(y.size()) / 2);
  const Harmonics h = harmonics(y, nmax);
  return {{"mean", h.steady}, {"cos", h.cosine}, {"sin", h.sine}};
}

json modes_json(const FloquetResult& r, const std::vector<StateInfo>& states) {
  json modes = json::array();
  const auto fixed = analysis::fixed_frame_labels(r.modes, states);  // N-blade only
  for (const auto& m : r.modes) {
    json part = json::object();
    for (const auto& [k, v] : m.participation) part[k] = v;
    modes.push_back({{"label", m.label},
                     {"sigma", m.sigma},
                     {"frequency_per_rev", m.frequency_per_rev},
                     {"damping_ratio", m.damping_ratio},
                     {"sigma_error", std::isfinite(m.sigma_error) ? json(m.sigma_error) : json()},
                     {"multiplier_re", m.multiplier.real()},
                     {"multiplier_im", m.multiplier.imag()},
                     {"participation", part}});
    if (!fixed.empty()) {
      const auto& f = fixed[modes.size() - 1];
      modes.back()["fixed_frame"] = {{"label", f.label},
                                     {"frequency_per_rev", f.frequency_per_rev}};
    }
  }
  return modes;
}

json trim_json(const JobSpec& s, const rotor::TrimSolution& t) {
  const auto& p = t.performance;
  const double lam_c = s.condition.advance_ratio * std::tan(s.condition.shaft_angle);
  const double lambda_mean =
      s.inflow.kind == inflow::InflowKind::kConstant ? s.inflow.lambda : lam_c + t.inputs.lambda_i;
  json out = {
      {"converged", t.converged},
      {"controls_deg",
       {{"theta0", to_deg(t.inputs.theta0)},
        {"theta1c", to_deg(t.inputs.theta1c)},
        {"theta1s", to_deg(t.inputs.theta1s)}}},
      {"shaft_deg", {{"alpha_s", to_deg(s.condition.shaft_angle)}, {"phi_s", nullptr}}},
      {"CT", p.CT},
      {"CT_sigma", p.CT / s.rotor.solidity},
      {"CP", p.CQ},
      {"CH", p.CH},
      {"CY", p.CY},
      {"flapping_deg",
       {{"beta0", to_deg(p.beta0)}, {"beta1c", to_deg(p.beta1c)}, {"beta1s", to_deg(p.beta1s)}}},
      {"lag_deg",
       {{"zeta0", to_deg(p.zeta0)}, {"zeta1c", to_deg(p.zeta1c)}, {"zeta1s", to_deg(p.zeta1s)}}},
      {"lambda_mean", lambda_mean},
      {"lambda_i", t.inputs.lambda_i},
      {"residual", t.summary.residual_norm}};
  if (t.method == "harmonic_balance") {
    out["method"] = t.method;
    out["harmonic_balance"] = {{"harmonics", t.balance_harmonics},
                               {"oversampling", t.balance_oversampling},
                               {"truncation", t.truncation},
                               {"aliasing", t.aliasing}};
  } else {
    out["method"] = t.method;
    out["periodicity_defect"] = t.periodicity_defect;
  }
  return out;
}

json response_json(const JobSpec& s, const rotor::TrimSolution& t, const rotor::RotorModel& model) {
  const auto& S = t.samples;
  const int K = static_cast<int>(S.psi.size());
  const int H = s.numerics.harmonics;
  std::vector<double> psi_deg(K), flap(K), lag(K), tor(K);
  for (int k = 0; k < K; ++k) {
    psi_deg[k] = to_deg(S.psi[k]);
    flap[k] = to_deg(S.loads[k].beta);
    lag[k] = to_deg(S.loads[k].zeta);
    tor[k] = to_deg(S.loads[k].phi);
  }
  std::vector<Eigen::Vector3d> F, M;
  rotor::hub_loads(model, S, F, M);
  auto comp = [&](const std::vector<Eigen::Vector3d>& v, int i, double sign) {
    std::vector<double> y(K);
    for (int k = 0; k < K; ++k) y[k] = sign * v[k](i);
    return harmonics_json(y, H);
  };
  json hub = {{"frame", "fixed: x aft, y toward the advancing side, z up along the shaft"},
              {"units", "rotor coefficients (all blades); moments right-hand about the axes"},
              {"CH", comp(F, 0, 1)},
              {"CY", comp(F, 1, 1)},
              {"CT", comp(F, 2, 1)},
              {"CMx", comp(M, 0, 1)},
              {"CMy", comp(M, 1, 1)},
              {"CQ", comp(M, 2, -1)}};
  auto blade_comp = [&](bool moment, int i) {
    std::vector<double> y(K);
    for (int k = 0; k < K; ++k) y[k] = moment ? S.loads[k].moment(i) : S.loads[k].force(i);
    return harmonics_json(y, H);
  };
  json root = {{"frame", "rotating: x radial, y toward the leading edge, z up; about the hub"},
               {"units", "forces over I_beta Omega^2 / R, moments over I_beta Omega^2, per blade"},
               {"Fx", blade_comp(false, 0)},
               {"Fy", blade_comp(false, 1)},
               {"Fz", blade_comp(false, 2)},
               {"Mx", blade_comp(true, 0)},
               {"My", blade_comp(true, 1)},
               {"Mz", blade_comp(true, 2)}};
  return {{"psi_deg", psi_deg},
          {"tip", {{"flap", flap}, {"lag", lag}, {"torsion", tor}}},
          {"tip_units", "deg: flap angle, lag angle (positive lagging), elastic twist"},
          {"harmonics",
           {{"flap_deg", harmonics_json(flap, H)},
            {"lag_deg", harmonics_json(lag, H)},
            {"torsion_deg", harmonics_json(tor, H)}}},
          {"hub_loads", hub},
          {"root_loads", root}};
}

int job_threads(const JobSpec& s, const RunOptions& opt) {
  return s.numerics.threads > 0 ? s.numerics.threads : std::max(1, opt.omp_threads);
}

/// Equilibrium of a constant-coefficient model (f(x) = 0) by Newton.
Eigen::VectorXd equilibrium(OdeSystem& model, const NumericsSpec& n, Summary& sum) {
  const int size = model.size();
  auto residual = [&](const Eigen::VectorXd& x, Eigen::VectorXd& F) {
    return model.rhs(0.0, x, F) == 0 && F.allFinite() ? 0 : 1;
  };
  KinsolOptions ko;
  ko.ftol = n.periodic_tolerance;
  ko.fd_eps = n.fd_eps;
  KinsolSolver solver(size, residual, ko);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(size);
  sum = solver.solve(x);
  return x;
}

json run_analysis(const JobSpec& s, const RunOptions& opt, const Budget& budget, Summary& summary) {
  const Budget* limit = budget.max_wall_s > 0.0 || budget.cancel ? &budget : nullptr;
  json out;
  rotor::RotorConfig cfg = rotor_config(s);

  if (s.analysis == Analysis::kSection) {
    IntegratorOptions integ = integrator_options(s.numerics);
    integ.budget = limit;
    out["section"] = section_job_json(s, integ, summary);
    return out;
  }
  if (s.analysis == Analysis::kModes && s.rotor.elastic) {
    out["modes"] = elastic_modes_json(s.rotor.elastic_blade);
    summary.message = "in vacuo rotating coupled modes of the elastic blade at the collective";
    return out;
  }
  if (s.analysis == Analysis::kModes) {
    cfg.aerodynamics = false;
    cfg.advance_ratio = 0.0;
    cfg.excitation.clear();
    rotor::RotorOde model(std::make_shared<const rotor::RotorModel>(cfg), {});
    Summary eq;
    const Eigen::VectorXd x = equilibrium(model, s.numerics, eq);
    const FloquetResult r = constant_coefficient_modes(model, x, 0.0, s.numerics.fd_eps);
    json modes = json::array();
    for (const auto& m : r.modes) {
      json part = json::object();
      for (const auto& [k, v] : m.participation) part[k] = v;
      modes.push_back({{"label", m.label},
                       {"frequency_per_rev", m.frequency_per_rev},
                       {"sigma", m.sigma},
                       {"damping_ratio", m.damping_ratio},
                       {"participation", part}});
    }
    out["modes"] = modes;
    summary = eq;
    summary.absorb(r.summary);
    summary.message = "in vacuo rotating modes about the equilibrium at zero pitch";
    return out;
  }

  rotor::TrimProblem problem;
  problem.wind_tunnel = s.trim.type == TrimType::kWindTunnel;
  problem.CT_target = s.condition.CT;
  problem.beta1c_target = s.trim.beta1c_target;
  problem.beta1s_target = s.trim.beta1s_target;
  rotor::RotorInputs guess;
  guess.theta0 = s.trim.theta0;
  guess.theta1c = s.trim.theta1c;
  guess.theta1s = s.trim.theta1s;
  rotor::TrimOptions topt;
  topt.integ = integrator_options(s.numerics);
  topt.integ.budget = limit;
  // One Newton problem: the trim's settings govern it when controls are trimmed, the
  // periodic solve's otherwise (each loosens as well as tightens: the schema's meaning).
  topt.tolerance = problem.wind_tunnel ? s.trim.tolerance : s.numerics.periodic_tolerance;
  topt.max_iterations = problem.wind_tunnel ? s.trim.max_iterations : s.numerics.max_iterations;
  topt.transient_periods = s.numerics.transient_periods;
  topt.samples = s.numerics.output_points;
  topt.fd_eps = s.numerics.fd_eps;
  topt.method = s.numerics.shooting ? PeriodicMethod::kShooting : PeriodicMethod::kHarmonicBalance;
  topt.balance_harmonics = s.numerics.balance_harmonics;
  topt.truncation_tolerance = s.numerics.truncation_tolerance;
  topt.balance_oversampling = s.numerics.balance_oversampling;
  topt.aliasing_tolerance = s.numerics.aliasing_tolerance;
  // An elastic blade's modes at the trimmed collective (ElasticModesTrim.hpp); else one trim.
  const ElasticModesTrim trimmed = trim_with_elastic_modes(cfg, problem, guess, topt);
  const auto shared_model = trimmed.model;
  const rotor::RotorModel& model = *shared_model;
  const rotor::TrimSolution& trim = trimmed.trim;
  summary = trim.summary;
  out["trim"] = trim_json(s, trim);
  if (s.rotor.elastic) out["trim"]["elastic_modes"] = elastic_modes_trim_json(trimmed);
  if (model.layout().inflow > 0) {  // inflow states: the orbit carries the induced inflow
    out["trim"]["lambda_mean"] = mean_inflow_ratio(s, trim, model);
    out["inflow"] = inflow_json(s, trim, model);
  }
  if (!trim.converged) {
    throw PhysicsError(
        "trim did not converge: " + std::string(to_string(trim.summary.termination)) + " (" +
        trim.summary.message + "), residual " + std::to_string(trim.summary.residual_norm));
  }
  if (s.analysis == Analysis::kResponse) out["response"] = response_json(s, trim, model);
  if (s.analysis == Analysis::kResponse && s.rotor.elastic)
    out["response"]["blade_loads"] = elastic_blade_loads_json(model, trim, s.numerics.harmonics);

  if (s.analysis == Analysis::kDamping) {
    const bool constant = model.period(trim.inputs) == 0.0;
    rotor::RotorOde ode(shared_model, trim.inputs);
    ode.set_mode(trim.modes);  // a switching section model: the orbit's modes at x0
    const bool eigen = s.numerics.stability == StabilityMethod::kEigen ||
                       (s.numerics.stability == StabilityMethod::kAuto && constant);
    if (eigen && !constant) {
      throw SpecError("/numerics/stability_method",
                      "eigen needs constant coefficients (hover without cyclic pitch)");
    }
    FloquetResult r;
    if (eigen) {
      r = constant_coefficient_modes(ode, trim.x0, 0.0, s.numerics.fd_eps);
    } else if (trim.method == "harmonic_balance") {
      // Floquet about the collocation orbit: Jacobians at its points, monodromy of their
      // trigonometric interpolant (no further integration of the model).
      rotor::TrimSystem at_trim(shared_model, problem, trim.inputs);
      const Eigen::VectorXd p = rotor::pack_parameters(at_trim.unknowns(), trim.inputs);
      // With a sigma error estimate per mode; more samples where it misses the target.
      const int M = static_cast<int>(trim.balance_states.size());
      const JacobianSampler sample = [&](int points) {
        return orbit_jacobians(
            at_trim, p, points == M ? trim.balance_states : resample(trim.balance_states, points),
            s.numerics.fd_eps);
      };
      r = refined_sampled_floquet(sample, M, model.states(), s.numerics.rtol);
      r.summary.rhs_evaluations = at_trim.rhs_count();
    } else {
      FloquetOptions fo;
      fo.integ = integrator_options(s.numerics);
      fo.integ.budget = limit;
      fo.fd_eps = s.numerics.fd_eps;
      fo.threads = job_threads(s, opt);
      r = floquet(ode, trim.x0, fo);
    }
    summary.absorb(r.summary);
    out["damping"] = {{"method", eigen ? "eigen" : "floquet"},
                      {"modes", modes_json(r, model.states())},
                      {"determinant", r.determinant}};
  }
  return out;
}

}  // namespace

nlohmann::json run_job(const nlohmann::json& spec, const RunOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  // Schema and semantic checks once; spring sizing errors surface from the model's
  // constructor as SpecError and are rethrown below, not stored as physics failures.
  validate_against_schema(spec, SchemaKind::kJob);
  const JobSpec s = parse_job_spec(spec);
  json result = {{"schema", "rotorsweep.result/1"},
                 {"analysis", spec.at("analysis")},
                 {"engine", {{"version", engine_version()}, {"model_version", model_version()}}}};
  Summary summary;
  try {
    Budget budget;  // the job's wall time and stop request, checked inside the solvers
    budget.start = t0;
    budget.max_wall_s = options.max_wall_s;
    budget.cancel = options.cancel;
    json physics = run_analysis(s, options, budget, summary);
    result["status"] = "ok";
    result.update(physics);
  } catch (const SpecError&) {
    throw;
  } catch (const std::exception& e) {
    // Memory exhausted is labelled, not the library's bare "std::bad_alloc" (issue 9 defect 10).
    const std::string error = dynamic_cast<const std::bad_alloc*>(&e) != nullptr
                                  ? "out of memory: the job needed more memory than it was given"
                                  : e.what();
    result["status"] = "failed";
    result["error"] = error;
    if (summary.termination == Termination::kOk) summary.termination = Termination::kFailed;
    if (summary.message.empty()) summary.message = error;
  }
  summary.warnings.insert(summary.warnings.begin(), s.warnings.begin(), s.warnings.end());
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result["summary"] = summary.to_json();
  result["warnings"] = summary.warnings;
  return result;
}

std::string engine_version() { return build::kVersion; }
std::string model_version() { return build::kModelVersion; }

nlohmann::json engine_info() {
  const std::string eigen = std::to_string(EIGEN_WORLD_VERSION) + "." +
                            std::to_string(EIGEN_MAJOR_VERSION) + "." +
                            std::to_string(EIGEN_MINOR_VERSION);
  const std::string nl = std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                         std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                         std::to_string(NLOHMANN_JSON_VERSION_PATCH);
  return {{"version", build::kVersion},
          {"model_version", build::kModelVersion},
          {"git_commit", build::kGitCommit},
          {"git_dirty", build::kGitDirty},
          {"compiler", build::kCompiler},
          {"cxx_flags", build::kCxxFlags},
          {"build_type", build::kBuildType},
          {"libraries", {{"eigen", eigen}, {"sundials", SUNDIALS_VERSION}, {"nlohmann_json", nl}}}};
}

}  // namespace rotorsweep::jobs
