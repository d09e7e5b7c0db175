/// \file QueryResult.cpp
#include "scheduler/QueryResult.hpp"

#include <algorithm>
#include <charconv>

namespace rotorsweep::sched {

std::string cell_text(const nlohmann::json& cell) {
  if (cell.is_null()) return "";
  if (cell.is_string()) return cell.get<std::string>();
  if (cell.is_number_float()) {
    if (cell.get<double>() == 0.0) return "0";  // also -0.0
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, cell.get<double>());
    return std::string(buf, r.ptr);
  }
  return cell.dump();
}

QueryResult QueryResult::run(Database& db, const std::string& sql) {
  QueryResult out;
  Statement st = db.prepare(sql);
  for (int c = 0; c < st.column_count(); ++c) out.columns.push_back(st.column_name(c));
  while (st.step()) {
    std::vector<nlohmann::json> row;
    row.reserve(out.columns.size());
    for (int c = 0; c < st.column_count(); ++c) {
      switch (st.column_type(c)) {
        case SQLITE_NULL:
          row.emplace_back(nullptr);
          break;
        case SQLITE_INTEGER:
          row.emplace_back(st.column_int(c));
          break;
        case SQLITE_FLOAT:
          row.emplace_back(st.column_double(c));
          break;
        default:
          row.emplace_back(st.column_text(c));
      }
    }
    out.rows.push_back(std::move(row));
  }
  return out;
}

std::string QueryResult::to_table() const {
  std::vector<std::size_t> width(columns.size());
  for (std::size_t c = 0; c < columns.size(); ++c) width[c] = columns[c].size();
  std::vector<std::vector<std::string>> cells;
  for (const auto& row : rows) {
    std::vector<std::string> texts;
    for (std::size_t c = 0; c < row.size(); ++c) {
      std::string t = cell_text(row[c]);
      std::replace(t.begin(), t.end(), '\n', ' ');
      width[c] = std::max(width[c], t.size());
      texts.push_back(std::move(t));
    }
    cells.push_back(std::move(texts));
  }
  std::string out;
  const auto pad = [&](const std::string& t, std::size_t w, bool right) {
    const std::string fill(w > t.size() ? w - t.size() : 0, ' ');
    out += right ? fill + t : t + fill;
  };
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (c) out += "  ";
    pad(columns[c], width[c], false);
  }
  out += "\n";
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (c) out += "  ";
    out += std::string(width[c], '-');
  }
  out += "\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (c) out += "  ";
      pad(cells[r][c], width[c], rows[r][c].is_number());
    }
    out += "\n";
  }
  return out;
}

std::string QueryResult::to_csv() const {
  const auto field = [](const std::string& t) {
    if (t.find_first_of(",\"\r\n") == std::string::npos) return t;
    std::string q = "\"";
    for (char ch : t) {
      q.push_back(ch);
      if (ch == '"') q.push_back('"');
    }
    return q + "\"";
  };
  std::string out;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (c) out.push_back(',');
    out += field(columns[c]);
  }
  out += "\n";
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c) out.push_back(',');
      out += field(cell_text(row[c]));
    }
    out += "\n";
  }
  return out;
}

std::string QueryResult::to_json() const {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& row : rows) {
    nlohmann::ordered_json object = nlohmann::ordered_json::object();
    for (std::size_t c = 0; c < row.size(); ++c) object[columns[c]] = row[c];
    out.push_back(std::move(object));
  }
  return out.dump(2) + "\n";
}

}  // namespace rotorsweep::sched
