/// \file FigureSpec.cpp
#include "scheduler/FigureSpec.hpp"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

#include "scheduler/CanonicalJson.hpp"
#include "scheduler/JsonPointerToken.hpp"

namespace rotorsweep::sched {
namespace {

[[noreturn]] void fail(const std::string& pointer, const std::string& message) {
  throw std::runtime_error(pointer + ": " + message);
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

/// Splits one CSV line (RFC 4180 quotes; a quoted field may not span lines here).
std::vector<std::string> split_csv(const std::string& line, bool& ok) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false, was_quoted = false;
  ok = true;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell.push_back('"');
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell.push_back(c);
      }
    } else if (was_quoted && c != ',') {
      if (c != ' ' && c != '\t') ok = false;  // text after a closing quote
    } else if (c == '"' && trim(cell).empty()) {
      quoted = was_quoted = true;
      cell.clear();
    } else if (c == ',') {
      cells.push_back(was_quoted ? cell : trim(cell));
      cell.clear();
      was_quoted = false;
    } else {
      cell.push_back(c);
    }
  }
  if (quoted) ok = false;
  cells.push_back(was_quoted ? cell : trim(cell));
  return cells;
}

std::vector<std::string> names_of(const nlohmann::json& v) {
  if (v.is_string()) return {v.get<std::string>()};
  std::vector<std::string> out;
  for (const auto& e : v) out.push_back(e.get<std::string>());
  return out;
}

std::string list_text(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

/// A CSV cell as a JSON value: true, false, a number, or else the text.
nlohmann::json cell_value(const std::string& text) {
  if (text == "true") return true;
  if (text == "false") return false;
  double d = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), d);
  if (r.ec == std::errc() && r.ptr == text.data() + text.size() && !text.empty()) return d;
  return text;
}

bool parse_number(const std::string& text, double& out) {
  const auto r = std::from_chars(text.data(), text.data() + text.size(), out);
  return !text.empty() && r.ec == std::errc() && r.ptr == text.data() + text.size() &&
         std::isfinite(out);
}

std::vector<FigureCondition> parse_conditions(const Study& study, const nlohmann::json& where,
                                              const std::string& pointer) {
  static const std::set<std::string> kOperators = {"eq", "ne", "lt", "le", "gt", "ge", "in"};
  std::vector<FigureCondition> out;
  for (const auto& [key, cond] : where.items()) {
    const std::string p = pointer + "/" + escape_pointer_token(key);
    std::ptrdiff_t axis = -1;
    for (std::size_t a = 0; a < study.axes().size(); ++a) {
      if (study.axes()[a].label == key) axis = static_cast<std::ptrdiff_t>(a);
    }
    if (axis < 0) fail(p, "no axis labelled \"" + key + "\"");
    bool ops = cond.is_object() && !cond.empty();
    if (ops) {
      for (const auto& [op, operand] : cond.items()) ops = ops && kOperators.count(op) != 0;
    }
    if (!ops) {
      out.push_back({static_cast<std::size_t>(axis), "eq", cond});
      continue;
    }
    for (const auto& [op, operand] : cond.items()) {
      if ((op == "lt" || op == "le" || op == "gt" || op == "ge") && !operand.is_number())
        fail(p + "/" + op, "a number");
      if (op == "in" && !operand.is_array()) fail(p + "/in", "an array of values");
      out.push_back({static_cast<std::size_t>(axis), op, operand});
    }
  }
  return out;
}

