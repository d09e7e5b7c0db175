#pragma once
/// \file FigureChecks.hpp
/// Validation: each point of a figure reference that has a tolerance is a check of the
/// computed value at the same abscissa and axis values.

#include <optional>
#include <string>
#include <vector>

#include "scheduler/FigureData.hpp"
#include "scheduler/FigureSpec.hpp"

namespace rotorsweep::sched {

/// Outcome of one check.
enum class CheckOutcome {
  pass,
  fail,
  missing,  ///< no computed value at that point (not computed, failed, NULL, no such point)
  known_limitation,  ///< outside the tolerance where the reference says the engine does not match
};

/// One reference point compared with the computed value.
struct CheckResult {
  std::string area, figure, reference, output;
  std::string point;  ///< "x=0.3, apparent_mass=false"
  double x = 0, reference_value = 0;
  std::optional<double> computed;
  double error = 0;            ///< computed - reference (0 when missing)
  double tolerance = 0;        ///< abs + rel |reference|
  std::string tolerance_text;  ///< "1e-09 + 1e-06 |ref|"
  std::string source, trust, why, known_limitation;
  CheckOutcome outcome = CheckOutcome::missing;
};

/// The checks of one figure (references without a tolerance give none). A reference point
/// matches a computed point that the figure selects, whose axis values equal its `where`
/// and whose x equals its x within 1e-9 relative (absolute for |x| < 1).
std::vector<CheckResult> check_figure(const FigureSpec& figure, const Study& study,
                                      const FigureData& data);

/// "pass", "FAIL", "missing", "known limitation".
const char* outcome_text(CheckOutcome outcome);

}  // namespace rotorsweep::sched
