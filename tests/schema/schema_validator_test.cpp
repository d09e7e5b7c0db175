/// \file schema_validator_test.cpp
/// Unit tests of the job and result schemas and of the pointer/message translation of
/// rotorsweep::jobs::SchemaValidator.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "engine/core/SpecError.hpp"
#include "engine/jobs/JobDefaults.hpp"
#include "engine/jobs/SchemaValidator.hpp"

namespace {

using nlohmann::json;
using rotorsweep::SpecError;
using rotorsweep::jobs::SchemaKind;
using rotorsweep::jobs::SchemaValidator;
using rotorsweep::jobs::SchemaViolation;
using rotorsweep::jobs::validate_against_schema;

/// The smallest valid job: the three required blocks and the required rotor fields.
json minimal_job() {
  return json::parse(R"({
    "schema": "rotorsweep.job/1",
    "analysis": "trim",
    "rotor": {"blades": 4, "solidity": 0.07, "lock_number": 5.5, "blade": {"model": "rigid"}}
  })");
}

/// A job that sets every block (values inside every range).
json full_job() {
  return json::parse(R"({
    "schema": "rotorsweep.job/1",
    "analysis": "damping",
    "label": "fig 3, curve a",
    "notes": "all blocks present",
    "rotor": {
      "blades": 3, "solidity": 0.05, "lock_number": 8, "precone_deg": 2.5, "twist_deg": -8,
      "root_cutout": 0.2, "tip_loss": 0.97, "radius_m": 5.5, "tip_speed_mps": 210, "rpm": 365,
      "blade": {
        "model": "rigid", "dofs": ["flap", "lag"], "flap_frequency_per_rev": 1.125,
        "lag_frequency_per_rev": 0.732, "torsion_frequency_per_rev": 3.17, "hinge_offset": 0.05,
        "cg_offset_chord": 0, "ac_offset_chord": 0, "pitch_radius_of_gyration_chord": 0.25,
        "flap_lag_coupling": 0.5, "pitch_flap_coupling": -0.4, "pitch_lag_coupling": 0.2,
        "damping": {"flap": 0, "lag": 0.01, "torsion": 0.02},
        "elements": 10, "modes": 6, "stiffness": {"EI_flap": 0.01}, "inertia": {"mass": 1}
      },
      "airfoil": {"lift_slope": 5.73, "cd0": 0.0079, "cm0": 0, "table": "NACA0012"}
    },
    "aero": {"model": "greenberg_finite_state", "apparent_mass": true, "reverse_flow": true,
             "small_angle": false, "compressibility": false, "stations": 16},
    "inflow": {"model": "peters_he", "harmonics": 4, "constant_L": true},
    "condition": {"advance_ratio": 0.3, "shaft_angle_deg": -3, "CT_sigma": 0.07,
                  "CW": 0.005, "tip_mach": 0.6},
    "trim": {"type": "wind_tunnel", "controls_deg": {"theta0": 8, "theta1c": 0, "theta1s": -2},
             "targets": {"beta1c_deg": 0, "beta1s_deg": 0}, "tolerance": 1e-9,
             "max_iterations": 40},
    "excitation": {"pitch": [{"harmonic": 4, "amplitude_deg": 1, "phase_deg": 30}]},
    "numerics": {"rtol": 1e-9, "atol": 1e-11, "integrator": "bdf", "periodic_tolerance": 1e-8,
                 "max_iterations": 30, "fd_eps": 1e-7, "transient_periods": 4,
                 "output_points": 180, "harmonics": 10, "stability_method": "floquet",
                 "threads": 2}
  })");
}

/// The violations of `doc` against the job schema (parsed once for all tests).
std::vector<SchemaViolation> job_violations(const json& doc) {
  static const SchemaValidator validator(SchemaKind::kJob);
  return validator.violations(doc);
}

