/// \file StudyValidation.cpp
#include "scheduler/StudyValidation.hpp"

#include <stdexcept>
// GCC 12 reports a false -Wrestrict inside valijson's inlined json_pointer helpers.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wrestrict"
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>
#pragma GCC diagnostic pop

#include "scheduler/JsonPointerToken.hpp"
#include "scheduler/Study.hpp"
#include "scheduler/StudySchemaText.hpp"

namespace rotorsweep::sched {
namespace {

/// valijson's context ("<root>", "[axes]", "[0]") as a JSON pointer ("/axes/0").
std::string context_to_pointer(const std::vector<std::string>& context) {
  std::string out;
  for (const std::string& part : context) {
    if (part.size() < 2 || part.front() != '[' || part.back() != ']') continue;  // "<root>"
    out.push_back('/');
    out += escape_pointer_token(part.substr(1, part.size() - 2));
  }
  return out.empty() ? "/" : out;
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
  throw std::runtime_error(context_to_pointer(best.context) + ": " + best.description);
}

void validate_study_json(const nlohmann::json& study, const std::string& study_path) {
  (void)Study::from_json(study, study_path);
}

}  // namespace rotorsweep::sched
