/// \file JobKey.cpp
#include "scheduler/JobKey.hpp"

#include "scheduler/CanonicalJson.hpp"
#include "scheduler/Sha256.hpp"

namespace rotorsweep::sched {

std::string job_key_of_canonical(std::string_view canonical_spec, std::string_view model_version) {
  Sha256 h;
  h.update(canonical_spec);
  h.update("\n");
  h.update(model_version);
  return Sha256::to_hex(h.finish());
}

std::string job_key(const nlohmann::json& normalized_spec, std::string_view model_version) {
  return job_key_of_canonical(canonical_json(normalized_spec), model_version);
}

}  // namespace rotorsweep::sched