/// The SpecError thrown by validate_against_schema; fails the test if none is thrown.
SpecError expect_spec_error(const json& doc, SchemaKind kind = SchemaKind::kJob) {
  try {
    validate_against_schema(doc, kind);
  } catch (const SpecError& e) {
    return e;
  }
  ADD_FAILURE() << "no SpecError for " << doc.dump();
  return SpecError("<none>", "<none>");
}

/// The first line of an error message (further lines list further violations).
std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

// ---------------------------------------------------------------------------------------------
// Valid documents

TEST(JobSchema, MinimalJobIsValid) {
  EXPECT_NO_THROW(validate_against_schema(minimal_job(), SchemaKind::kJob));
  EXPECT_TRUE(job_violations(minimal_job()).empty());
}

TEST(JobSchema, FullJobIsValid) {
  const auto found = job_violations(full_job());
  for (const auto& v : found) {
    ADD_FAILURE() << v.pointer << ": " << v.message;
  }
}

TEST(JobSchema, ConstantInflowWithLambdaIsValid) {
  json job = minimal_job();
  job["inflow"] = {{"model", "constant"}, {"lambda", 0.05}};
  EXPECT_TRUE(job_violations(job).empty());
}

TEST(JobSchema, EveryAnalysisAndModelNameIsAccepted) {
  for (const char* analysis : {"trim", "response", "damping", "modes", "flutter_boundary"}) {
    json job = minimal_job();
    job["analysis"] = analysis;
    EXPECT_TRUE(job_violations(job).empty()) << analysis;
  }
  for (const char* model : {"quasi_steady", "greenberg_finite_state", "leishman_beddoes", "onera",
                            "theodorsen", "loewy"}) {
    json job = minimal_job();
    job["aero"] = {{"model", model}};
    EXPECT_TRUE(job_violations(job).empty()) << model;
  }
  for (const char* model : {"uniform", "linear", "pitt_peters", "peters_he"}) {
    json job = minimal_job();
    job["inflow"] = {{"model", model}};
    EXPECT_TRUE(job_violations(job).empty()) << model;
  }
  for (const char* type :
       {"fixed_controls", "wind_tunnel", "propulsive", "thrust_tpp", "min_root_flap_moment"}) {
    json job = minimal_job();
    job["trim"] = {{"type", type}};
    EXPECT_TRUE(job_violations(job).empty()) << type;
  }
}

TEST(JobSchema, InclusiveAndExclusiveBoundsAreHonoured) {
  json job = minimal_job();
  job["rotor"]["solidity"] = 0.5;             // (0, 0.5]: upper bound included
  job["rotor"]["blade"]["hinge_offset"] = 0;  // [0, 0.5): lower bound included
  job["condition"] = {{"tip_mach", 0}};       // [0, 1)
  EXPECT_TRUE(job_violations(job).empty());

  job["rotor"]["blade"]["hinge_offset"] = 0.5;
  const auto found = job_violations(job);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].pointer, "/rotor/blade/hinge_offset");
  EXPECT_EQ(found[0].message, "must be < 0.5, got 0.5 (allowed range [0, 0.5))");
}

// ---------------------------------------------------------------------------------------------
// Error classes: pointer and message

TEST(JobSchema, MissingRequiredPropertyPointsAtTheMissingField) {
  json job = minimal_job();
  job["rotor"].erase("lock_number");
  const SpecError e = expect_spec_error(job);
  EXPECT_EQ(e.pointer(), "/rotor/lock_number");
  EXPECT_EQ(first_line(e.what()), "/rotor/lock_number: required property 'lock_number' is missing");
}

TEST(JobSchema, MissingTopLevelAndNestedRequired) {
  json job = minimal_job();
  job.erase("analysis");
  EXPECT_EQ(expect_spec_error(job).pointer(), "/analysis");

  job = minimal_job();
  job["rotor"]["blade"].erase("model");
  const auto found = job_violations(job);
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(found[0].pointer, "/rotor/blade/model");
  EXPECT_EQ(found[0].message, "required property 'model' is missing");
}

