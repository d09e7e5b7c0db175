/// \file FigureData.cpp
#include "scheduler/FigureData.hpp"

#include <filesystem>
#include <limits>
#include <unordered_map>

#include "scheduler/FigureSpec.hpp"
#include "scheduler/QueryResult.hpp"
#include "scheduler/Store.hpp"

namespace rotorsweep::sched {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double number_of(const nlohmann::json& cell) {
  if (cell.is_number()) return cell.get<double>();
  return kNaN;  // NULL, text, arrays (JSON text)
}

}  // namespace

FigureData load_figure_data(const Study& study, const std::string& db) {
  FigureData data;
  const std::size_t n_out = study.outputs().size();
  for (std::uint64_t i = 0; i < study.product_size(); ++i) {
    if (study.excluded(i)) continue;
    FigurePoint p;
    p.index = i;
    p.axes = study.axis_values(i);
    p.values.assign(n_out, kNaN);
    data.points.push_back(std::move(p));
  }
  const auto finish = [&] {
    data.ok = data.failed = data.pending = 0;
    for (const FigurePoint& p : data.points) {
      (p.state == PointState::ok       ? data.ok
       : p.state == PointState::failed ? data.failed
                                       : data.pending)++;
    }
    return data;
  };
  if (db.empty() || !std::filesystem::exists(db)) {
    data.notes.push_back("no database " + db + ": nothing is computed yet");
    return finish();
  }
  Store store = Store::open_read_only(db);
  const std::optional<StoredStudy> stored = store.find_study(study.name());
  if (!stored) {
    data.notes.push_back("study " + study.name() + " is not in " + db +
                         ": nothing is computed yet");
    return finish();
  }
  nlohmann::json stored_points = stored->definition, file_points = study.definition();
  for (const char* presentation : {"figures", "description"}) {
    stored_points.erase(presentation);
    file_points.erase(presentation);
  }
  if (stored_points != file_points) {
    data.notes.push_back("the study stored in " + db +
                         " is defined differently from the file; points whose axis values "
                         "differ count as not computed (run the study to update it)");
  }
  const std::string view = sql_identifier(stored->view_name);
  std::vector<std::string> columns;
  for (const auto& row : QueryResult::run(store.db(), "PRAGMA table_info(" + view + ")").rows) {
    columns.push_back(row.at(1).get<std::string>());
  }
  std::string sql = "SELECT v.point_index, v.status, sp.axis_values";
  std::vector<std::ptrdiff_t> column_of(n_out, -1);
  std::ptrdiff_t next = 3;
  for (std::size_t o = 0; o < n_out; ++o) {
    const std::string& name = study.outputs()[o].name;
    if (std::find(columns.begin(), columns.end(), name) == columns.end()) {
      data.notes.push_back("output \"" + name + "\" is not in the stored view " +
                           stored->view_name + " (run the study to add it)");
      continue;
    }
    sql += ", v." + sql_identifier(name);
    column_of[o] = next++;
  }
  sql += " FROM " + view +
         " v JOIN study_points sp ON sp.study_id = " + std::to_string(stored->study_id) +
         " AND sp.point_index = v.point_index";
  const QueryResult rows = QueryResult::run(store.db(), sql);
  std::unordered_map<std::uint64_t, std::size_t> row_of;
  row_of.reserve(rows.rows.size());
  for (std::size_t r = 0; r < rows.rows.size(); ++r) {
    row_of.emplace(static_cast<std::uint64_t>(rows.rows[r][0].get<std::int64_t>()), r);
  }
  for (FigurePoint& p : data.points) {
    const auto it = row_of.find(p.index);
    if (it == row_of.end()) continue;
    const std::vector<nlohmann::json>& row = rows.rows[it->second];
    const nlohmann::json stored_axes = nlohmann::json::parse(row[2].get<std::string>());
    bool same = stored_axes.size() == p.axes.size();
    for (const auto& [label, value] : p.axes.items()) {
      const auto s = stored_axes.find(label);
      same = same && s != stored_axes.end() && same_json_value(*s, value);
    }
    if (!same) continue;
    const std::string status = row[1].is_string() ? row[1].get<std::string>() : "pending";
    if (status == "ok") {
      p.state = PointState::ok;
      for (std::size_t o = 0; o < n_out; ++o) {
        if (column_of[o] >= 0) p.values[o] = number_of(row[static_cast<std::size_t>(column_of[o])]);
      }
    } else if (status == "failed" || status == "timeout") {
      p.state = PointState::failed;
    }
  }
  return finish();
}

}  // namespace rotorsweep::sched
