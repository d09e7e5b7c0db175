#pragma once
/// \file QueryResult.hpp
/// The rows of an SQL query, and their table / CSV / JSON renderings.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scheduler/Database.hpp"

namespace rotorsweep::sched {

/// Columns and rows; each cell is null, an integer, a double or a string (BLOBs as strings).
struct QueryResult {
  std::vector<std::string> columns;
  std::vector<std::vector<nlohmann::json>> rows;

  /// Runs one statement and collects every row. Throws std::runtime_error on SQL errors.
  static QueryResult run(Database& db, const std::string& sql);

  /// Aligned text table with a header line and a rule; numbers right-aligned; NULL as "".
  std::string to_table() const;
  /// RFC 4180 CSV with a header row; NULL as an empty cell; doubles in shortest round-trip form.
  std::string to_csv() const;
  /// JSON array of objects (column order kept), pretty-printed.
  std::string to_json() const;
};

/// Text of one cell as used by CSV and tables.
std::string cell_text(const nlohmann::json& cell);

}  // namespace rotorsweep::sched
