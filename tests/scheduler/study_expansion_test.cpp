/// \file study_expansion_test.cpp
/// Study expansion: product, zip, range, exclude, analyses, $ref bases, laziness, and the
/// path-qualified errors of invalid studies.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "scheduler/Study.hpp"
#include "scheduler/StudyValidation.hpp"

namespace rotorsweep::sched {
namespace {

using nlohmann::json;

json study(const char* axes_and_more) {
  json doc = json::parse(std::string(R"({"schema":"rotorsweep.study/1","name":"t",
      "base":{"schema":"test/1","x":0,"nested":{"a":1}},)") +
                         axes_and_more + "}");
  return doc;
}

std::string error_of(const json& doc, const std::string& path = "",
                     const std::string& ref_root = "") {
  try {
    if (ref_root.empty()) {
      validate_study_json(doc, path);
    } else {
      (void)Study::from_json(doc, path, ref_root);
    }
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(StudyExpansion, ProductLastAxisFastest) {
  const Study s = Study::from_json(
      study(R"("axes":[{"path":"/x","values":[1,2,3]},{"path":"/nested/b","values":["p","q"]}])"),
      "");
  ASSERT_EQ(s.product_size(), 6u);
  EXPECT_EQ(s.axis_values(0), json::parse(R"({"x":1,"b":"p"})"));
  EXPECT_EQ(s.axis_values(1), json::parse(R"({"x":1,"b":"q"})"));
  EXPECT_EQ(s.axis_values(5), json::parse(R"({"x":3,"b":"q"})"));
  const json spec = s.spec(3);
  EXPECT_EQ(spec["x"], 2);
  EXPECT_EQ(spec["nested"]["b"], "q");
  EXPECT_EQ(spec["nested"]["a"], 1);  // base members kept
  EXPECT_EQ(s.describe(3), "x=2, b=\"q\"");
}

TEST(StudyExpansion, ZipGroupsVaryTogether) {
  const Study s = Study::from_json(study(R"("axes":[
      {"path":"/x","values":[1,2,3]},
      {"path":"/y","values":[true,false]},
      {"path":"/z","values":[10,20,30]}],
      "zip":[["x","z"]])"),
                                   "");
  ASSERT_EQ(s.product_size(), 6u);  // (x,z) zipped: 3, times y: 2
  for (std::uint64_t i = 0; i < s.product_size(); ++i) {
    const json v = s.axis_values(i);
    EXPECT_EQ(v["z"].get<int>(), 10 * v["x"].get<int>()) << i;
  }
  // The group (x, z) comes first (its first axis is axes[0]); y varies fastest.
  EXPECT_EQ(s.axis_values(1), json::parse(R"({"x":1,"z":10,"y":false})"));
  EXPECT_EQ(s.axis_values(2), json::parse(R"({"x":2,"z":20,"y":true})"));
}

TEST(StudyExpansion, RangeByNumAndByStep) {
  const Study s = Study::from_json(study(R"("axes":[
      {"path":"/x","range":{"start":0,"stop":0.4,"num":5}},
      {"path":"/y","range":{"start":0,"stop":0.3,"step":0.1}}])"),
                                   "");
  EXPECT_EQ(s.axes()[0].values, json::parse("[0.0,0.1,0.2,0.3,0.4]"));
  // 0.1 * 3 would be 0.30000000000000004: range values are rounded to 12 digits.
  EXPECT_EQ(s.axes()[1].values, json::parse("[0.0,0.1,0.2,0.3]"));
  const Study one =
      Study::from_json(study(R"("axes":[{"path":"/x","range":{"start":2,"stop":5,"num":1}}])"), "");
  EXPECT_EQ(one.axes()[0].values, json::parse("[2.0]"));
}

TEST(StudyExpansion, ExcludeFilters) {
  const Study s = Study::from_json(study(R"("axes":[
      {"path":"/x","values":[0,0.1,0.2,0.3]},
      {"path":"/nested/flag","label":"flag","values":[false,true]}],
      "exclude":[{"flag":true,"x":{"gt":0.15}}, {"x":0}])"),
                                   "");
  std::vector<std::uint64_t> kept;
  for (std::uint64_t i = 0; i < s.product_size(); ++i) {
    if (!s.excluded(i)) kept.push_back(i);
  }
  // x=0 excluded both ways; (x>0.15, flag) excluded: kept (0.1,F) (0.1,T) (0.2,F) (0.3,F).
  EXPECT_EQ(kept, (std::vector<std::uint64_t>{2, 3, 4, 6}));
  const Study in = Study::from_json(study(R"("axes":[{"path":"/x","values":[1,2,3,4]}],
      "exclude":[{"/x":{"in":[2.0,4]}}])"),
                                    "");
  EXPECT_FALSE(in.excluded(0));
  EXPECT_TRUE(in.excluded(1));  // 2 == 2.0: numbers by value
  EXPECT_TRUE(in.excluded(3));
}

TEST(StudyExpansion, AnalysesAreAnImplicitFirstAxis) {
  const Study s = Study::from_json(
      study(R"("analyses":["trim","damping"],"axes":[{"path":"/x","values":[1,2]}])"), "");
  ASSERT_EQ(s.product_size(), 4u);
  EXPECT_EQ(s.axes()[0].label, "analysis");
  EXPECT_EQ(s.spec(2)["analysis"], "damping");
  EXPECT_EQ(s.spec(2)["x"], 1);
}

TEST(StudyExpansion, NoAxesIsOnePoint) {
  const Study s = Study::from_json(study(R"("axes":[])"), "");
  EXPECT_EQ(s.product_size(), 1u);
  EXPECT_EQ(s.spec(0), s.base());
}

TEST(StudyExpansion, MillionPointProductIsLazy) {
  std::string axes = R"("axes":[)";
  for (int a = 0; a < 6; ++a) {
    axes += std::string(a ? "," : "") + R"({"path":"/p)" + std::to_string(a) +
            R"(","range":{"start":0,"stop":9,"num":10}})";
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Study s = Study::from_json(study((axes + "]").c_str()), "");
  ASSERT_EQ(s.product_size(), 1'000'000u);
  const json last = s.spec(999'999);
  for (const char* name : {"p0", "p1", "p2", "p3", "p4", "p5"}) EXPECT_EQ(last[name], 9.0);
  EXPECT_EQ(s.spec(123'456)["p0"], 1.0);
  EXPECT_EQ(s.spec(123'456)["p5"], 6.0);
  // Not a timing test of the engine: a materializing implementation would take far longer.
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
}

TEST(StudyExpansion, BaseByRefRelativeToTheStudyFile) {
  const auto dir = std::filesystem::temp_directory_path() / "rs_study_ref_test";
  std::filesystem::create_directories(dir / "rotors");
  std::ofstream(dir / "rotors" / "base.json")
      << R"({"schema":"test/1","x":5,"keep":{"a":1,"b":2}})";
  const json doc = json::parse(R"({"schema":"rotorsweep.study/1","name":"r",
      "base":{"$ref":"rotors/base.json","keep":{"b":3}},"axes":[{"path":"/x","values":[1]}]})");
  const Study s = Study::from_json(doc, (dir / "study.json").string(), dir.string());
  EXPECT_EQ(s.base()["keep"], json::parse(R"({"a":1,"b":3})"));  // merge patch over the file
  EXPECT_EQ(s.definition()["base_ref"], "rotors/base.json");
  EXPECT_EQ(s.definition()["base"]["x"], 5);
  const json missing = json::parse(R"({"schema":"rotorsweep.study/1","name":"r",
      "base":{"$ref":"nope.json"},"axes":[]})");
  EXPECT_NE(error_of(missing, (dir / "study.json").string(), dir.string())
                .find("/base/$ref: cannot read"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(StudyExpansion, HashChangesWithTheDefinitionOnly) {
  const Study a = Study::from_json(study(R"("axes":[{"path":"/x","values":[1,2]}])"), "");
  const Study b = Study::from_json(study(R"("axes":[{"values":[1.0,2],"path":"/x"}])"), "");
  const Study c = Study::from_json(study(R"("axes":[{"path":"/x","values":[1,2,3]}])"), "");
  EXPECT_EQ(a.hash(), b.hash());
  EXPECT_NE(a.hash(), c.hash());
}

TEST(StudyValidation, ErrorsNameTheJsonPointer) {
  EXPECT_EQ(error_of(study(R"("axes":[{"path":"/x","values":[]}])")).rfind("/axes/0/values: ", 0),
            0u)
      << error_of(study(R"("axes":[{"path":"/x","values":[]}])"));
  EXPECT_EQ(error_of(study(R"("axes":[{"path":"x","values":[1]}])")).rfind("/axes/0/path: ", 0),
            0u);
  EXPECT_EQ(
      error_of(study(R"("axes":[{"path":"/x","range":{"start":0,"stop":1}}])")).rfind("/axes/0", 0),
      0u);
  EXPECT_EQ(error_of(study(R"("axes":[],"bogus":1)")).rfind("/", 0), 0u);
  EXPECT_EQ(error_of(study(R"("axes":[{"path":"/x","values":[1]},{"path":"/y/x","values":[2]}])")),
            "/axes/1/path: label \"x\" is already used by /axes/0; set a distinct \"label\"");
  EXPECT_EQ(error_of(study(R"("axes":[{"path":"/x","values":[1,2]},{"path":"/y","values":[1]}],
      "zip":[["x","y"]])")),
            "/zip/0/1: zipped axes need the same number of values (\"x\" has 2, \"y\" has 1)");
  EXPECT_EQ(error_of(study(R"("axes":[{"path":"/x","values":[1]}],"zip":[["q"]])")),
            "/zip/0/0: no axis labelled \"q\"");
  EXPECT_EQ(error_of(study(R"("axes":[{"path":"/x","values":[1]}],"exclude":[{"q":1}])")),
            "/exclude/0/q: no axis labelled (or at path) \"q\"");
  EXPECT_EQ(error_of(study(R"("axes":[{"path":"/x","values":[1]}],"outputs":{"x":"/a"})")),
            "/outputs/x: output name \"x\" is also an axis label");
  EXPECT_EQ(error_of(study(R"("axes":[{"path":"/x/deeper","values":[1]}])"))
                .rfind("/axes/0/path: cannot set /x/deeper in the base job", 0),
            0u);
  EXPECT_EQ(error_of(study(R"("axes":[{"path":"/x","values":[1]}])")), "");
}

}  // namespace
}  // namespace rotorsweep::sched