FigureReference parse_reference(const Study& study, const FigureSpec& fig, const nlohmann::json& r,
                                const std::string& pointer, const std::filesystem::path& dir) {
  FigureReference ref;
  ref.pointer = pointer;
  ref.file = r.at("file").get<std::string>();
  ref.path = (dir / ref.file).lexically_normal().string();
  ref.label = r.value("label", ref.file);
  ref.source = r.value("source", std::string());
  ref.trust = r.value("trust", std::string());
  ref.known_limitation = r.value("known_limitation", std::string());
  if (const auto t = r.find("tolerance"); t != r.end()) {
    if (t->contains("abs")) ref.tol_abs = t->at("abs").get<double>();
    if (t->contains("rel")) ref.tol_rel = t->at("rel").get<double>();
    ref.tol_why = t->value("why", std::string());
    if (!ref.is_check()) fail(pointer + "/tolerance", "give \"abs\", \"rel\" or both");
  }
  ref.output = r.value("output", fig.y.front());
  if (std::find(fig.y.begin(), fig.y.end(), ref.output) == fig.y.end()) {
    fail(pointer + "/output",
         "\"" + ref.output + "\" is not a y output of the figure (y: " + list_text(fig.y) + ")");
  }
  ReferenceTable table;
  try {
    table = read_reference_csv(ref.path);
  } catch (const std::exception& e) {
    fail(pointer + "/file", e.what());
  }
  if (table.columns.size() < 2 && (!r.contains("x") || !r.contains("y"))) {
    fail(pointer + "/file", "\"" + ref.file + "\" needs at least two columns (x, y)");
  }
  const auto column = [&](const char* member, std::size_t fallback) -> std::size_t {
    if (!r.contains(member)) return fallback;
    const std::string name = r.at(member).get<std::string>();
    const std::ptrdiff_t c = table.column(name);
    if (c < 0) {
      fail(pointer + "/" + member, "\"" + ref.file + "\" has no column \"" + name +
                                       "\" (columns: " + list_text(table.columns) + ")");
    }
    return static_cast<std::size_t>(c);
  };
  const std::size_t cx = column("x", 0), cy = column("y", 1);
  std::ptrdiff_t cs = -1;
  const Axis* series_axis = nullptr;
  if (r.contains("series")) {
    cs = static_cast<std::ptrdiff_t>(column("series", 0));
    const std::string label = r.at("series").get<std::string>();
    const bool is_series =
        std::find(fig.series.begin(), fig.series.end(), label) != fig.series.end() ||
        label == fig.panels;
    if (!is_series) {
      fail(pointer + "/series", "\"" + label + "\" is not a series or panels axis of the figure");
    }
    for (const Axis& a : study.axes()) {
      if (a.label == label) series_axis = &a;
    }
  }
  nlohmann::json where = nlohmann::json::object();
  if (const auto w = r.find("where"); w != r.end()) {
    for (const auto& [key, value] : w->items()) {
      bool found = false;
      for (const Axis& a : study.axes()) found = found || a.label == key;
      if (!found)
        fail(pointer + "/where/" + escape_pointer_token(key), "no axis labelled \"" + key + "\"");
      where[key] = value;
    }
  }
  // Line numbers: header is the first non-comment line; rows follow in file order.
  std::size_t line = 0;
  for (const auto& row : table.rows) {
    ++line;
    ReferencePoint p;
    p.csv_line = line;
    const std::string where_text = "\"" + ref.file + "\" data row " + std::to_string(line);
    if (!parse_number(row[cx], p.x)) {
      fail(pointer + "/file", where_text + ": x \"" + row[cx] + "\" is not a number");
    }
    if (!parse_number(row[cy], p.y)) {
      fail(pointer + "/file", where_text + ": y \"" + row[cy] + "\" is not a number");
    }
    p.where = where;
    if (series_axis != nullptr) {
      const nlohmann::json v = cell_value(row[static_cast<std::size_t>(cs)]);
      bool known = false;
      for (const auto& candidate : series_axis->values)
        known = known || same_json_value(v, candidate);
      if (!known) {
        fail(pointer + "/series", where_text + ": " + v.dump() + " is not a value of axis \"" +
                                      series_axis->label + "\"");
      }
      p.where[series_axis->label] = v;
    }
    ref.points.push_back(std::move(p));
  }
  if (ref.points.empty()) fail(pointer + "/file", "\"" + ref.file + "\" has no data rows");
  return ref;
}

}  // namespace

std::ptrdiff_t ReferenceTable::column(const std::string& name) const {
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c] == name) return static_cast<std::ptrdiff_t>(c);
  }
  return -1;
}

ReferenceTable read_reference_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read \"" + path + "\"");
  ReferenceTable t;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string text = trim(line);
    if (text.empty() || text.front() == '#') continue;
    bool ok = true;
    std::vector<std::string> cells = split_csv(text, ok);
    if (!ok)
      throw std::runtime_error("\"" + path + "\" line " + std::to_string(number) +
                               ": unterminated quote, or text after a closing quote");
    if (t.columns.empty()) {
      t.columns = std::move(cells);
      continue;
    }
    if (cells.size() != t.columns.size()) {
      throw std::runtime_error("\"" + path + "\" line " + std::to_string(number) + ": " +
                               std::to_string(cells.size()) + " cells, the header has " +
                               std::to_string(t.columns.size()));
    }
    t.rows.push_back(std::move(cells));
  }
  if (t.columns.empty()) throw std::runtime_error("\"" + path + "\" is empty (no header row)");
  return t;
}

bool same_json_value(const nlohmann::json& a, const nlohmann::json& b) {
  if (a.is_number() != b.is_number()) return false;
  if (!a.is_number() && a.type() != b.type()) return false;
  return canonical_json(a) == canonical_json(b);
}

