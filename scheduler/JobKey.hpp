#pragma once
/// \file JobKey.hpp
/// Content key of a job: what the store caches results under.

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace rotorsweep::sched {

/// Key of a job: lowercase hex SHA-256 of `canonical_json(normalized_spec) + "\n" +
/// model_version`. Pass the NORMALIZED spec (defaults filled) so that a spec that spells a
/// default out and one that omits it share a key; the model version makes every key change
/// when the physics may have changed.
std::string job_key(const nlohmann::json& normalized_spec, std::string_view model_version);

/// Same, from an already canonical text.
std::string job_key_of_canonical(std::string_view canonical_spec, std::string_view model_version);

}  // namespace rotorsweep::sched
