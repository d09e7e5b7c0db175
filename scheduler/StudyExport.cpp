/// \file StudyExport.cpp
#include "scheduler/StudyExport.hpp"

#include <algorithm>
#include <stdexcept>

#include "scheduler/JsonInput.hpp"
#include "scheduler/OutputSelector.hpp"
#include "scheduler/SchemaPath.hpp"

namespace rotorsweep::sched {
namespace {

/// What the schema says about a path or selector ("" fields when unknown or unreadable).
SchemaField describe(const nlohmann::json& schema, const std::string& selector) {
  if (schema.is_null()) return {};
  try {
    return schema_field(schema, OutputSelector(selector));
  } catch (const std::exception&) {
    return {};
  }
}

std::string single_type(const SchemaField& f) {
  std::vector<std::string> types;
  for (const std::string& t : f.types) {
    if (t != "null") types.push_back(t);
  }
  return types.size() == 1 ? types.front() : "";
}

/// A 1/0 cell of a boolean column as true/false (NULL stays NULL).
nlohmann::json as_boolean(const nlohmann::json& cell) {
  if (cell.is_number_integer()) return cell.get<std::int64_t>() != 0;
  return cell;
}

/// The JSON array a cell holds (SQLite gives arrays as JSON text), or null.
nlohmann::json array_in(const nlohmann::json& cell) {
  if (!cell.is_string()) return nullptr;
  const std::string& text = cell.get_ref<const std::string&>();
  if (text.empty() || text.front() != '[') return nullptr;
  nlohmann::json parsed = nlohmann::json::parse(text, nullptr, false);
  if (parsed.is_discarded() || !parsed.is_array()) return nullptr;
  for (const nlohmann::json& x : parsed) {
    if (x.is_object() || x.is_array()) return nullptr;  // not a flat array: keep the text
  }
  return parsed;
}

}  // namespace

StudyTable export_study(Store& store, const std::string& name, const JobKindRegistry& kinds) {
  Statement st = store.db().prepare(
      "SELECT study_id, description, definition, axes, outputs, view_name FROM studies WHERE "
      "name = ?");
  st.bind(1, name);
  if (!st.step()) throw std::runtime_error("no study \"" + name + "\" in the database");
  const std::int64_t study_id = st.column_int(0);
  const std::string description = st.is_null(1) ? "" : st.column_text(1);
  const nlohmann::json definition = parse_json_input(st.column_text(2), "studies.definition");
  const nlohmann::json axes = parse_json_input(st.column_text(3), "studies.axes");
  const nlohmann::json outputs = parse_json_input(st.column_text(4), "studies.outputs");
  const std::string view = st.column_text(5);

  const JobKind* kind = nullptr;
  if (const auto base = definition.find("base"); base != definition.end() && base->is_object()) {
    kind = kinds.find(base->value("schema", std::string()));
  }
  const nlohmann::json no_schema;
  const nlohmann::json& spec_schema = kind ? kind->spec_schema : no_schema;
  const nlohmann::json& result_schema = kind ? kind->result_schema : no_schema;

  // Columns of the view, in its order, with what they are.
  std::vector<ExportColumn> view_columns;
  view_columns.push_back({"point_index", "point", "", "1",
                          "Index of the point in the full "
                          "product of the axes (excluded points keep their index).",
                          "integer"});
  std::vector<std::size_t> boolean_axes;
  for (const nlohmann::json& a : axes) {
    const std::string path = a.at("path").get<std::string>();
    SchemaField f = describe(spec_schema, path);
    std::string type = single_type(f);
    // The values the study gives decide a boolean axis even without a schema.
    bool all_boolean = false;
    if (const auto ax = definition.find("axes"); ax != definition.end()) {
      for (const nlohmann::json& d : *ax) {
        if (d.value("path", std::string()) != path || !d.contains("values")) continue;
        all_boolean = std::all_of(d["values"].begin(), d["values"].end(),
                                  [](const nlohmann::json& v) { return v.is_boolean(); });
      }
    }
    if (all_boolean) type = "boolean";
    if (type == "boolean") boolean_axes.push_back(view_columns.size());
    view_columns.push_back(
        {a.at("label").get<std::string>(), "axis", path, f.unit, f.description, type});
  }
  for (const nlohmann::json& o : outputs) {
    const std::string name = o.at("name").get<std::string>();
    const std::string selector = o.at("select").get<std::string>();
    const SchemaField f = describe(result_schema, selector);
    // The study's own words for an output ([{name, select, description}]) come first.
    std::string text = f.description;
    if (const auto list = definition.find("outputs");
        list != definition.end() && list->is_array()) {
      for (const nlohmann::json& d : *list) {
        if (d.value("name", std::string()) == name && d.contains("description")) {
          text = d["description"].get<std::string>() +
                 (f.description.empty() ? "" : " (" + f.description + ")");
        }
      }
    }
    view_columns.push_back({name, "output", selector, f.unit, text, single_type(f)});
  }
  view_columns.push_back({"status", "status", "", "",
                          "Job state: ok, failed, timeout or "
                          "pending (not run yet).",
                          "string"});
  view_columns.push_back(
      {"error", "status", "", "", "Why the job failed (failed, timeout).", "string"});
  view_columns.push_back({"job_key", "status", "", "",
                          "Content key of the job: SHA-256 of its "
                          "canonical normalized spec and the model version (jobs.job_key).",
                          "string"});

  const QueryResult raw = QueryResult::run(
      store.db(), "SELECT * FROM " + sql_identifier(view) + " ORDER BY point_index");
  if (raw.columns.size() != view_columns.size()) {
    throw std::runtime_error("the view " + view + " does not match the study's columns");
  }

  // Array outputs: one column per element, as many as the longest array.
  std::vector<std::size_t> width(view_columns.size(), 0);  // 0: not an array column
  for (std::size_t c = 0; c < view_columns.size(); ++c) {
    if (view_columns[c].role != "output") continue;
    const std::string& type = view_columns[c].type;
    if (!type.empty() && type != "array") continue;
    bool any = false;
    bool all = true;
    for (const auto& row : raw.rows) {
      if (row[c].is_null()) continue;
      const nlohmann::json a = array_in(row[c]);
      if (a.is_null()) {
        all = false;
        break;
      }
      any = true;
      width[c] = std::max(width[c], a.size());
    }
    if (!any || !all) width[c] = 0;
  }

  StudyTable out;
  for (std::size_t c = 0; c < view_columns.size(); ++c) {
    if (width[c] == 0) {
      out.columns.push_back(view_columns[c]);
      continue;
    }
    for (std::size_t k = 0; k < width[c]; ++k) {
      ExportColumn col = view_columns[c];
      col.name += "[" + std::to_string(k) + "]";
      col.source += "/" + std::to_string(k);
      col.type = "";
      out.columns.push_back(col);
    }
  }
  for (const ExportColumn& c : out.columns) out.rows.columns.push_back(c.name);
  out.rows.rows.reserve(raw.rows.size());
  for (const auto& row : raw.rows) {
    std::vector<nlohmann::json> cells;
    cells.reserve(out.columns.size());
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (width[c] > 0) {
        const nlohmann::json a = array_in(row[c]);
        for (std::size_t k = 0; k < width[c]; ++k) {
          cells.push_back(a.is_array() && k < a.size() ? a[k] : nlohmann::json());
        }
      } else if (view_columns[c].type == "boolean") {
        cells.push_back(as_boolean(row[c]));
      } else {
        cells.push_back(row[c]);
      }
    }
    out.rows.rows.push_back(std::move(cells));
  }