TEST(JobSchema, WrongTypeNamesExpectedAndActualType) {
  json job = minimal_job();
  job["rotor"]["blade"]["flap_frequency_per_rev"] = "1.1";
  const SpecError e = expect_spec_error(job);
  EXPECT_EQ(e.pointer(), "/rotor/blade/flap_frequency_per_rev");
  EXPECT_EQ(first_line(e.what()),
            "/rotor/blade/flap_frequency_per_rev: expected a number, got string \"1.1\"");
}

TEST(JobSchema, IntegerFieldRejectsFraction) {
  json job = minimal_job();
  job["rotor"]["blades"] = 2.5;
  const auto found = job_violations(job);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].pointer, "/rotor/blades");
  EXPECT_EQ(found[0].message, "expected an integer, got number 2.5");
}

TEST(JobSchema, BooleanFieldRejectsString) {
  json job = minimal_job();
  job["aero"] = {{"apparent_mass", "yes"}};
  const auto found = job_violations(job);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].pointer, "/aero/apparent_mass");
  EXPECT_EQ(found[0].message, "expected a boolean (true or false), got string \"yes\"");
}

TEST(JobSchema, WrongTypeOfABlock) {
  json job = minimal_job();
  job["rotor"] = json::array();
  const auto found = job_violations(job);
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(found[0].pointer, "/rotor");
  EXPECT_EQ(found[0].message, "expected an object, got array");
}

TEST(JobSchema, DocumentThatIsNotAnObject) {
  const SpecError e = expect_spec_error(json(42));
  EXPECT_EQ(e.pointer(), "");
  EXPECT_EQ(first_line(e.what()), "/: expected an object, got number 42");
}

TEST(JobSchema, BelowInclusiveMinimum) {
  json job = minimal_job();
  job["rotor"]["blade"]["damping"] = {{"lag", -0.1}};
  const SpecError e = expect_spec_error(job);
  EXPECT_EQ(e.pointer(), "/rotor/blade/damping/lag");
  EXPECT_EQ(first_line(e.what()),
            "/rotor/blade/damping/lag: must be >= 0, got -0.1 (allowed range [0, 1])");
}

TEST(JobSchema, AtExclusiveMinimum) {
  json job = minimal_job();
  job["rotor"]["lock_number"] = 0;
  const auto found = job_violations(job);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].pointer, "/rotor/lock_number");
  EXPECT_EQ(found[0].message, "must be > 0, got 0 (allowed range (0, 30])");
}

TEST(JobSchema, AboveMaximum) {
  json job = minimal_job();
  job["rotor"]["blades"] = 13;
  const auto found = job_violations(job);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].pointer, "/rotor/blades");
  EXPECT_EQ(found[0].message, "must be <= 12, got 13 (allowed range [1, 12])");
}

TEST(JobSchema, SmallBoundsAreQuotedExactly) {
  // valijson prints bounds with std::to_string (1e-3 -> "0.001000"); the message quotes the
  // schema's number instead.
  json job = minimal_job();
  job["numerics"] = {{"rtol", 0.01}};
  const auto found = job_violations(job);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].pointer, "/numerics/rtol");
  EXPECT_EQ(found[0].message, "must be <= 0.001, got 0.01 (allowed range (0, 0.001])");
}

TEST(JobSchema, UnknownModelNameListsTheChoices) {
  json job = minimal_job();
  job["aero"] = {{"model", "quasisteady"}};
  const SpecError e = expect_spec_error(job);
  EXPECT_EQ(e.pointer(), "/aero/model");
  EXPECT_EQ(first_line(e.what()),
            "/aero/model: must be one of quasi_steady, greenberg_finite_state, leishman_beddoes, "
            "onera, theodorsen, loewy, got \"quasisteady\" (did you mean quasi_steady?)");
}

