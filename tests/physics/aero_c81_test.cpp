/// \file aero_c81_test.cpp
/// C81 airfoil tables (aero/C81.hpp) and their interpolation (aero/AirfoilTable.hpp).
///
/// Exact checks: tables whose values are linear in angle and Mach are interpolated exactly by
/// the bilinear rule; beyond the table's angles the documented flat-plate extrapolation
/// (c_l = sin 2 alpha, c_d = 2 sin^2 alpha, c_m = -0.5 sin alpha after a 10-deg linear blend)
/// is met in closed form. Bad files: each error names the file, line and field (SpecError,
/// exit code 2).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "engine/aero/C81.hpp"
#include "engine/core/SpecError.hpp"

namespace rotorsweep::test {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// A 7-column field (as many decimals as fit).
std::string f7(double v) {
  char buf[32];
  for (int digits = 4; digits >= 0; --digits) {
    std::snprintf(buf, sizeof buf, "%7.*f", digits, v);
    if (std::string(buf).size() == 7) break;
  }
  return buf;
}

/// A C81 text with c_l = 0.1 alpha (1 + M), c_d = 0.01 + 0.001 |alpha|, c_m = -0.01 M over
/// the Mach numbers `machs` and angles `alphas` (deg); 10 or more Mach numbers need
/// continuation lines.
std::string c81(const std::vector<double>& machs, const std::vector<double>& alphas) {
  auto counts = [](int m, int a) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "%2d%2d", m, a);
    return std::string(buf);
  };
  const int nm = static_cast<int>(machs.size()), na = static_cast<int>(alphas.size());
  std::string name = "TEST AIRFOIL";
  name.resize(30, ' ');
  std::string out = name + counts(nm, na) + counts(nm, na) + counts(nm, na) + "\n";
  for (int which = 0; which < 3; ++which) {
    std::string line = "       ";
    for (int j = 0; j < nm; ++j) {
      if (j > 0 && j % 9 == 0) out += line + "\n", line = "       ";
      line += f7(machs[j]);
    }
    out += line + "\n";
    for (double a : alphas) {
      line = f7(a);
      for (int j = 0; j < nm; ++j) {
        if (j > 0 && j % 9 == 0) out += line + "\n", line = "       ";
        const double M = machs[j];
        const double v = which == 0   ? 0.1 * a * (1 + M)
                         : which == 1 ? 0.01 + 0.001 * std::abs(a)
                                      : -0.01 * M;
        line += f7(v);
      }
      out += line + "\n";
    }
  }
  return out;
}

TEST(C81, ReadsTablesAndInterpolatesBilinearly) {
  const auto t = aero::parse_c81(c81({0.0, 0.4, 0.8}, {-20, -5, 0, 5, 20}), "test.c81", "/p");
  EXPECT_EQ(t.name(), "TEST AIRFOIL");
  ASSERT_EQ(t.lift().mach.size(), 3u);
  ASSERT_EQ(t.lift().alpha_deg.size(), 5u);
  // Linear in alpha between rows and in M between columns: exact.
  EXPECT_NEAR(t.cl(2.5 * kDeg, 0.2), 0.1 * 2.5 * 1.2, 1e-12);
  EXPECT_NEAR(t.cl(-12.0 * kDeg, 0.6), 0.1 * -12.0 * 1.6, 1e-12);
  EXPECT_NEAR(t.cd(10.0 * kDeg, 0.3), 0.01 + 0.001 * 10.0, 1e-12);
  EXPECT_NEAR(t.cm(0.0, 0.7), -0.007, 1e-12);
  // Mach clamped to the rows: M = 0.95 reads the M = 0.8 column.
  EXPECT_NEAR(t.cl(5.0 * kDeg, 0.95), 0.1 * 5.0 * 1.8, 1e-12);
}

