#include "engine/jobs/ElasticModesTrim.hpp"

#include <cmath>

#include "engine/structure/ElasticBlade.hpp"

namespace rotorsweep::jobs {

ElasticModesTrim trim_with_elastic_modes(rotor::RotorConfig config,
                                         const rotor::TrimProblem& problem,
                                         const rotor::RotorInputs& guess,
                                         const rotor::TrimOptions& options) {
  ElasticModesTrim out;
  out.model = std::make_shared<const rotor::RotorModel>(config);
  out.trim = rotor::trim_rotor(*out.model, problem, guess, options);
  if (!config.elastic) return out;
  auto& beam = config.elastic_blade.beam;
  out.modes_pitch = beam.pitch;
  out.change = std::abs(out.trim.inputs.theta0 - beam.pitch);
  if (!config.elastic_blade.modes_at_trim) return out;
  int iterations = 0;
  long rhs = 0;  // work of the earlier trims, counted in the last's summary
  while (out.trim.converged && out.change >= kModesPitchTolerance &&
         out.trims < kModesPitchMaxTrims) {
    iterations += out.trim.summary.iterations;
    rhs += out.trim.summary.rhs_evaluations;
    beam.pitch = out.trim.inputs.theta0;
    out.model = std::make_shared<const rotor::RotorModel>(config);
    out.trim = rotor::trim_rotor(*out.model, problem, out.trim.inputs, options);
    out.modes_pitch = beam.pitch;
    out.change = std::abs(out.trim.inputs.theta0 - beam.pitch);
    ++out.trims;
  }
  out.trim.summary.iterations += iterations;
  out.trim.summary.rhs_evaluations += rhs;
  return out;
}

nlohmann::json elastic_modes_trim_json(const ElasticModesTrim& trimmed) {
  const auto& blade = std::get<structure::ElasticBlade>(trimmed.model->blade());
  constexpr double kToDeg = 180.0 / std::numbers::pi;
  nlohmann::json modes = nlohmann::json::array();
  for (const auto& m : blade.modes())
    modes.push_back({{"label", m.label}, {"frequency_per_rev", m.frequency}});
  return {{"pitch_deg", kToDeg * trimmed.modes_pitch},
          {"source", blade.params().modes_at_trim ? "trim" : "given"},
          {"trims", trimmed.trims},
          {"change_deg", kToDeg * trimmed.change},
          {"modes", modes}};
}

}  // namespace rotorsweep::jobs
