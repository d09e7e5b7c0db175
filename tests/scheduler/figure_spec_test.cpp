/// \file figure_spec_test.cpp
/// Figures of a study without the command line (issue 14): reference CSV parsing, the checks
/// of a figure definition against its study, the data file of a figure with missing points,
/// and the validation checks' outcomes. The expected values are written out by hand.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "scheduler/FigureChecks.hpp"
#include "scheduler/FigureRender.hpp"
#include "scheduler/FigureSpec.hpp"

namespace rotorsweep::sched {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path dir = fs::temp_directory_path() / ("rs_fig_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(dir); }
  ~TempDir() { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
};

Study make_study(const nlohmann::json& figures) {
  nlohmann::json doc = {
      {"schema", "rotorsweep.study/1"},
      {"name", "f"},
      {"base", {{"schema", "test.echo/1"}}},
      {"axes",
       {{{"path", "/x"}, {"values", {1, 2, 3}}}, {{"path", "/mode"}, {"values", {"a", "b"}}}}},
      {"outputs",  // a list keeps this order: values[0] is value, values[1] other
       {{{"name", "value"}, {"select", "/value"}}, {{"name", "other"}, {"select", "/other"}}}},
      {"figures", figures}};
  return Study::from_json(doc, "");
}

std::string error_of(const Study& s, const std::string& path) {
  try {
    parse_figures(s, path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(ReferenceCsv, CommentsQuotesAndRowLengths) {
  TempDir t;
  const auto table = read_reference_csv(t.write(
      "a.csv", "# a comment\n\nx, \"y, quoted\" ,s\n1,2,\"he said \"\"a\"\"\"\n  # more\n3,4,b\n"));
  ASSERT_EQ(table.columns, (std::vector<std::string>{"x", "y, quoted", "s"}));
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[0][2], "he said \"a\"");
  EXPECT_EQ(table.rows[1][0], "3");
  EXPECT_EQ(table.column("s"), 2);
  EXPECT_EQ(table.column("none"), -1);
  EXPECT_THROW(read_reference_csv(t.write("b.csv", "x,y\n1\n")), std::runtime_error);
  EXPECT_THROW(read_reference_csv(t.write("c.csv", "# only comments\n")), std::runtime_error);
  EXPECT_THROW(read_reference_csv((t.dir / "missing.csv").string()), std::runtime_error);
}

TEST(FigureSpecChecks, UnknownNamesAndBadReferencesNameTheirPointer) {
  TempDir t;
  t.write("r.csv", "x,value,mode\n1,1,a\n2,4,b\n");
  t.write("bad.csv", "x,value,mode\n1,one,a\n");
  const std::string path = (t.dir / "s.json").string();
  const auto fig = [](nlohmann::json extra) {
    nlohmann::json f = {{"name", "f1"}, {"x", "x"}, {"y", "value"}};
    f.update(extra);
    return nlohmann::json::array({f});
  };
  EXPECT_EQ(error_of(make_study(fig(nlohmann::json::object())), path), "");
  EXPECT_EQ(error_of(make_study(fig({{"x", "other"}})), path), "");  // an output as abscissa
  EXPECT_EQ(error_of(make_study(fig({{"x", "q"}})), path)
                .rfind("/figures/0/x: no axis or output named \"q\"", 0),
            0u);
  EXPECT_EQ(error_of(make_study(fig({{"y", {"value", "mode"}}})), path)
                .rfind("/figures/0/y/1: no output named \"mode\"", 0),
            0u);
  EXPECT_EQ(
      error_of(make_study(fig({{"series", "value"}})), path).rfind("/figures/0/series: no axis", 0),
      0u);
  EXPECT_EQ(error_of(make_study(fig({{"where", {{"y", 1}}}})), path),
            "/figures/0/where/y: no axis labelled \"y\"");
  const nlohmann::json ok_ref = {{"file", "r.csv"}, {"series", "mode"}};
  EXPECT_EQ(error_of(make_study(fig({{"series", "mode"}, {"reference", {ok_ref}}})), path), "");
  EXPECT_EQ(error_of(make_study(fig({{"reference", {ok_ref}}})), path),
            "/figures/0/reference/0/series: \"mode\" is not a series or panels axis of the figure");
  EXPECT_EQ(error_of(make_study(fig({{"reference", {{{"file", "bad.csv"}}}}})), path),
            "/figures/0/reference/0/file: \"bad.csv\" data row 1: y \"one\" is not a number");
  EXPECT_EQ(
      error_of(make_study(fig({{"reference", {{{"file", "r.csv"}, {"output", "other"}}}}})), path),
      "/figures/0/reference/0/output: \"other\" is not a y output of the figure (y: value)");
  const nlohmann::json two = {{{"name", "a"}, {"x", "x"}, {"y", "value"}},
                              {{"name", "a"}, {"x", "x"}, {"y", "value"}}};
  EXPECT_EQ(error_of(make_study(two), path), "/figures/1/name: figure \"a\" defined twice");
}

/// A figure's data: every point with its state, values NaN where there are none.
FigureData data_of(const Study& s) {
  FigureData d;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::uint64_t i = 0; i < s.product_size(); ++i) {
    FigurePoint p;
    p.index = i;
    p.axes = s.axis_values(i);
    const double x = p.axes.at("x").get<double>();
    p.state = i == 5 ? PointState::pending : i == 4 ? PointState::failed : PointState::ok;
    p.values = {p.state == PointState::ok ? x * x + 0.1 : nan, i == 0 ? nan : -x};
    d.points.push_back(p);
  }
  return d;
}

TEST(FigureRender, BlocksPerSeriesNaNGapsAndTheCaptionCounts) {
  TempDir t;
  t.write("r.csv", "x,value,mode\n1,1.1,a\n3,9.1,b\n");
  const Study s = make_study({{{"name", "f"},
                               {"x", "x"},
                               {"y", {"value", "other"}},
                               {"series", "mode"},
                               {"reference", {{{"file", "r.csv"}, {"series", "mode"}}}}}});
  const auto figs = parse_figures(s, (t.dir / "s.json").string());
  const RenderedFigure r = render_figure(figs.at(0), s, data_of(s), "svg");
  // Points (x, mode): 0 (1,a) 1 (1,b) 2 (2,a) 3 (2,b) 4 (3,a) failed 5 (3,b) pending;
  // point 0 has no "other".
  EXPECT_EQ(r.counts.points, 6u);
  EXPECT_EQ(r.counts.drawn, 3u);
  EXPECT_EQ(r.caption,
            "3 of 6 points drawn; 3 missing, shown as gaps (1 not computed, 1 failed, 1 without a "
            "value)");
  const std::string a_block =
      "# index 0: computed, mode=a\n# x\tvalue\tother\tpoint_index\tstatus\n"
      "1\t1.1\tNaN\t0\tok\n2\t4.1\t-2\t2\tok\n3\tNaN\tNaN\t4\tfailed\n";
  EXPECT_NE(r.data.find(a_block), std::string::npos) << r.data;
  EXPECT_NE(r.data.find("3\tNaN\tNaN\t5\tnot_computed\n"), std::string::npos) << r.data;
  EXPECT_NE(r.data.find("# index 2: reference \"r.csv\" (r.csv), values of value, mode=a\n"),
            std::string::npos)
      << r.data;
  EXPECT_NE(r.script.find("set terminal svg"), std::string::npos);
  EXPECT_NE(r.script.find(
                "\"f.dat\" index 1 using 1:3 with linespoints pt 7 ps 0.6 title \"other, mode=b\""),
            std::string::npos)
      << r.script;
  EXPECT_EQ(figure_number(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(figure_number(-0.0), "0");
}

TEST(FigureChecks, PassFailMissingAndKnownLimitation) {
  TempDir t;
  // Computed value = x^2 + 0.1 (mode a: points 0, 2, 4; 4 failed).
  t.write("r.csv", "x,value\n1,1.1\n2,4.2\n3,9.1\n");
  t.write("k.csv", "x,value\n2,4.5\n");
  const Study s = make_study(
      {{{"name", "f"},
        {"x", "x"},
        {"y", "value"},
        {"reference",
         {{{"file", "r.csv"}, {"where", {{"mode", "a"}}}, {"tolerance", {{"abs", 0.05}}}},
          {{"file", "k.csv"},
           {"where", {{"mode", "a"}}},
           {"tolerance", {{"rel", 0.01}}},
           {"known_limitation", "documented"}},
          {{"file", "r.csv"}}}}}});  // no tolerance: drawn, not checked
  const auto figs = parse_figures(s, (t.dir / "s.json").string());
  const auto checks = check_figure(figs.at(0), s, data_of(s));
  ASSERT_EQ(checks.size(), 4u);
  EXPECT_EQ(checks[0].outcome, CheckOutcome::pass);
  EXPECT_DOUBLE_EQ(*checks[0].computed, 1.1);
  EXPECT_EQ(checks[1].outcome, CheckOutcome::fail);  // 4.1 vs 4.2, tolerance 0.05
  EXPECT_NEAR(checks[1].error, -0.1, 1e-12);
  EXPECT_EQ(checks[1].point, "x=2, mode=a");
  EXPECT_EQ(checks[2].outcome, CheckOutcome::missing);  // point 4 failed
  EXPECT_FALSE(checks[2].computed.has_value());
  EXPECT_EQ(checks[3].outcome, CheckOutcome::known_limitation);  // 4.1 vs 4.5 +- 0.045
  EXPECT_NEAR(checks[3].tolerance, 0.045, 1e-15);
}

}  // namespace
}  // namespace rotorsweep::sched
