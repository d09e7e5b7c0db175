/// \file bounds_test.cpp
/// The job schema and the engine agree on every numeric bound: for each field of
/// schemas/job.schema.json with a minimum or maximum (inclusive or exclusive), the engine's
/// own parser (parse_job_spec, called without the schema validator) accepts the bound (or a
/// value just inside an exclusive one) and rejects a value just past it, naming the field.
/// A bound that only one of them knows would make a job valid for one and not the other.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/core/SpecError.hpp"
#include "engine/jobs/JobSpec.hpp"

namespace rotorsweep::test {
namespace {

using nlohmann::json;

json load(const std::string& path) {
  std::ifstream in(std::string(ROTORSWEEP_SOURCE_DIR) + "/" + path);
  return json::parse(in);
}

struct Bound {
  std::string pointer;
  bool integer = false;
  std::string kind;  ///< minimum, maximum, exclusiveMinimum, exclusiveMaximum
  double value = 0.0;
};

void collect(const json& schema, const json& node, const std::string& path,
             std::vector<Bound>& out) {
  if (node.contains("$ref")) {
    const std::string ref = node["$ref"].get<std::string>();  // "#/definitions/x"
    collect(schema, schema.at(json::json_pointer(ref.substr(1))), path, out);
    return;
  }
  if (node.contains("properties"))
    for (const auto& [key, sub] : node["properties"].items())
      collect(schema, sub, path + "/" + key, out);
  if (node.contains("items") && node["items"].is_object())
    collect(schema, node["items"], path + "/0", out);
  const std::string type = node.value("type", "");
  if (type != "number" && type != "integer") return;
  for (const char* kind : {"minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum"})
    if (node.contains(kind))
      out.push_back({path, type == "integer", kind, node[kind].get<double>()});
}

/// The SpecError pointer parse_job_spec throws for `job`, or "" when it parses.
std::string parse_error(const json& job) {
  try {
    (void)jobs::parse_job_spec(job);
  } catch (const SpecError& e) {
    return e.pointer().empty() ? "/" : e.pointer();
  }
  return "";
}

TEST(SchemaBounds, EngineAndSchemaAgreeOnEveryNumericBound) {
  const json schema = load("schemas/job.schema.json");
  std::vector<Bound> bounds;
  collect(schema, schema, "", bounds);
  ASSERT_GT(bounds.size(), 40u);

  json base = load("studies/examples/soft_inplane_mu03.job.json");
  base["excitation"]["pitch"] = json::array({{{"harmonic", 4}, {"amplitude_deg", 1.0}}});
  ASSERT_EQ(parse_error(base), "");

  for (const Bound& b : bounds) {
    json job = base;
    // Thrust is given one way at a time.
    if (b.pointer == "/condition/CT_sigma" || b.pointer == "/condition/CW")
      job["condition"].erase("CT");
    const double step = b.integer ? 1.0 : 1e-9 * std::max(1.0, std::abs(b.value));
    const bool lower = b.kind == "minimum" || b.kind == "exclusiveMinimum";
    const bool exclusive = b.kind.rfind("exclusive", 0) == 0;
    const double inside = exclusive ? b.value + (lower ? step : -step) : b.value;
    const double outside = exclusive ? b.value : b.value + (lower ? -step : step);
    auto at = [&](double v) {
      json j = job;
      if (b.integer)
        j[json::json_pointer(b.pointer)] = static_cast<long>(std::llround(v));
      else
        j[json::json_pointer(b.pointer)] = v;
      return parse_error(j);
    };
    EXPECT_NE(at(inside), b.pointer) << b.pointer << " " << b.kind << " " << b.value
                                     << ": the engine rejects a value the schema accepts";
    EXPECT_EQ(at(outside), b.pointer) << b.pointer << " " << b.kind << " " << b.value
                                      << ": the engine accepts a value the schema rejects";
  }
}

}  // namespace
}  // namespace rotorsweep::test
