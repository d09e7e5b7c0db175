/// \file schema_member_memo_test.cpp
/// SchemaValidator::validate(doc, memo), the planner's check of a stream of similar jobs,
/// against validate(doc) (consistency: the same schema, two paths). Every example job and
/// several hundred mutations of them (wrong types, out-of-range values, unknown and missing
/// members at every depth, the root's and the inflow's if/then, 4.0 where an integer
/// belongs), in an order that has each valid document's members in the memo before its
/// mutations: each outcome and each message must be the same as the full validation's.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "engine/jobs/SchemaMemberMemo.hpp"
#include "engine/jobs/SchemaValidator.hpp"

namespace rotorsweep::jobs {
namespace {

using nlohmann::json;

std::vector<json> example_jobs() {
  std::vector<json> out;
  const std::filesystem::path dir =
      std::filesystem::path(ROTORSWEEP_SOURCE_DIR) / "studies/examples";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    std::ifstream in(entry.path());
    out.push_back(json::parse(in));
  }
  EXPECT_GE(out.size(), 5u);
  return out;
}

/// The full validation's verdict: nullopt if valid, else the message.
std::optional<std::string> full(const SchemaValidator& v, const json& doc) {
  try {
    v.validate(doc);
    return std::nullopt;
  } catch (const std::exception& e) {
    return std::string(e.what());
  }
}

std::optional<std::string> memoized(const SchemaValidator& v, const json& doc,
                                    SchemaMemberMemo& memo) {
  try {
    v.validate(doc, memo);
    return std::nullopt;
  } catch (const std::exception& e) {
    return std::string(e.what());
  }
}

/// Every pointer to a member of an object in `doc`.
void member_pointers(const json& doc, const std::string& at, std::vector<std::string>& out) {
  if (!doc.is_object()) return;
  for (const auto& [name, value] : doc.items()) {
    out.push_back(at + "/" + name);
    member_pointers(value, at + "/" + name, out);
  }
}

/// Mutations of `doc`: each member replaced by values of other types and bounds, removed,
/// and an unknown member added beside it.
std::vector<json> mutations(const json& doc) {
  std::vector<std::string> pointers;
  member_pointers(doc, "", pointers);
  const std::vector<json> replacements = {json(-1),      json(1e9),  json(4.0),     json(4),
                                          json("x"),     json(true), json::array(), json::object(),
                                          json(nullptr), json(0.5)};
  std::vector<json> out;
  for (const std::string& p : pointers) {
    const json::json_pointer ptr(p);
    for (const json& r : replacements) {
      json m = doc;
      m[ptr] = r;
      out.push_back(std::move(m));
    }
    json removed = doc;
    removed[ptr.parent_pointer()].erase(ptr.back());
    out.push_back(std::move(removed));
    json extra = doc;
    if (extra[ptr.parent_pointer()].is_object()) extra[ptr.parent_pointer()]["no_such_field"] = 1;
    out.push_back(std::move(extra));
  }
  return out;
}

TEST(SchemaMemberMemo, SameVerdictsAndMessagesAsTheFullValidation) {
  const SchemaValidator& v = schema_validator(SchemaKind::kJob);
  SchemaMemberMemo memo;
  int valid = 0, invalid = 0;
  for (const json& base : example_jobs()) {
    ASSERT_EQ(full(v, base), std::nullopt) << base.dump();
    ASSERT_EQ(memoized(v, base, memo), std::nullopt);  // the base's members in the memo
    for (const json& m : mutations(base)) {
      const auto expected = full(v, m);
      EXPECT_EQ(memoized(v, m, memo), expected) << m.dump();
      expected ? ++invalid : ++valid;
      ASSERT_EQ(memoized(v, base, memo), std::nullopt);  // the base again, memo warm
    }
  }
  // Both kinds of outcome are well represented (the mutations are not all rejected).
  EXPECT_GT(valid, 100);
  EXPECT_GT(invalid, 1000);
}

TEST(SchemaMemberMemo, RandomOrderOfValidAndInvalidDocumentsAgrees) {
  const SchemaValidator& v = schema_validator(SchemaKind::kJob);
  std::vector<json> docs;
  for (const json& base : example_jobs()) {
    docs.push_back(base);
    for (json& m : mutations(base)) docs.push_back(std::move(m));
  }
  std::mt19937 rng(20261215);
  std::shuffle(docs.begin(), docs.end(), rng);
  SchemaMemberMemo memo;
  for (std::size_t i = 0; i < docs.size() && i < 3000; ++i) {
    EXPECT_EQ(memoized(v, docs[i], memo), full(v, docs[i])) << docs[i].dump();
  }
}

/// The cases the decomposition must get right by hand: the root's if/then/else (a section
/// job without its motion, a rotor without its blades otherwise) and an integer written 4.0
/// after 4 was seen valid (nlohmann's == calls them equal).
TEST(SchemaMemberMemo, ConditionalsAndIntegerTypesAreNotRemembered) {
  const SchemaValidator& v = schema_validator(SchemaKind::kJob);
  SchemaMemberMemo memo;
  json job;
  for (const json& j : example_jobs()) {
    if (j.value("analysis", "") == "damping" && j.contains("rotor") &&
        j["rotor"].contains("blades")) {
      job = j;
      break;
    }
  }
  ASSERT_FALSE(job.is_null());
  ASSERT_EQ(memoized(v, job, memo), std::nullopt);
  json section = job;
  section["analysis"] = "section";
  EXPECT_EQ(memoized(v, section, memo), full(v, section));
  EXPECT_NE(full(v, section), std::nullopt);
  json no_blades = job;
  no_blades["rotor"].erase("blades");
  EXPECT_NE(memoized(v, no_blades, memo), std::nullopt);
  json float_blades = job;
  float_blades["rotor"]["blades"] = 4.0;
  EXPECT_EQ(memoized(v, float_blades, memo), full(v, float_blades));
}

}  // namespace
}  // namespace rotorsweep::jobs
