#pragma once
/// \file StudyExport.hpp
/// A study's points as a flat table that says what it holds: each column with its source
/// (axis path or output selector), unit and description (from the job kind's spec and result
/// schemas), booleans as true/false, an array output as one column per element (name[0],
/// name[1], ...), and the study, model versions and commits the values came from.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scheduler/JobKindRegistry.hpp"
#include "scheduler/QueryResult.hpp"
#include "scheduler/Store.hpp"

namespace rotorsweep::sched {

/// One exported column.
struct ExportColumn {
  std::string name;
  std::string role;         ///< "point", "axis", "output", "status"
  std::string source;       ///< axis path or output selector ("" for bookkeeping columns)
  std::string unit;         ///< "deg", "1/rev", "1", ... ("" unknown)
  std::string description;  ///< from the schema ("" unknown)
  std::string type;         ///< "number", "boolean", "string", "integer", or "" (any)
};

/// The table and what it is.
struct StudyTable {
  std::vector<ExportColumn> columns;
  QueryResult rows;  ///< cells in column order; booleans as JSON booleans
  /// {"study", "description", "view", "model_versions": [...], "engine_versions": [...],
  ///  "git_commits": [{"commit", "dirty"}], "columns": [...]}: the metadata of the export.
  nlohmann::json meta;
};

/// Reads study `name` from the store (throws std::runtime_error if there is none). Outputs
/// are read through the study view (SQLite evaluates the selectors); the kinds' schemas give
/// units, descriptions and types.
StudyTable export_study(Store& store, const std::string& name, const JobKindRegistry& kinds);

/// The metadata as JSON, with "rows": an array of objects in column order.
std::string study_table_json(const StudyTable& table);

}  // namespace rotorsweep::sched