TEST(JobSchema, UnknownEnumWithoutCloseMatch) {
  json job = minimal_job();
  job["inflow"] = {{"model", "vortex_lattice"}};
  const auto found = job_violations(job);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].pointer, "/inflow/model");
  EXPECT_EQ(found[0].message,
            "must be one of constant, uniform, linear, pitt_peters, peters_he, got "
            "\"vortex_lattice\"");
}

TEST(JobSchema, UnknownPropertyIsCaughtWithSuggestion) {
  json job = minimal_job();
  job["rotor"]["blade"]["flap_frequncy_per_rev"] = 1.1;
  const SpecError e = expect_spec_error(job);
  EXPECT_EQ(e.pointer(), "/rotor/blade/flap_frequncy_per_rev");
  EXPECT_EQ(first_line(e.what()),
            "/rotor/blade/flap_frequncy_per_rev: unknown property 'flap_frequncy_per_rev' (did "
            "you mean 'flap_frequency_per_rev'?)");
}

TEST(JobSchema, UnknownPropertyWithoutCloseMatchListsAllowedNames) {
  json job = minimal_job();
  job["trim"] = {{"controls_deg", {{"collective", 8}}}};
  const auto found = job_violations(job);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].pointer, "/trim/controls_deg/collective");
  EXPECT_EQ(found[0].message,
            "unknown property 'collective'; allowed here: theta0, theta1c, theta1s");
}

TEST(JobSchema, EveryUnknownPropertyIsReported) {
  json job = minimal_job();
  job["speed"] = 1;
  job["colour"] = "red";
  const auto found = job_violations(job);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].pointer, "/colour");
  EXPECT_EQ(found[1].pointer, "/speed");
}

TEST(JobSchema, WrongSchemaVersion) {
  json job = minimal_job();
  job["schema"] = "rotorsweep.job/2";
  const auto found = job_violations(job);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].pointer, "/schema");
  EXPECT_EQ(found[0].message, "must be \"rotorsweep.job/1\", got \"rotorsweep.job/2\"");
}

TEST(JobSchema, ConstantInflowRequiresLambda) {
  json job = minimal_job();
  job["inflow"] = {{"model", "constant"}};
  const SpecError e = expect_spec_error(job);
  EXPECT_EQ(e.pointer(), "/inflow/lambda");
  EXPECT_EQ(first_line(e.what()),
            "/inflow/lambda: required property 'lambda' is missing (required when inflow.model is "
            "constant)");
}

TEST(JobSchema, CTAndCTSigmaAreMutuallyExclusive) {
  json job = minimal_job();
  job["condition"] = {{"CT", 0.005}, {"CT_sigma", 0.07}};
  const auto found = job_violations(job);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].pointer, "/condition");
  EXPECT_EQ(found[0].message, "give at most one of CT and CT_sigma");
}

TEST(JobSchema, DofsMustBeUniqueKnownAndNonEmpty) {
  json job = minimal_job();
  job["rotor"]["blade"]["dofs"] = {"flap", "flap"};
  auto found = job_violations(job);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].pointer, "/rotor/blade/dofs/1");
  EXPECT_EQ(found[0].message, "duplicate of item 0 (\"flap\"); items must be unique");

  job["rotor"]["blade"]["dofs"] = json::array();
  found = job_violations(job);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].pointer, "/rotor/blade/dofs");
  EXPECT_EQ(found[0].message, "must have at least 1 item(s), got 0");

  job["rotor"]["blade"]["dofs"] = {"flap", "pitch"};
  found = job_violations(job);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].pointer, "/rotor/blade/dofs/1");
  EXPECT_EQ(found[0].message, "must be one of flap, lag, torsion, got \"pitch\"");
}

