#pragma once
/// \file StudyValidation.hpp
/// Checks of a study document against schemas/study.schema.json (compiled into the binary)
/// and the semantic rules the schema cannot express.

#include <nlohmann/json.hpp>
#include <string>

namespace rotorsweep::sched {

/// Validates a study: the JSON schema first (valijson), then the semantics (axis paths are
/// JSON pointers, labels unique, zip groups name existing axes of equal length, exclude keys
/// name axes, selectors parse, output names unique and distinct from axis labels, a "$ref"
/// base can be read relative to `study_path`). Throws std::runtime_error whose what() is
/// "<json pointer>: <message>".
void validate_study_json(const nlohmann::json& study, const std::string& study_path);

/// Schema check only (no semantic rules, no file access). Throws like validate_study_json.
void validate_study_schema(const nlohmann::json& study);

/// The study schema as compiled into the binary.
nlohmann::json study_schema();

}  // namespace rotorsweep::sched