  // Where the values came from.
  nlohmann::json models = nlohmann::json::array();
  nlohmann::json engines = nlohmann::json::array();
  nlohmann::json commits = nlohmann::json::array();
  Statement prov = store.db().prepare(
      "SELECT DISTINCT j.model_version, b.engine_version, b.git_commit, b.git_dirty "
      "FROM study_points sp JOIN jobs j ON j.job_key = sp.job_key AND j.status = 'ok' "
      "JOIN job_provenance p ON p.job_id = j.job_id JOIN builds b ON b.build_id = p.build_id "
      "WHERE sp.study_id = ? ORDER BY 1, 2, 3, 4");
  prov.bind(1, study_id);
  const auto add_unique = [](nlohmann::json& list, const nlohmann::json& v) {
    if (std::find(list.begin(), list.end(), v) == list.end()) list.push_back(v);
  };
  while (prov.step()) {
    if (!prov.is_null(0)) add_unique(models, prov.column_text(0));
    if (!prov.is_null(1)) add_unique(engines, prov.column_text(1));
    if (!prov.is_null(2)) {
      add_unique(commits, {{"commit", prov.column_text(2)},
                           {"dirty", prov.is_null(3) ? nlohmann::json()
                                                     : nlohmann::json(prov.column_int(3) != 0)}});
    }
  }
  nlohmann::json columns = nlohmann::json::array();
  for (const ExportColumn& c : out.columns) {
    columns.push_back({{"name", c.name},
                       {"role", c.role},
                       {"source", c.source},
                       {"unit", c.unit},
                       {"type", c.type},
                       {"description", c.description}});
  }
  out.meta = {{"study", name},
              {"description", description},
              {"view", view},
              {"kind", kind ? kind->name : ""},
              {"model_versions", models},
              {"engine_versions", engines},
              {"git_commits", commits},
              {"points", out.rows.rows.size()},
              {"columns", columns}};
  return out;
}

std::string study_table_json(const StudyTable& table) {
  nlohmann::ordered_json out;
  for (const char* key : {"study", "description", "view", "kind", "model_versions",
                          "engine_versions", "git_commits", "points", "columns"}) {
    out[key] = table.meta.at(key);
  }
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const auto& row : table.rows.rows) {
    nlohmann::ordered_json object = nlohmann::ordered_json::object();
    for (std::size_t c = 0; c < row.size(); ++c) object[table.rows.columns[c]] = row[c];
    rows.push_back(std::move(object));
  }
  out["rows"] = std::move(rows);
  return out.dump(2) + "\n";
}

}  // namespace rotorsweep::sched
