/// \file canonical_json_test.cpp
/// Canonical JSON and job keys: key order and number spelling do not change a key; a changed
/// value or model version does.

#include <gtest/gtest.h>

#include "scheduler/CanonicalJson.hpp"
#include "scheduler/JobKey.hpp"

namespace rotorsweep::sched {
namespace {

using nlohmann::json;

TEST(CanonicalJson, SortsKeysAndDropsWhitespace) {
  const json a = json::parse(R"({ "b": 1, "a": {"z": [1, 2], "y": "s"} })");
  EXPECT_EQ(canonical_json(a), R"({"a":{"y":"s","z":[1,2]},"b":1})");
}

TEST(CanonicalJson, NumbersByValueNotSpelling) {
  for (const char* spelling : {"1", "1.0", "1e0", "1.000", "10e-1", "0.1e1"}) {
    EXPECT_EQ(canonical_json(json::parse(spelling)), "1") << spelling;
  }
  EXPECT_EQ(canonical_json(json::parse("-0.0")), "0");
  EXPECT_EQ(canonical_json(json::parse("0.1")), "0.1");
  EXPECT_EQ(canonical_json(json::parse("0.30000000000000004")), "0.30000000000000004");
  EXPECT_EQ(canonical_json(json::parse("1.5e300")), "1.5e+300");
  EXPECT_EQ(canonical_json(json::parse("-2.5")), "-2.5");
  EXPECT_EQ(canonical_json(json::parse("1152921504606846976")),
            canonical_json(json::parse("1152921504606846976.0")));
  EXPECT_EQ(canonical_json(json::parse("18446744073709551615")), "18446744073709551615");
}

TEST(CanonicalJson, ShortestRoundTrip) {
  for (double v : {0.1, 1.0 / 3.0, 2.0 / 3.0, 6.283185307179586, 1e-7, 123456.789e10, 5e-324}) {
    const std::string text = canonical_json(json(v));
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
  }
}

TEST(CanonicalJson, StringsAndLiterals) {
  EXPECT_EQ(canonical_json(json::parse(R"(["a\"b", "\u00e9", true, null, false])")),
            "[\"a\\\"b\",\"\xC3\xA9\",true,null,false]");
}

TEST(CanonicalJson, RejectsNonFinite) {
  EXPECT_THROW(canonical_json(json(std::numeric_limits<double>::infinity())),
               std::invalid_argument);
  EXPECT_THROW(canonical_json(json(std::nan(""))), std::invalid_argument);
}

TEST(JobKey, KeyOrderAndNumberSpellingDoNotChangeTheKey) {
  const json a = json::parse(R"({"schema":"k","x":{"mu":0.3,"n":4},"flag":true})");
  const json b = json::parse(R"({"flag":true,"x":{"n":4.0,"mu":3e-1},"schema":"k"})");
  EXPECT_EQ(job_key(a, "m1"), job_key(b, "m1"));
  EXPECT_EQ(job_key(a, "m1").size(), 64u);
}

TEST(JobKey, ChangedValueOrModelVersionChangesTheKey) {
  const json a = json::parse(R"({"schema":"k","x":{"mu":0.3}})");
  const json b = json::parse(R"({"schema":"k","x":{"mu":0.30000000000000004}})");
  const json c = json::parse(R"({"schema":"k","x":{"mu":"0.3"}})");
  EXPECT_NE(job_key(a, "m1"), job_key(b, "m1"));
  EXPECT_NE(job_key(a, "m1"), job_key(c, "m1"));
  EXPECT_NE(job_key(a, "m1"), job_key(a, "m2"));
}

TEST(JobKey, IsTheSha256OfCanonicalTextAndModelVersion) {
  // Documented formula, so that anyone can recompute a key from the stored spec.
  const json a = json::parse(R"({"b":1,"a":2})");
  EXPECT_EQ(job_key(a, "v"), job_key_of_canonical(R"({"a":2,"b":1})", "v"));
}

}  // namespace
}  // namespace rotorsweep::sched
