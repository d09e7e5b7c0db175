/// \file study_checks_test.cpp
/// Studies that cannot silently go wrong: selectors are checked against the kind's result
/// schema before anything runs; a kind whose normalize() validates is validated once per
/// point; a reused study name with another definition keeps the earlier one with the paths
/// that changed; the stored result carries its key; the ETA weighs by the cost of finished
/// jobs.

#include <gtest/gtest.h>

#include "TestKinds.hpp"
#include "scheduler/CostEta.hpp"
#include "scheduler/JobKey.hpp"
#include "scheduler/Sweep.hpp"

namespace rotorsweep::sched {
namespace {

using testing::Counters;
using testing::echo_kind;
using testing::echo_registry;
using testing::echo_study;
using testing::query_int;
using testing::query_text;
using testing::quiet;
using testing::TempDir;

/// echo_kind with a result schema for what it returns.
JobKindRegistry schema_registry(std::shared_ptr<Counters> counters) {
  JobKind k = echo_kind(std::move(counters));
  k.result_schema = nlohmann::json::parse(R"({"type": "object", "additionalProperties": false,
    "properties": {"schema": {"type": "string"}, "status": {"type": "string"},
      "error": {"type": "string"}, "summary": {"type": "object"}, "spec_key": {"type": "string"},
      "threads": {"type": "boolean"},
      "value": {"type": "number", "description": "x times scale, degrees."},
      "modes": {"type": "array", "items": {"type": "object", "additionalProperties": false,
        "properties": {"label": {"type": "string"}, "sigma": {"type": "number"}}}}}})");
  JobKindRegistry r;
  r.add(std::move(k));
  return r;
}

TEST(StudyChecks, SelectorThatNoResultCanMatchIsAnErrorNamingTheStudyPointer) {
  TempDir dir;
  auto counters = std::make_shared<Counters>();
  const auto kinds = schema_registry(counters);
  const Study bad = echo_study("s", R"("axes":[{"path":"/x","values":[1,2]}],
      "outputs":[{"name":"v","select":"/value"},{"name":"s","select":"/modes/label=a/sigmaa"}])");
  try {
    Sweep(kinds, quiet()).plan(bad, "");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("/outputs/1/select: output \"s\" (/modes/label=a/sigmaa)", 0), 0u) << what;
    EXPECT_NE(what.find("no member \"sigmaa\" (members: label, sigma)"), std::string::npos) << what;
  }
  // A run of it writes nothing and runs nothing.
  EXPECT_THROW(Sweep(kinds, quiet()).run(bad, dir.file("db.sqlite")), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir.file("db.sqlite")));
  EXPECT_EQ(counters->runs, 0);
  // Selectors the schema allows pass; a kind without a result schema checks nothing.
  const Study good = echo_study("s", R"("axes":[{"path":"/x","values":[1,2]}],
      "outputs":{"v":"/value","s":"/modes/label=a/sigma"})");
  EXPECT_EQ(Sweep(kinds, quiet()).plan(good, "").points.size(), 2u);
  const auto unchecked = echo_registry(counters);
  EXPECT_EQ(Sweep(unchecked, quiet()).plan(bad, "").points.size(), 2u);
}

TEST(StudyChecks, KindWhoseNormalizeValidatesIsValidatedOncePerPoint) {
  auto validations = std::make_shared<std::atomic<int>>(0);
  auto normalizations = std::make_shared<std::atomic<int>>(0);
  const auto make = [&](bool normalize_validates) {
    JobKind k = echo_kind(std::make_shared<Counters>());
    auto validate = k.validate;
    auto normalize = k.normalize;
    k.validate = [validate, validations](const nlohmann::json& spec) {
      ++*validations;
      validate(spec);
    };
    k.normalize = [validate, normalize, normalizations](const nlohmann::json& spec) {
      ++*normalizations;
      validate(spec);  // this normalize checks what validate checks
      return normalize(spec);
    };
    k.normalize_validates = normalize_validates;
    JobKindRegistry r;
    r.add(std::move(k));
    return r;
  };
  const Study study = echo_study("s", R"("axes":[{"path":"/x","values":[1,2,3,4,5]}])");
  {
    const auto kinds = make(true);
    EXPECT_EQ(Sweep(kinds, quiet()).plan(study, "").points.size(), 5u);
    EXPECT_EQ(validations->load(), 0);
    EXPECT_EQ(normalizations->load(), 5);
    // Its errors still name the point.
    const Study bad = echo_study("b", R"("axes":[{"path":"/bad","values":[1]}])");
    try {
      Sweep(kinds, quiet()).plan(bad, "");
      FAIL() << "no error";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "point 0 (bad=1): /bad: must not be present");
    }
  }
  *validations = 0;
  *normalizations = 0;
  const auto kinds = make(false);
  EXPECT_EQ(Sweep(kinds, quiet()).plan(study, "").points.size(), 5u);
  EXPECT_EQ(validations->load(), 5);
  EXPECT_EQ(normalizations->load(), 5);
}

