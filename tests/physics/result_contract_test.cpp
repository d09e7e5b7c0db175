/// Checks of the result contract (schemas/result.schema.json, docs/jobs-and-results.md), no
/// physics reference: the termination enum (engine/core/Termination.hpp) and
/// summary.termination agree, and trim.shaft_deg reports only what the trim computed.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "engine/core/Termination.hpp"
#include "engine/jobs/SchemaValidator.hpp"
#include "tests/physics/JobFixture.hpp"

namespace rotorsweep::test {
namespace {

TEST(Termination, EveryValueRoundTrips) {
  std::set<std::string> names;
  for (Termination t : kAllTerminations) {
    const std::string s(to_string(t));
    EXPECT_EQ(termination_from_string(s), t) << s;
    names.insert(s);
  }
  EXPECT_EQ(names.size(), kAllTerminations.size()) << "two values share a string";
  EXPECT_FALSE(termination_from_string("okay").has_value());
  EXPECT_FALSE(termination_from_string("").has_value());
}

// The enum of summary.termination in the result schema compiled into the engine is exactly
// the set of the enum's strings (in either direction: no value the engine can report is
// rejected by the schema, no schema value is one the engine never reports).
TEST(Termination, ResultSchemaEnumIsTheEnumsStrings) {
  const auto schema = nlohmann::json::parse(jobs::schema_text(jobs::SchemaKind::kResult));
  const auto& e =
      schema.at("properties").at("summary").at("properties").at("termination").at("enum");
  std::set<std::string> in_schema, in_enum;
  for (const auto& v : e) in_schema.insert(v.get<std::string>());
  for (Termination t : kAllTerminations) in_enum.insert(std::string(to_string(t)));
  EXPECT_EQ(in_schema, in_enum);
  EXPECT_EQ(e.size(), in_schema.size()) << "duplicate strings in the schema's enum";
}

// An iteration cap: the soft-in-plane wind-tunnel trim by shooting with one Newton iteration
// cannot converge; the job fails and its summary says why with the cap's value.
TEST(Termination, IterationCapIsReportedAsMaxIterations) {
  auto spec = load_example("soft_inplane_mu03.job.json");
  spec["analysis"] = "trim";
  spec["trim"]["max_iterations"] = 1;
  spec["numerics"]["periodic_method"] = "shooting";  // no harmonic-balance fallback
  const auto r = jobs::run_job(spec, jobs::RunOptions{});
  EXPECT_EQ(r.at("status"), "failed");
  const std::string t = r.at("summary").at("termination").get<std::string>();
  EXPECT_EQ(termination_from_string(t), Termination::kMaxIterations) << r.at("summary").dump();
}

// No trim type solves for the shaft roll and no input sets it: phi_s is null (it was a
// hard-coded 0 that read as a trim result), alpha_s is the job's shaft angle, and the result
// is valid against the result schema.
TEST(ResultContract, ShaftRollIsNullAndShaftAngleIsTheInput) {
  auto spec = load_example("soft_inplane_mu03.job.json");
  spec["analysis"] = "trim";
  spec["condition"]["shaft_angle_deg"] = -4.0;
  const auto r = run_ok(spec);
  const auto& shaft = r.at("trim").at("shaft_deg");
  EXPECT_TRUE(shaft.at("phi_s").is_null()) << shaft.dump();
  EXPECT_DOUBLE_EQ(shaft.at("alpha_s").get<double>(), -4.0);
  EXPECT_NO_THROW(jobs::validate_against_schema(r, jobs::SchemaKind::kResult));
}

}  // namespace
}  // namespace rotorsweep::test