TEST(JobSchema, ArrayItemPointersUseIndices) {
  json job = minimal_job();
  job["excitation"] = {{"pitch",
                        {{{"harmonic", 4}, {"amplitude_deg", 1}},
                         {{"harmonic", 13}, {"amplitude_deg", 1}},
                         {{"harmonic", 2}}}}};
  const auto found = job_violations(job);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].pointer, "/excitation/pitch/1/harmonic");
  EXPECT_EQ(found[0].message, "must be <= 12, got 13 (allowed range [1, 12])");
  EXPECT_EQ(found[1].pointer, "/excitation/pitch/2/amplitude_deg");
  EXPECT_EQ(found[1].message, "required property 'amplitude_deg' is missing");
}

TEST(JobSchema, DeepestErrorComesFirstAndOthersAreListed) {
  json job = minimal_job();
  job.erase("analysis");                             // depth 1
  job["rotor"]["blade"]["damping"] = {{"flap", 2}};  // depth 4
  job["rotor"]["solidity"] = -1;                     // depth 2
  const auto found = job_violations(job);
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0].pointer, "/rotor/blade/damping/flap");
  EXPECT_EQ(found[1].pointer, "/rotor/solidity");
  EXPECT_EQ(found[2].pointer, "/analysis");

  const SpecError e = expect_spec_error(job);
  EXPECT_EQ(e.pointer(), "/rotor/blade/damping/flap");
  const std::string what = e.what();
  EXPECT_NE(what.find("\n  also /rotor/solidity: must be > 0, got -1"), std::string::npos) << what;
  EXPECT_NE(what.find("\n  also /analysis: required property 'analysis' is missing"),
            std::string::npos)
      << what;
}

TEST(JobSchema, PointerTokensAreEscaped) {
  json job = minimal_job();
  job["rotor"]["a/b~c"] = 1;
  const auto found = job_violations(job);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].pointer, "/rotor/a~1b~0c");
}

TEST(JobSchema, ElasticBlocksHaveFixedFields) {
  json job = minimal_job();
  job["rotor"]["blade"]["model"] = "elastic";
  job["rotor"]["blade"]["stiffness"] = {
      {"r", {0.0, 0.5, 1.0}}, {"EI_flap", {0.02, 0.01, 0.005}}, {"GJ", 0.006}};
  job["rotor"]["blade"]["inertia"] = {{"mass", 1.0}, {"km2", 0.025}};
  EXPECT_TRUE(job_violations(job).empty());
  job["rotor"]["blade"]["inertia"] = {{"whatever", "goes"}};
  const auto found = job_violations(job);
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(found[0].pointer, "/rotor/blade/inertia/whatever");
}

// ---------------------------------------------------------------------------------------------
// Schema documents themselves

TEST(Schemas, EmbeddedSchemasAreDraft07WithIds) {
  for (const SchemaKind kind : {SchemaKind::kJob, SchemaKind::kResult}) {
    const json schema = json::parse(rotorsweep::jobs::schema_text(kind));
    EXPECT_EQ(schema.at("$schema"), "http://json-schema.org/draft-07/schema#");
    EXPECT_EQ(schema.at("title"),
              kind == SchemaKind::kJob ? "rotorsweep.job/1" : "rotorsweep.result/1");
  }
}

/// Every object schema closes its properties (except the deliberately open ones named in
/// `open`) and every declared property has a description.
void check_documented_and_closed(const json& node, const std::string& where,
                                 const std::vector<std::string>& open) {
  if (!node.is_object()) {
    return;
  }
  const bool is_open = std::find(open.begin(), open.end(), where) != open.end();
  if (node.contains("properties")) {
    if (!is_open) {
      EXPECT_TRUE(node.contains("additionalProperties")) << where << " does not close its object";
      if (node.contains("additionalProperties")) {
        EXPECT_EQ(node.at("additionalProperties"), false) << where;
      }
    }
    for (const auto& [name, sub] : node.at("properties").items()) {
      if (!sub.contains("$ref")) {
        EXPECT_TRUE(sub.contains("description")) << where << "/" << name << " has no description";
      }
    }
  } else if (node.contains("type") && node.at("type") == "object" && !is_open) {
    ADD_FAILURE() << where << " is an object schema without properties but not listed as open";
  }
  for (const auto& [key, sub] : node.items()) {
    if (key == "properties" || key == "definitions") {
      for (const auto& [name, s] : sub.items()) {
        check_documented_and_closed(s, where + "/" + name, open);
      }
    } else if (key == "items" || key == "then" || key == "else" ||
               key == "additionalProperties") {  // "if" and "not" only test, never close
      check_documented_and_closed(sub, where + "/" + key, open);
    }
  }
}

