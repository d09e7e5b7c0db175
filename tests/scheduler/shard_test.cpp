/// \file shard_test.cpp
/// Shards: `K/N` parsing, and that the N parts of a plan are disjoint, cover it, and keep
/// every job of a grown study in the part it had (so a shard's own store caches it).

#include "scheduler/Shard.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <set>

#include "TestKinds.hpp"
#include "scheduler/JobKey.hpp"
#include "scheduler/Sweep.hpp"

namespace rotorsweep::sched {
namespace {

using testing::Counters;
using testing::echo_registry;
using testing::echo_study;
using testing::quiet;
using testing::TempDir;

/// Keys stored ok in a store.
std::set<std::string> stored_keys(const std::string& db) {
  Database d(db, Database::Mode::read_only);
  Statement st = d.prepare("SELECT job_key FROM jobs WHERE status = 'ok'");
  std::set<std::string> out;
  while (st.step()) out.insert(st.column_text(0));
  return out;
}

std::string values(int n) {
  std::string out;
  for (int i = 0; i < n; ++i) {  // no temporary: GCC 12 warns a false -Wrestrict on one
    if (i) out += ',';
    out += std::to_string(i);
  }
  return out;
}

SweepOptions shard_options(const Shard& shard) {
  SweepOptions o = quiet();
  o.job_filter = [shard](const std::string& key) { return in_shard(key, shard); };
  return o;
}

TEST(Shard, ParsesKOfNAndNamesWhatIsWrong) {
  const Shard s = parse_shard("2/5");
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 5u);
  EXPECT_EQ(to_string(s), "2/5");
  EXPECT_EQ(parse_shard("0/1").count, 1u);
  const auto message = [](const char* text) {
    try {
      parse_shard(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("5/5").find("K must be 0 to N-1 (4)"), std::string::npos);
  EXPECT_NE(message("1/0").find("N must be 1 to"), std::string::npos);
  EXPECT_NE(message("3").find("write K/N"), std::string::npos);
  EXPECT_NE(message("a/4").find("K is not a non-negative integer"), std::string::npos);
  EXPECT_NE(message("1/4x").find("N is not"), std::string::npos);
  EXPECT_NE(message("-1/4").find("K is not"), std::string::npos);
  EXPECT_THROW(shard_of("xyz", 4), std::invalid_argument);
}

TEST(Shard, PartOfAKeyIsTheRangeOfItsLeadingDigits) {
  // Part floor(v * N / 2^32) of the leading 32 bits v (exact values, Shard.hpp), whatever
  // follows the first 16 digits: the parts are contiguous key ranges in key order.
  EXPECT_EQ(shard_of("0000000000000007" + std::string(48, 'f'), 4), 0u);
  EXPECT_EQ(shard_of("3fffffffffffffff", 4), 0u);  // 2^30 - 1: just below a quarter
  EXPECT_EQ(shard_of("4000000000000000", 4), 1u);  // 2^30: a quarter
  EXPECT_EQ(shard_of("bfffffff00000000", 4), 2u);
  EXPECT_EQ(shard_of("c000000000000000", 4), 3u);
  EXPECT_EQ(shard_of("ffffffffffffffff", 10), 9u);
  EXPECT_EQ(shard_of("ffffffffffffffff", 1000000), 999999u);
  EXPECT_EQ(shard_of("80000000ffffffff", 7), 3u);  // floor(2^31 * 7 / 2^32) = 3
  for (std::uint32_t n : {1u, 3u, 64u, 1000u}) {   // monotone in the key
    std::uint32_t last = 0;
    for (std::uint64_t v = 0; v < (std::uint64_t{1} << 32); v += 0x1000001) {
      char hex[17];
      std::snprintf(hex, sizeof hex, "%08llx00000000", static_cast<unsigned long long>(v));
      const std::uint32_t part = shard_of(hex, n);
      EXPECT_GE(part, last);
      EXPECT_LT(part, n);
      last = part;
    }
  }
}

TEST(Shard, PartsAreDisjointAndTheirUnionIsThePlan) {
  TempDir dir;
  auto counters = std::make_shared<Counters>();
  const auto kinds = echo_registry(counters);
  const Study study = echo_study("s", R"("axes":[{"path":"/x","values":[)" + values(300) + "]}]");
  const SweepPlan whole = Sweep(kinds, quiet()).plan(study, "");
  std::set<std::string> plan_keys;
  for (const PointKey& p : whole.points) plan_keys.insert(p.key);
  ASSERT_EQ(plan_keys.size(), 300u);

  constexpr std::uint32_t kParts = 3;
  std::set<std::string> all;
  std::size_t total = 0;
  for (std::uint32_t k = 0; k < kParts; ++k) {
    const std::string db = dir.file("shard" + std::to_string(k) + ".sqlite");
    const SweepReport r = Sweep(kinds, shard_options({k, kParts})).run(study, db);
    ASSERT_EQ(r.exit_code(), 0);
    EXPECT_EQ(r.plan.points.size(), 300u) << "every point is recorded with the study";
    const std::set<std::string> keys = stored_keys(db);
    EXPECT_EQ(keys.size(), r.computed_ok);
    // 300 uniform keys over 3 parts: 100 +- 8.2 (binomial); 5 sigma either way.
    EXPECT_GT(keys.size(), 59u);
    EXPECT_LT(keys.size(), 141u);
    for (const std::string& key : keys) EXPECT_EQ(shard_of(key, kParts), k);
    total += keys.size();
    all.insert(keys.begin(), keys.end());
  }
  EXPECT_EQ(total, all.size()) << "a job ran in two parts";
  EXPECT_EQ(all, plan_keys) << "the parts do not cover the plan";
  EXPECT_EQ(counters->runs, 300);
}

TEST(Shard, GrownStudyKeepsOldJobsInTheirShard) {
  TempDir dir;
  auto counters = std::make_shared<Counters>();
  const auto kinds = echo_registry(counters);
  const Study small = echo_study("s", R"("axes":[{"path":"/x","values":[)" + values(40) + "]}]");
  const Study grown = echo_study("s", R"("axes":[{"path":"/x","values":[)" + values(70) + "]}]");
  const SweepPlan grown_plan = Sweep(kinds, quiet()).plan(grown, "");
  const SweepPlan small_plan = Sweep(kinds, quiet()).plan(small, "");
  std::set<std::string> old_keys;
  for (const PointKey& p : small_plan.points) old_keys.insert(p.key);

  constexpr std::uint32_t kParts = 4;
  int ran_before = 0;
  for (std::uint32_t k = 0; k < kParts; ++k) {
    const std::string db = dir.file("shard" + std::to_string(k) + ".sqlite");
    const SweepReport first = Sweep(kinds, shard_options({k, kParts})).run(small, db);
    ASSERT_EQ(first.exit_code(), 0);
    ran_before = counters->runs;
    // The grown study's shard k on shard k's store: every old job of this part is cached
    // there, only the new keys of this part run.
    std::uint64_t new_here = 0;
    for (const PointKey& p : grown_plan.points) {
      if (shard_of(p.key, kParts) == k && old_keys.count(p.key) == 0) ++new_here;
    }
    const SweepReport second = Sweep(kinds, shard_options({k, kParts})).run(grown, db);
    ASSERT_EQ(second.exit_code(), 0);
    EXPECT_EQ(second.plan.cached_ok, first.computed_ok) << "shard " << k;
    EXPECT_EQ(second.plan.new_jobs, new_here) << "shard " << k;
    EXPECT_EQ(second.computed_ok, new_here) << "shard " << k;
    EXPECT_EQ(counters->runs - ran_before, static_cast<int>(new_here));
  }
  EXPECT_EQ(counters->runs, 70) << "every job of the grown study ran once over all parts";
}

}  // namespace
}  // namespace rotorsweep::sched
