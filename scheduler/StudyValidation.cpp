/// \file StudyValidation.cpp
#include "scheduler/StudyValidation.hpp"

#include <stdexcept>
// GCC 12 reports a false -Wrestrict inside valijson's inlined json_pointer helpers (clang has
// no such warning group: it would warn about the pragma).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#include "scheduler/JsonPointerToken.hpp"
#include "scheduler/Study.hpp"
#include "scheduler/StudySchemaMessage.hpp"
#include "scheduler/StudySchemaText.hpp"

namespace rotorsweep::sched {
namespace {

/// valijson's context ("<root>", "[axes]", "[0]") as reference tokens ({"axes", "0"}).
std::vector<std::string> context_tokens(const std::vector<std::string>& context) {
  std::vector<std::string> out;
  for (const std::string& part : context) {
    if (part.size() < 2 || part.front() != '[' || part.back() != ']') continue;  // "<root>"
    out.push_back(part.substr(1, part.size() - 2));
  }
  return out;
}

}  // namespace

nlohmann::json study_schema() { return nlohmann::json::parse(kStudySchemaText); }

void validate_study_schema(const nlohmann::json& study) {
  const nlohmann::json schema_doc = study_schema();
  valijson::Schema schema;
  valijson::SchemaParser parser;
  valijson::adapters::NlohmannJsonAdapter schema_adapter(schema_doc);
  parser.populateSchema(schema_adapter, schema);
  valijson::Validator validator;
  valijson::ValidationResults results;
  valijson::adapters::NlohmannJsonAdapter target(study);
  if (validator.validate(schema, target, &results)) return;
  // Report the most specific (deepest) error; the first of equals.
  valijson::ValidationResults::Error best;
  bool have = false;
  valijson::ValidationResults::Error e;
  while (results.popError(e)) {
    if (!have || e.context.size() > best.context.size()) {
      best = e;
      have = true;
    }
  }
  const StudySchemaMessage m =
      explain_study_schema_error(schema_doc, study, context_tokens(best.context), best.description);
  throw std::runtime_error(m.pointer + ": " + m.message);
}

void validate_study_json(const nlohmann::json& study, const std::string& study_path) {
  (void)Study::from_json(study, study_path);
}

}  // namespace rotorsweep::sched