TEST(Schemas, EveryObjectIsClosedAndEveryPropertyDescribed) {
  check_documented_and_closed(json::parse(rotorsweep::jobs::schema_text(SchemaKind::kJob)), "", {});
  check_documented_and_closed(json::parse(rotorsweep::jobs::schema_text(SchemaKind::kResult)), "",
                              {"/response/harmonics", "/response/hub_loads", "/response/root_loads",
                               "/damping/modes/items/participation", "/modes/items", "/spec"});
}

TEST(Schemas, JobDefaultsAreValidValues) {
  // A job with every default written out explicitly must itself be valid.
  const json schema = json::parse(rotorsweep::jobs::schema_text(SchemaKind::kJob));
  json job = minimal_job();
  const json& defs = schema.at("definitions");
  const auto fill = [&](json& target, const json& object_schema) {
    for (const auto& [name, sub] : object_schema.at("properties").items()) {
      if (sub.contains("default")) {
        target[name] = sub.at("default");
      }
    }
  };
  fill(job["rotor"], defs.at("rotor"));
  fill(job["rotor"]["blade"], defs.at("blade"));
  fill(job["rotor"]["blade"]["damping"], defs.at("blade").at("properties").at("damping"));
  fill(job["rotor"]["airfoil"], defs.at("airfoil"));
  for (const char* block : {"aero", "inflow", "condition", "trim", "numerics"}) {
    fill(job[block], defs.at(block));
  }
  fill(job["trim"]["controls_deg"], defs.at("trim").at("properties").at("controls_deg"));
  fill(job["trim"]["targets"], defs.at("trim").at("properties").at("targets"));
  const auto found = job_violations(job);
  for (const auto& v : found) {
    ADD_FAILURE() << v.pointer << ": " << v.message;
  }
  EXPECT_EQ(job["inflow"]["model"], "uniform");
  EXPECT_EQ(job["rotor"]["blade"]["dofs"], json({"flap", "lag", "torsion"}));
  EXPECT_DOUBLE_EQ(job["rotor"]["airfoil"]["lift_slope"].get<double>(), 6.283185307179586);
  EXPECT_DOUBLE_EQ(job["trim"]["tolerance"].get<double>(), 1e-8);
  EXPECT_EQ(job["numerics"]["output_points"], 72);
}

/// The "default" of every property of the job schema, by JSON pointer (following $ref; an
/// object property with its own properties is walked into, not taken as a leaf).
void schema_defaults(const json& root, const json& node, const std::string& where,
                     std::map<std::string, json>& out) {
  const json* n = &node;
  if (n->contains("$ref")) {
    n = &root.at(json::json_pointer(n->at("$ref").get<std::string>().substr(1)));
  }
  if (n->contains("properties")) {
    for (const auto& [name, sub] : n->at("properties").items()) {
      schema_defaults(root, sub, where + "/" + name, out);
    }
  } else if (n->contains("default")) {
    out[where] = n->at("default");
  }
}

/// Every leaf (non-object value) of a JSON object, by JSON pointer.
void leaves(const json& node, const std::string& where, std::map<std::string, json>& out) {
  if (node.is_object()) {
    for (const auto& [name, sub] : node.items()) {
      leaves(sub, where + "/" + name, out);
    }
  } else {
    out[where] = node;
  }
}

