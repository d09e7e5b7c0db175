#pragma once
/// \file FigureData.hpp
/// The points of a study as its figures see them: every point of the study file (excluded
/// points left out) with its state in the store and the value of each output.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scheduler/Study.hpp"

namespace rotorsweep::sched {

/// Where a point stands in the store.
enum class PointState {
  ok,       ///< computed, result stored ok
  failed,   ///< stored failed or timed out
  pending,  ///< not computed (no result under this definition of the study)
};

/// One point of the study.
struct FigurePoint {
  std::uint64_t index = 0;  ///< point_index
  nlohmann::json axes;      ///< label -> value (from the study file)
  PointState state = PointState::pending;
  std::vector<double> values;  ///< per Study::outputs(); NaN: no numeric value
};

/// Every point of a study and the counts of its states.
struct FigureData {
  std::vector<FigurePoint> points;  ///< in point_index order
  std::size_t ok = 0, failed = 0, pending = 0;
  std::vector<std::string> notes;  ///< what a user should know (stored study differs, ...)
};

/// Reads the study's view in `db` (read-only). A database or study that does not exist gives
/// every point pending (with a note); a stored point whose axis values differ from the file's
/// (the study was redefined and not re-run) is pending too. An output the stored view lacks
/// is NaN at every point (with a note). Output values that are not numbers (text, arrays)
/// are NaN; booleans are 0 and 1.
FigureData load_figure_data(const Study& study, const std::string& db);

}  // namespace rotorsweep::sched