TEST(C81, ContinuationLinesAndValuesRunningTogether) {
  std::vector<double> machs;
  for (int j = 0; j < 11; ++j) machs.push_back(0.05 * j);
  const auto t = aero::parse_c81(c81(machs, {-10, 10}), "wide.c81", "/p");
  ASSERT_EQ(t.lift().mach.size(), 11u);
  EXPECT_NEAR(t.cl(-10.0 * kDeg, 0.5), 0.1 * -10.0 * 1.5, 1e-12);  // "-1.5000" after "-1.4500"
  EXPECT_NEAR(t.cm(0.0, 0.45), -0.0045, 1e-12);
}

TEST(C81, ExtrapolatesTowardsTheFlatPlateOverTheFullCircle) {
  const auto t = aero::parse_c81(c81({0.3}, {-20, 0, 20}), "t.c81", "/p");
  // 10 deg or more beyond the last angle: the flat plate.
  EXPECT_NEAR(t.cl(30.0 * kDeg, 0.3), std::sin(60.0 * kDeg), 1e-12);
  EXPECT_NEAR(t.cd(90.0 * kDeg, 0.3), 2.0, 1e-12);
  EXPECT_NEAR(t.cm(-150.0 * kDeg, 0.3), -0.5 * std::sin(-150.0 * kDeg), 1e-12);
  // Half-way through the blend.
  const double edge = 0.1 * 20.0 * 1.3;
  EXPECT_NEAR(t.cl(25.0 * kDeg, 0.3), 0.5 * edge + 0.5 * std::sin(50.0 * kDeg), 1e-12);
  // Continuous at the table's edge; angles wrap (380 deg = 20 deg, -180 = 180).
  // (the blend's slope, (sin 60 deg - 2.6) / 10 = -0.18 per deg, times the 1e-9 rad step)
  EXPECT_NEAR(t.cl(20.0 * kDeg + 1e-9, 0.3), edge, 0.2 * 1e-9 / kDeg);
  EXPECT_NEAR(t.cl(380.0 * kDeg, 0.3), edge, 1e-9);
  EXPECT_NEAR(t.cl(180.0 * kDeg, 0.3), t.cl(-180.0 * kDeg, 0.3), 1e-12);
}

/// The SpecError message of parsing `text`.
std::string error_of(const std::string& text) {
  try {
    aero::parse_c81(text, "bad.c81", "/rotor/airfoil/table");
  } catch (const SpecError& e) {
    EXPECT_EQ(e.pointer(), "/rotor/airfoil/table");
    return e.what();
  }
  return "no error";
}

TEST(C81, BadFilesNameTheFileLineAndField) {
  const std::string good = c81({0.3, 0.5}, {-5, 0, 5});
  // Non-monotonic angles: row 3 of the lift table (line 5) goes back to -5.
  std::string bad = good;
  const auto p = bad.find(f7(5.0));
  bad.replace(p, 7, f7(-5.0));
  {
    const std::string e = error_of(bad);
    EXPECT_NE(e.find("bad.c81, line 5, angle of row 3 of the lift table"), std::string::npos) << e;
  }
  // A file cut inside the moment table: its last row is missing.
  const std::string cut = good.substr(0, good.rfind('\n', good.size() - 2) + 1);
  EXPECT_NE(error_of(cut).find("line 13, row 3 of the moment table: missing line"),
            std::string::npos)
      << error_of(cut);
  // A count that is not a number.
  std::string head = good;
  head[31] = 'x';
  EXPECT_NE(error_of(head).find("line 1, NML"), std::string::npos) << error_of(head);
  // A value that does not parse.
  std::string val = good;
  val.replace(val.find(f7(0.3 * 0.1 * 0.0 + 0.0)), 7, "  1.2.3");
  EXPECT_NE(error_of(val).find("not a number"), std::string::npos) << error_of(val);
  EXPECT_THROW(aero::read_c81("/nonexistent/x.c81", "/rotor/airfoil/table"), SpecError);
}

}  // namespace
}  // namespace rotorsweep::test
