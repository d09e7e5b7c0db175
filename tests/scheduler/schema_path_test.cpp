/// \file schema_path_test.cpp
/// Output selectors followed through a JSON Schema: what no valid document can have is
/// reported with the selector prefix at fault; descriptions, types and units are read from
/// the schema; and the repository's own result schema accepts the selectors the examples use
/// and rejects misspelt ones.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "scheduler/SchemaPath.hpp"

namespace rotorsweep::sched {
namespace {

nlohmann::json small_schema() {
  return nlohmann::json::parse(R"({
    "type": "object", "additionalProperties": false,
    "properties": {
      "trim": {"type": "object", "additionalProperties": false,
               "properties": {"converged": {"type": "boolean", "description": "Whether it met the tolerance."},
                              "CT": {"type": "number", "description": "Thrust coefficient (dimensionless)."}}},
      "modes": {"type": "array", "items": {"$ref": "#/definitions/mode"}},
      "open": {"type": "object", "description": "Layout is open."},
      "shares": {"type": "object", "additionalProperties": {"type": "number"}},
      "either": {"oneOf": [{"type": "object", "properties": {"a": {"type": "number"}}, "additionalProperties": false},
                           {"type": "object", "properties": {"b": {"type": "string"}}, "additionalProperties": false}]}
    },
    "definitions": {
      "mode": {"type": "object", "additionalProperties": false,
               "properties": {"label": {"type": "string"},
                              "sigma": {"type": "number", "description": "Real part, 1/rev."}}}
    }})");
}

SchemaField field(const std::string& selector) {
  return schema_field(small_schema(), OutputSelector(selector));
}

TEST(SchemaPath, MembersIndicesAndFiltersThroughRefs) {
  const SchemaField sigma = field("/modes/label=lag1/sigma");
  EXPECT_TRUE(sigma.possible);
  EXPECT_FALSE(sigma.open);
  EXPECT_EQ(sigma.description, "Real part, 1/rev.");
  EXPECT_EQ(sigma.types, std::vector<std::string>{"number"});
  EXPECT_EQ(sigma.unit, "1/rev");
  EXPECT_TRUE(field("/modes/0/label").possible);
  const SchemaField converged = field("/trim/converged");
  EXPECT_EQ(converged.types, std::vector<std::string>{"boolean"});
  EXPECT_EQ(field("/trim/CT").unit, "1");
}

TEST(SchemaPath, ImpossibleSelectorsNameThePrefixAtFault) {
  const SchemaField typo = field("/trim/CTT");
  EXPECT_FALSE(typo.possible);
  EXPECT_EQ(typo.problem.rfind("/trim/CTT: the result schema has no member \"CTT\"", 0), 0u)
      << typo.problem;
  EXPECT_NE(typo.problem.find("CT, converged"), std::string::npos) << typo.problem;
  const SchemaField filter = field("/modes/name=lag1/sigma");
  EXPECT_FALSE(filter.possible);
  EXPECT_NE(filter.problem.find("no member \"name\""), std::string::npos) << filter.problem;
  const SchemaField not_array = field("/trim/0");
  EXPECT_FALSE(not_array.possible);
  EXPECT_NE(not_array.problem.find("not an array"), std::string::npos) << not_array.problem;
  EXPECT_FALSE(field("/trim/converged/x").possible);  // below a boolean
  EXPECT_FALSE(field("/nothing").possible);
}

TEST(SchemaPath, OpenPartsAndAdditionalPropertiesAndBranches) {
  EXPECT_TRUE(field("/open/anything/deep").possible);
  EXPECT_TRUE(field("/open/anything/deep").open);
  EXPECT_EQ(field("/shares/flap").types, std::vector<std::string>{"number"});
  EXPECT_TRUE(field("/either/a").possible);
  EXPECT_TRUE(field("/either/b").possible);
  EXPECT_FALSE(field("/either/c").possible);
}

TEST(SchemaPath, UnitsFromNamesAndDescriptions) {
  EXPECT_EQ(unit_of("theta0", "Collective pitch at r = 0, degrees."), "deg");
  EXPECT_EQ(unit_of("beta1c_deg", ""), "deg");
  EXPECT_EQ(unit_of("frequency_per_rev", "Imaginary part"), "1/rev");
  EXPECT_EQ(unit_of("wall_s", "Wall-clock time"), "s");
  EXPECT_EQ(unit_of("truncation", "largest amplitude, over the coordinates, rad."), "rad");
  EXPECT_EQ(unit_of("damping_ratio", "Damping ratio (dimensionless)"), "1");
  EXPECT_EQ(unit_of("label", "Mode name"), "");
}

nlohmann::json repository_result_schema() {
  std::ifstream in(std::string(ROTORSWEEP_SOURCE_DIR) + "/schemas/result.schema.json");
  std::stringstream text;
  text << in.rdbuf();
  return nlohmann::json::parse(text.str());
}

TEST(SchemaPath, RepositoryResultSchema) {
  const nlohmann::json schema = repository_result_schema();
  for (const char* ok : {"/damping/modes/label=lag1/sigma", "/trim/controls_deg/theta0", "/trim/CT",
                         "/spec_key", "/response/tip/flap", "/summary/iterations",
                         "/response/hub_loads/anything", "/modes/0/frequency_per_rev"}) {
    EXPECT_TRUE(schema_field(schema, OutputSelector(ok)).possible) << ok;
  }
  for (const char* bad : {"/damping/mode/label=lag1/sigma", "/damping/modes/label=lag1/sigma_re",
                          "/trim/controls/theta0", "/damping/modes/mode=lag1/sigma"}) {
    EXPECT_FALSE(schema_field(schema, OutputSelector(bad)).possible) << bad;
  }
  const SchemaField theta0 = schema_field(schema, OutputSelector("/trim/controls_deg/theta0"));
  EXPECT_EQ(theta0.unit, "deg");
  EXPECT_EQ(theta0.types, std::vector<std::string>{"number"});
  EXPECT_EQ(schema_field(schema, OutputSelector("/trim/converged")).types,
            std::vector<std::string>{"boolean"});
  EXPECT_EQ(schema_field(schema, OutputSelector("/response/tip/flap")).types,
            std::vector<std::string>{"array"});
}

}  // namespace
}  // namespace rotorsweep::sched
