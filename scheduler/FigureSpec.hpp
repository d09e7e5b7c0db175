#pragma once
/// \file FigureSpec.hpp
/// The "figures" of a study (schemas/study.schema.json, docs/figures.md): what each plot
/// draws, checked against the study's axes and outputs, with its reference CSV files read.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "scheduler/Study.hpp"

namespace rotorsweep::sched {

/// One parsed reference CSV: header names and the text of every cell (comments, blank lines
/// and surrounding spaces removed).
struct ReferenceTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  /// Index of `column`, or -1.
  std::ptrdiff_t column(const std::string& name) const;
};

/// Reads a reference CSV (RFC 4180 quoting, "#" comment lines). Throws std::runtime_error
/// naming the file and line when it cannot be read or a row has the wrong number of cells.
ReferenceTable read_reference_csv(const std::string& path);

/// One point of a reference set: where it sits and its value.
struct ReferencePoint {
  double x = 0;              ///< abscissa, in the unit of the figure's x
  double y = 0;              ///< ordinate, in the unit of `output`
  nlohmann::json where;      ///< axis label -> value of the computed curve it belongs to
  std::size_t csv_line = 0;  ///< 1-based line in the file, for messages
};

/// A set of reference points of a figure.
struct FigureReference {
  std::string file;                        ///< as written in the study
  std::string path;                        ///< resolved against the study file's directory
  std::string label;                       ///< legend title
  std::string output;                      ///< the figure output these are values of
  std::string source;                      ///< citation
  std::string trust;                       ///< "A", "B", "C", "M" or ""
  std::optional<double> tol_abs, tol_rel;  ///< validation tolerance (none: drawn only)
  std::string tol_why;
  std::string known_limitation;  ///< non-empty: reported, not counted as a failure
  std::string pointer;           ///< "/figures/i/reference/k"
  std::vector<ReferencePoint> points;
  bool is_check() const { return tol_abs.has_value() || tol_rel.has_value(); }
};

/// A condition of a figure's "where" on one axis.
struct FigureCondition {
  std::size_t axis = 0;  ///< index into Study::axes()
  std::string op;        ///< eq ne lt le gt ge in
  nlohmann::json operand;
};

/// A figure, checked against its study.
struct FigureSpec {
  std::string name, title, description, area, x_label, y_label;
  std::string x;  ///< axis label or output name
  bool x_is_axis = false;
  std::vector<std::string> y;       ///< output names
  std::vector<std::string> series;  ///< axis labels
  std::string panels;               ///< axis label or ""
  bool log_x = false, log_y = false;
  std::vector<FigureCondition> where;  ///< all must hold
  nlohmann::json source;               ///< {paper, figure, points, trust, differences} or null
  std::vector<FigureReference> references;
  std::string pointer;  ///< "/figures/i"
};

/// The figures of `study` (from its definition's "figures"; none: empty). `study_path` is the
/// study file, whose directory resolves the reference files. Throws std::runtime_error
/// "<json pointer>: <message>" for an unknown axis or output, a duplicated name, a reference
/// file that cannot be read or parsed, a missing column or a value that is not a number.
std::vector<FigureSpec> parse_figures(const Study& study, const std::string& study_path);

/// True if every condition of `where` holds for these axis values (label -> value).
bool figure_conditions_hold(const Study& study, const std::vector<FigureCondition>& where,
                            const nlohmann::json& axis_values);

/// Equality of two JSON values as the study's exclude compares them (numbers by value).
bool same_json_value(const nlohmann::json& a, const nlohmann::json& b);

}  // namespace rotorsweep::sched
