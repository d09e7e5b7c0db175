/// \file validate_suite_cli_test.cpp
/// `rotorsweep validate-suite` (issue 14): a deliberately wrong reference value in a
/// test-only validation study is reported as a failure with its error (report and JSON
/// summary, exit 1); a reference marked as a known limitation is reported but not counted;
/// the repository's own suite (what `make validate` runs) writes the report and passes.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "study_subprocess.hpp"

namespace rotorsweep::study_test {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ValidateSuiteCli, WrongReferenceIsReportedAsAFailureWithItsError) {
  Workdir w;
  std::filesystem::create_directories(w.path("suite/ref"));
  // value = x^2 exactly (the test-only job kind); the reference is wrong at x = 3 by +0.5.
  w.write("suite/ref/sq.csv", "x,value\n1,1\n2,4\n3,9.5\n");
  w.write("suite/ref/limit.csv", "x,value\n2,4.25\n");
  w.write("suite/sq.json", R"({"schema":"rotorsweep.study/1","name":"sq",
    "base":{"schema":"rotorsweep.testjob/1"},
    "axes":[{"path":"/x","values":[1,2,3]}],"outputs":{"value":"/value"},
    "figures":[{"name":"sq","area":"Squares","title":"x squared","x":"x","y":"value",
      "reference":[
        {"file":"ref/sq.csv","label":"x^2, one value wrong","source":"test-only","trust":"A",
         "tolerance":{"abs":1e-12}},
        {"file":"ref/limit.csv","label":"documented miss","source":"test-only","trust":"C",
         "tolerance":{"rel":0.01},"known_limitation":"the test says so"}]}]})");
  const std::string out = w.path("report");
  const auto r = w.run({"validate-suite", w.path("suite"), "-o", out});
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "2 of 4 checks pass, 1 fail, 0 missing, 1 known limitations"))
      << r.out;
  EXPECT_TRUE(contains(r.out,
                       "FAIL: sq: x squared: value at x=3: reference 9.5, computed 9, "
                       "error -0.5, tolerance 1e-12"))
      << r.out;
  const std::string md = Child::slurp(out + "/report.md");
  EXPECT_TRUE(contains(md, "## Squares")) << md;
  EXPECT_TRUE(contains(md,
                       "| x squared: value at x=3 | 9.5 | 9 | -0.5 | 1e-12 | **FAIL** | "
                       "test-only | A |"))
      << md;
  EXPECT_TRUE(contains(md, "| x squared: value at x=2 | 4 | 4 | 0 | 1e-12 | pass |")) << md;
  EXPECT_TRUE(contains(md, "known limitation")) << md;
  EXPECT_TRUE(contains(md, "figures/sq/sq.dat")) << md;
  const nlohmann::json summary = nlohmann::json::parse(Child::slurp(out + "/summary.json"));
  EXPECT_EQ(summary.at("checks"), 4);
  EXPECT_EQ(summary.at("pass"), 2);
  EXPECT_EQ(summary.at("fail"), 1);
  EXPECT_EQ(summary.at("known_limitation"), 1);
  const nlohmann::json& checks = summary.at("studies").at(0).at("checks");
  ASSERT_EQ(checks.size(), 4u);
  EXPECT_EQ(checks[2].at("outcome"), "FAIL");
  EXPECT_DOUBLE_EQ(checks[2].at("error").get<double>(), -0.5);
  EXPECT_DOUBLE_EQ(checks[2].at("reference_value").get<double>(), 9.5);
  EXPECT_EQ(checks[3].at("outcome"), "known limitation");
}

TEST(ValidateSuiteCli, RepositorySuiteWritesTheReportAndPasses) {
  Workdir w;
  const std::string out = w.path("validation");
  const auto r =
      w.run({"validate-suite", std::string(ROTORSWEEP_SOURCE_DIR) + "/studies/validation", "-o",
             out, "-j", "2"});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  const std::string md = Child::slurp(out + "/report.md");
  EXPECT_TRUE(contains(md, "# rotorsweep validation report"));
  for (const char* area : {"## Flap dynamics", "## Inflow", "## Flap-lag stability in hover"}) {
    EXPECT_TRUE(contains(md, area)) << area;
  }
  EXPECT_FALSE(contains(md, "**FAIL**")) << md;
  const nlohmann::json summary = nlohmann::json::parse(Child::slurp(out + "/summary.json"));
  EXPECT_GT(summary.at("checks").get<int>(), 100);
  EXPECT_EQ(summary.at("pass"), summary.at("checks"));
}

}  // namespace
}  // namespace rotorsweep::study_test
