/// \file JobNormalizer.cpp
#include "engine/jobs/JobNormalizer.hpp"

#include <functional>
#include <utility>

#include "engine/core/SpecError.hpp"
#include "engine/jobs/JobDefaults.hpp"
#include "engine/jobs/JobSpec.hpp"
#include "engine/jobs/RunJob.hpp"
#include "engine/jobs/SchemaValidator.hpp"
#include "engine/structure/RigidBlade.hpp"

namespace rotorsweep::jobs {

std::size_t JobNormalizer::BladeHash::operator()(const structure::RigidBladeParams& p) const {
  std::size_t h = 0;
  for (double v : {p.flap_frequency, p.lag_frequency, p.torsion_frequency, p.hinge_offset,
                   p.precone, p.twist, p.flap_lag_coupling, p.pitch_flap}) {
    h = h * 1000003u ^ std::hash<double>{}(v);
  }
  return h;
}

/// The semantic checks beyond the schema of a job with its defaults filled in.
void JobNormalizer::check_defaulted(const nlohmann::json& defaulted) {
  const JobSpec s = parse_defaulted_job_spec(defaulted);
  // Spring sizing errors are spec errors; the blade alone sizes its springs (a whole rotor
  // model would also build its quadrature and state layout for nothing).
  if (s.rotor.elastic) return;  // parse_elastic_blade built and checked the beam
  if (s.analysis == Analysis::kSection) return;  // no blade in a section job
  const structure::RigidBladeParams blade = rotor_config(s).blade;
  if (sized_.count(blade) != 0) return;
  const structure::RigidBlade check(blade);
  (void)check;
  if (sized_.size() >= kMaxRemembered) sized_.clear();
  sized_.insert(blade);
}

void JobNormalizer::validate(const nlohmann::json& spec) {
  schema_validator(SchemaKind::kJob).validate(spec, schema_memo_);
  if (!spec.is_object()) throw SpecError("", "a job must be a JSON object");
  check_defaulted(with_defaults(spec));
}

nlohmann::json JobNormalizer::normalize(const nlohmann::json& spec) {
  return normalize(nlohmann::json(spec));
}

nlohmann::json JobNormalizer::normalize(nlohmann::json&& spec) {
  schema_validator(SchemaKind::kJob).validate(spec, schema_memo_);
  if (!spec.is_object()) throw SpecError("", "a job must be a JSON object");
  nlohmann::json defaulted = with_defaults(std::move(spec));
  check_defaulted(defaulted);
  return defaulted;
}

void validate_job(const nlohmann::json& spec) { JobNormalizer().validate(spec); }

nlohmann::json normalize_job(const nlohmann::json& spec) { return JobNormalizer().normalize(spec); }

}  // namespace rotorsweep::jobs