TEST(StudyChecks, ChangedDefinitionIsReportedAndTheEarlierOneKept) {
  TempDir dir;
  const std::string db = dir.file("db.sqlite");
  auto counters = std::make_shared<Counters>();
  const auto kinds = echo_registry(counters);
  const Study first = echo_study("s", R"("axes":[{"path":"/x","values":[1,2]}])");
  const SweepReport r1 = Sweep(kinds, quiet()).run(first, db);
  EXPECT_FALSE(r1.plan.study_stored);
  EXPECT_TRUE(r1.plan.study_changes.empty());
  EXPECT_EQ(query_int(db, "SELECT count(*) FROM study_history"), 0);

  // The same name, another definition: changed paths old -> new, the old one in the history.
  const Study second =
      echo_study("s", R"("description":"more","axes":[{"path":"/x","values":[1,3]}])");
  const SweepReport r2 = Sweep(kinds, quiet()).run(second, db);
  EXPECT_TRUE(r2.plan.study_stored);
  ASSERT_EQ(r2.plan.study_changes.size(), 2u);
  std::vector<std::string> texts;
  for (const SpecDifference& d : r2.plan.study_changes) texts.push_back(difference_text(d));
  std::sort(texts.begin(), texts.end());
  EXPECT_EQ(texts[0], "/axes/0/values/1: 2 -> 3");
  EXPECT_EQ(texts[1], "/description: (absent) -> \"more\"");
  EXPECT_EQ(query_int(db, "SELECT count(*) FROM study_history"), 1);
  EXPECT_EQ(query_text(db, "SELECT definition_hash FROM study_history"), first.hash());
  EXPECT_EQ(nlohmann::json::parse(query_text(db, "SELECT definition FROM study_history")),
            first.definition());
  EXPECT_EQ(query_int(db, "SELECT num_points FROM study_history"), 2);
  EXPECT_EQ(query_int(db, "SELECT last_run_id FROM study_history"), r1.run_id);
  EXPECT_EQ(query_int(db, "SELECT replaced_by_run_id FROM study_history"), r2.run_id);
  const nlohmann::json changes =
      nlohmann::json::parse(query_text(db, "SELECT changes FROM study_history"));
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_EQ(query_text(db, "SELECT definition_hash FROM studies WHERE name = 's'"), second.hash());

  // Re-running the current definition adds nothing; going back adds the second one.
  EXPECT_TRUE(Sweep(kinds, quiet()).run(second, db).plan.study_changes.empty());
  EXPECT_EQ(query_int(db, "SELECT count(*) FROM study_history"), 1);
  EXPECT_EQ(Sweep(kinds, quiet()).run(first, db).plan.study_changes.size(), 2u);
  EXPECT_EQ(query_int(db, "SELECT count(*) FROM study_history"), 2);
  EXPECT_EQ(query_text(db, "SELECT definition_hash FROM study_history ORDER BY history_id DESC"),
            second.hash());
  EXPECT_EQ(
      query_text(db,
                 "SELECT h2.defined_at = h1.replaced_at FROM study_history h1, study_history h2 "
                 "WHERE h2.history_id = h1.history_id + 1"),
      "1");
}

TEST(StudyChecks, StoredResultCarriesItsKey) {
  TempDir dir;
  const std::string db = dir.file("db.sqlite");
  auto counters = std::make_shared<Counters>();
  const auto kinds = echo_registry(counters);
  const Study study = echo_study("s", R"("axes":[{"path":"/x","values":[1,2]}])");
  ASSERT_EQ(Sweep(kinds, quiet()).run(study, db).exit_code(), 0);
  EXPECT_EQ(query_int(db,
                      "SELECT count(*) FROM results WHERE json_extract(result, "
                      "'$.spec_key') = job_key"),
            2);
  const std::string key =
      job_key(nlohmann::json::parse(R"({"schema":"test.echo/1","x":2,"scale":1})"), "m1");
  EXPECT_EQ(query_text(db,
                       "SELECT json_extract(result, '$.spec_key') FROM results r JOIN jobs j "
                       "USING(job_id) WHERE json_extract(j.spec, '$.x') = 2"),
            key);
}

TEST(CostEta, WeighsRemainingJobsByTheCostOfFinishedOnesOfTheirClass) {
  // 10 cheap jobs (class 0) and 10 dear ones (class 1).
  CostEta eta({10, 10});
  EXPECT_FALSE(eta.eta_s(1.0).has_value());
  for (int i = 0; i < 10; ++i) eta.finished(0, 0.1);  // 1 job-second done
  // 10 dear jobs left, none finished: costed at the mean of all (0.1 s): 1 job-second; done
  // at the rate so far, 1 job-second per 0.5 s of sweep (two workers): 0.5 s.
  EXPECT_DOUBLE_EQ(*eta.eta_s(0.5), 0.5);
  eta.finished(1, 2.0);  // the first dear job costs 2 s
  // 9 dear jobs x 2 s = 18 job-seconds at 3 job-seconds per 1.5 s elapsed: 9 s. A count-rate
  // ETA would say 9 jobs / (11 jobs / 1.5 s) = 1.2 s.
  EXPECT_DOUBLE_EQ(*eta.eta_s(1.5), 9.0);
  for (int i = 0; i < 9; ++i) eta.finished(1, 2.0);
  EXPECT_DOUBLE_EQ(*eta.eta_s(10.0), 0.0);
}

}  // namespace
}  // namespace rotorsweep::sched