bool figure_conditions_hold(const Study& study, const std::vector<FigureCondition>& where,
                            const nlohmann::json& axis_values) {
  for (const FigureCondition& c : where) {
    const nlohmann::json& v = axis_values.at(study.axes()[c.axis].label);
    bool holds = false;
    if (c.op == "eq") {
      holds = same_json_value(v, c.operand);
    } else if (c.op == "ne") {
      holds = !same_json_value(v, c.operand);
    } else if (c.op == "in") {
      for (const auto& candidate : c.operand) holds = holds || same_json_value(v, candidate);
    } else if (v.is_number()) {
      const double x = v.get<double>(), o = c.operand.get<double>();
      holds = c.op == "lt" ? x < o : c.op == "le" ? x <= o : c.op == "gt" ? x > o : x >= o;
    }
    if (!holds) return false;
  }
  return true;
}

std::vector<FigureSpec> parse_figures(const Study& study, const std::string& study_path) {
  std::vector<FigureSpec> out;
  const auto figures = study.definition().find("figures");
  if (figures == study.definition().end()) return out;
  const std::filesystem::path dir = study_path.empty()
                                        ? std::filesystem::path(".")
                                        : std::filesystem::path(study_path).parent_path();
  std::vector<std::string> axis_labels, output_names;
  for (const Axis& a : study.axes()) axis_labels.push_back(a.label);
  for (const StudyOutput& o : study.outputs()) output_names.push_back(o.name);
  const auto is_axis = [&](const std::string& n) {
    return std::find(axis_labels.begin(), axis_labels.end(), n) != axis_labels.end();
  };
  const auto is_output = [&](const std::string& n) {
    return std::find(output_names.begin(), output_names.end(), n) != output_names.end();
  };
  const std::string known =
      " (axes: " + list_text(axis_labels) + "; outputs: " + list_text(output_names) + ")";
  std::set<std::string> names;
  for (std::size_t i = 0; i < figures->size(); ++i) {
    const nlohmann::json& f = (*figures)[i];
    FigureSpec fig;
    fig.pointer = "/figures/" + std::to_string(i);
    fig.name = f.at("name").get<std::string>();
    if (!names.insert(fig.name).second)
      fail(fig.pointer + "/name", "figure \"" + fig.name + "\" defined twice");
    fig.title = f.value("title", fig.name);
    fig.description = f.value("description", std::string());
    fig.area = f.value("area", study.name());
    fig.x = f.at("x").get<std::string>();
    fig.x_is_axis = is_axis(fig.x);
    if (!fig.x_is_axis && !is_output(fig.x)) {
      fail(fig.pointer + "/x", "no axis or output named \"" + fig.x + "\"" + known);
    }
    fig.y = names_of(f.at("y"));
    for (std::size_t k = 0; k < fig.y.size(); ++k) {
      if (!is_output(fig.y[k])) {
        fail(fig.pointer + "/y" + (f.at("y").is_array() ? "/" + std::to_string(k) : ""),
             "no output named \"" + fig.y[k] + "\"" + known);
      }
    }
    if (f.contains("series")) fig.series = names_of(f.at("series"));
    for (std::size_t k = 0; k < fig.series.size(); ++k) {
      if (!is_axis(fig.series[k])) {
        fail(fig.pointer + "/series" + (f.at("series").is_array() ? "/" + std::to_string(k) : ""),
             "no axis labelled \"" + fig.series[k] + "\"" + known);
      }
    }
    fig.panels = f.value("panels", std::string());
    if (!fig.panels.empty() && !is_axis(fig.panels)) {
      fail(fig.pointer + "/panels", "no axis labelled \"" + fig.panels + "\"" + known);
    }
    fig.x_label = f.value("x_label", fig.x);
    fig.y_label = f.value("y_label", fig.y.size() == 1 ? fig.y.front() : std::string());
    fig.log_x = f.value("log_x", false);
    fig.log_y = f.value("log_y", false);
    if (const auto w = f.find("where"); w != f.end()) {
      fig.where = parse_conditions(study, *w, fig.pointer + "/where");
    }
    fig.source = f.value("source", nlohmann::json());
    if (const auto refs = f.find("reference"); refs != f.end()) {
      for (std::size_t k = 0; k < refs->size(); ++k) {
        fig.references.push_back(parse_reference(
            study, fig, (*refs)[k], fig.pointer + "/reference/" + std::to_string(k), dir));
      }
    }
    out.push_back(std::move(fig));
  }
  return out;
}

}  // namespace rotorsweep::sched