TEST(Schemas, DefaultsAgreeWithTheEngine) {
  // The schema documents the defaults; engine/jobs/JobDefaults.cpp applies them. They must be
  // the same set with the same values.
  const json schema = json::parse(rotorsweep::jobs::schema_text(SchemaKind::kJob));
  std::map<std::string, json> documented;
  schema_defaults(schema, schema, "", documented);
  std::map<std::string, json> applied;
  leaves(rotorsweep::jobs::job_defaults(), "", applied);
  for (const auto& [pointer, value] : applied) {
    const auto it = documented.find(pointer);
    if (it == documented.end()) {
      ADD_FAILURE() << "engine default " << pointer << " = " << value.dump()
                    << " is not documented in job.schema.json";
    } else {
      EXPECT_EQ(it->second, value)
          << pointer << ": schema says " << it->second.dump() << ", engine uses " << value.dump();
    }
  }
  for (const auto& [pointer, value] : documented) {
    EXPECT_TRUE(applied.count(pointer))
        << "job.schema.json documents default " << pointer << " = " << value.dump()
        << " but engine/jobs/JobDefaults.cpp does not apply it";
  }
}

// ---------------------------------------------------------------------------------------------
// Results

json minimal_ok_result() {
  return json::parse(R"({
    "schema": "rotorsweep.result/1", "status": "ok", "analysis": "trim",
    "engine": {"version": "0.1.0", "model_version": "rs-model-1"}
  })");
}

TEST(ResultSchema, MinimalOkResultIsValid) {
  EXPECT_NO_THROW(validate_against_schema(minimal_ok_result(), SchemaKind::kResult));
}

TEST(ResultSchema, FailedResultWithErrorIsValid) {
  json result = minimal_ok_result();
  result["status"] = "failed";
  result["error"] = "trim did not converge in 30 iterations";
  result["summary"] = {
      {"termination", "max_iterations"}, {"message", "residual 1e-3"}, {"iterations", 30},
      {"rhs_evaluations", 12000},        {"residual_norm", nullptr},   {"wall_s", 0.25}};
  EXPECT_NO_THROW(validate_against_schema(result, SchemaKind::kResult));
}

TEST(ResultSchema, FailedResultWithoutErrorIsRejected) {
  json result = minimal_ok_result();
  result["status"] = "failed";
  const SpecError e = expect_spec_error(result, SchemaKind::kResult);
  EXPECT_EQ(e.pointer(), "/error");
  EXPECT_EQ(first_line(e.what()),
            "/error: required property 'error' is missing (required when status is failed)");
}

TEST(ResultSchema, OkResultWithErrorIsRejected) {
  json result = minimal_ok_result();
  result["error"] = "should not be here";
  const SpecError e = expect_spec_error(result, SchemaKind::kResult);
  EXPECT_EQ(e.pointer(), "/error");
  EXPECT_EQ(first_line(e.what()), "/error: error is allowed only when status is failed");
}

