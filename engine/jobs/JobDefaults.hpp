#pragma once
/// \file JobDefaults.hpp
/// The defaults of every optional job field, in one place (they mirror the "default"
/// keywords of schemas/job.schema.json, which a test checks).

#include <nlohmann/json.hpp>

namespace rotorsweep::jobs {

/// The default values as a JSON object shaped like a job.
const nlohmann::json& job_defaults();

/// `spec` with every missing optional field filled from job_defaults() (objects merged
/// recursively; arrays and values given in `spec` win).
nlohmann::json with_defaults(const nlohmann::json& spec);
/// with_defaults(spec) merging into `spec` itself (no copy of it).
nlohmann::json with_defaults(nlohmann::json&& spec);

}  // namespace rotorsweep::jobs
