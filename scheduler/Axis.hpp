#pragma once
/// \file Axis.hpp
/// One swept dimension of a study: a JSON pointer into the job and the values it takes.

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

namespace rotorsweep::sched {

/// An axis after parsing: ranges are already turned into their list of values.
struct Axis {
  std::string path;   ///< JSON pointer into the job spec, e.g. "/condition/advance_ratio"
  std::string label;  ///< column name (default: the last token of the path)
  nlohmann::json values = nlohmann::json::array();  ///< the values, in sweep order

  /// Number of values.
  std::size_t size() const { return values.size(); }

  /// Parses one entry of a study's "axes". `pointer` (e.g. "/axes/2") prefixes error messages.
  /// Ranges: {start, stop, num} gives num values evenly spaced from start to stop inclusive
  /// (num 1 gives start); {start, stop, step} gives start, start+step, ... up to stop
  /// (stop included when it is hit within 1e-9 step). Range values are rounded to 12
  /// significant digits so that 0.1 * 3 is stored and hashed as 0.3. Throws
  /// std::runtime_error "<pointer>: <message>".
  static Axis from_json(const nlohmann::json& entry, const std::string& pointer);
};

/// Rounds to 12 significant digits (the rounding of range values); integral results stay
/// exact, 0 stays 0.
double round_to_12_digits(double v);

}  // namespace rotorsweep::sched