TEST(ResultSchema, FullResultIsValid) {
  json result = minimal_ok_result();
  result["analysis"] = "damping";
  result["spec_key"] = std::string(64, 'a');
  result["summary"] = {{"termination", "ok"},    {"message", ""},          {"iterations", 5},
                       {"rhs_evaluations", 999}, {"residual_norm", 1e-12}, {"wall_s", 0.1}};
  result["trim"] = json::parse(R"({
    "converged": true, "controls_deg": {"theta0": 8, "theta1c": 1, "theta1s": -2},
    "shaft_deg": {"alpha_s": -3, "phi_s": 0}, "CT": 0.005, "CT_sigma": 0.07, "CP": 0.0004,
    "CH": 0.0001, "CY": 0, "flapping_deg": {"beta0": 3, "beta1c": 0, "beta1s": 0},
    "lag_deg": {"zeta0": -1, "zeta1c": 0.1, "zeta1s": 0.2}, "lambda_mean": 0.05,
    "residual": 1e-10})");
  result["response"] = json::parse(R"({
    "psi_deg": [0, 90, 180, 270], "tip": {"flap": [1, 2, 3, 4], "lag": [0, 0, 0, 0]},
    "harmonics": {"flap": {"cos": [1], "sin": [0]}},
    "hub_loads": {"Fz": {"steady": 0.005, "4c": 1e-5}}, "root_loads": {"My": [1, 2]}})");
  result["damping"] = json::parse(R"({
    "method": "floquet", "determinant": 0.01,
    "modes": [{"label": "lag1", "sigma": -0.01, "frequency_per_rev": 0.7,
               "damping_ratio": 0.014, "multiplier_re": 0.9, "multiplier_im": 0.1,
               "participation": {"flap": 0.1, "lag": 0.9}},
              {"label": "rigid", "sigma": 0, "frequency_per_rev": 0, "damping_ratio": null}]})");
  result["modes"] = json::parse(R"([{"label": "flap1", "frequency_per_rev": 1.125,
                                     "shape": [0, 0.5, 1]}])");
  result["spec"] = minimal_job();
  result["warnings"] = {"lambda ignored: inflow model is uniform"};
  SchemaValidator validator(SchemaKind::kResult);
  for (const auto& v : validator.violations(result)) {
    ADD_FAILURE() << v.pointer << ": " << v.message;
  }
}

TEST(ResultSchema, ResultErrorsArePointerQualified) {
  SchemaValidator validator(SchemaKind::kResult);
  json result = minimal_ok_result();
  result["damping"] = {{"method", "prony"}, {"modes", json::array({{{"label", "flap1"}}})}};
  result["engine"]["git"] = "abc";
  const auto found = validator.violations(result);
  ASSERT_EQ(found.size(), 4u);
  // The two deepest (order among equals is valijson's) first.
  const std::set<std::string> deepest{found[0].pointer, found[1].pointer};
  EXPECT_EQ(deepest, (std::set<std::string>{"/damping/modes/0/sigma",
                                            "/damping/modes/0/frequency_per_rev"}));
  EXPECT_EQ(found[2].pointer, "/damping/method");
  EXPECT_EQ(found[2].message, "must be one of floquet, eigen, transient, got \"prony\"");
  EXPECT_EQ(found[3].pointer, "/engine/git");
}

TEST(ResultSchema, MissingEngineIsRejected) {
  json result = minimal_ok_result();
  result.erase("engine");
  EXPECT_EQ(expect_spec_error(result, SchemaKind::kResult).pointer(), "/engine");
}

// ---------------------------------------------------------------------------------------------
// Concurrency: validators are immutable and may be shared.

TEST(SchemaValidatorObject, SharedAcrossThreads) {
  const SchemaValidator validator(SchemaKind::kJob);
  json bad = minimal_job();
  bad["rotor"]["blades"] = 0;
  std::vector<std::thread> threads;
  std::vector<int> failures(4, 0);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 50; ++i) {
        if (!validator.violations(minimal_job()).empty()) {
          ++failures[t];
        }
        const auto found = validator.violations(bad);
        if (found.size() != 1 || found[0].pointer != "/rotor/blades") {
          ++failures[t];
        }
        try {
          validate_against_schema(bad, SchemaKind::kJob);
          ++failures[t];
        } catch (const SpecError& e) {
          if (e.pointer() != "/rotor/blades") {
            ++failures[t];
          }
        }
      }
    });
  }
  for (auto& th : threads) {
    th.join();
  }
  for (int t = 0; t < 4; ++t) {
    EXPECT_EQ(failures[t], 0) << "thread " << t;
  }
}

TEST(SchemaValidatorObject, MovedValidatorStillWorks) {
  SchemaValidator a(SchemaKind::kResult);
  SchemaValidator b(std::move(a));
  EXPECT_EQ(b.kind(), SchemaKind::kResult);
  EXPECT_TRUE(b.violations(minimal_ok_result()).empty());
}

}  // namespace
