/// \file Study.cpp
#include "scheduler/Study.hpp"

#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "scheduler/CanonicalJson.hpp"
#include "scheduler/JsonInput.hpp"
#include "scheduler/JsonPointerToken.hpp"
#include "scheduler/Sha256.hpp"
#include "scheduler/StudyValidation.hpp"

namespace rotorsweep::sched {
namespace {

[[noreturn]] void fail(const std::string& pointer, const std::string& message) {
  throw std::runtime_error(pointer + ": " + message);
}

std::string escape_token(const std::string& token) { return escape_pointer_token(token); }

const std::set<std::string>& reserved_columns() {
  static const std::set<std::string> kReserved = {"point_index", "status",   "error",
                                                  "job_key",     "attempts", "study"};
  return kReserved;
}

/// Whether `path` is `root` or below it (both absolute and canonical).
bool inside(const std::filesystem::path& path, const std::filesystem::path& root) {
  auto p = path.begin();
  for (auto r = root.begin(); r != root.end(); ++r, ++p) {
    if (r->empty()) continue;  // a trailing separator
    if (p == path.end() || *p != *r) return false;
  }
  return true;
}

/// The file a base "$ref" names, confined: relative, inside `root` once symlinks are resolved,
/// a regular file (no device, FIFO or directory) of at most Study::kMaxRefBytes.
std::filesystem::path confined_ref(const std::string& ref, const std::filesystem::path& dir,
                                   const std::string& ref_root) {
  namespace fs = std::filesystem;
  const std::string at = "/base/$ref";
  if (ref.empty()) fail(at, "an empty path");
  if (ref.find('\0') != std::string::npos) fail(at, "the path contains a NUL character");
  if (fs::path(ref).is_absolute()) {
    fail(at, "\"" + ref + "\" is an absolute path; give a path relative to the study file");
  }
  std::error_code ec;
  const fs::path root =
      fs::weakly_canonical(ref_root.empty() ? fs::current_path() : fs::path(ref_root), ec);
  if (ec) fail(at, "the reference root \"" + ref_root + "\" cannot be resolved: " + ec.message());
  const fs::path base_dir = dir.empty() ? fs::current_path() : fs::absolute(dir, ec);
  if (ec) fail(at, "cannot resolve the study's folder: " + ec.message());
  const fs::path target = fs::weakly_canonical(base_dir / ref, ec);
  if (ec) fail(at, "cannot read \"" + ref + "\": " + ec.message());
  if (!inside(target, root)) {
    fail(at, "\"" + ref + "\" leads to " + target.string() + ", outside the reference root " +
                 root.string() + " (the working directory unless --ref-root says otherwise)");
  }
  const fs::file_status st = fs::status(target, ec);
  if (ec || !fs::exists(st)) fail(at, "cannot read \"" + ref + "\": no such file");
  if (!fs::is_regular_file(st)) {
    fail(at, "\"" + ref + "\" is not a regular file (a directory, device or FIFO)");
  }
  const std::uintmax_t size = fs::file_size(target, ec);
  if (ec || size > Study::kMaxRefBytes) {
    fail(at, "\"" + ref + "\" is larger than " + std::to_string(Study::kMaxRefBytes) + " bytes");
  }
  return target;
}

nlohmann::json read_json_file(const std::filesystem::path& path, const std::string& pointer) {
  std::ifstream in(path);
  if (!in) fail(pointer, "cannot read \"" + path.string() + "\"");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return parse_json_input(text.str(), "\"" + path.string() + "\"");
  } catch (const JsonInputError& e) {
    fail(pointer, e.what());
  }
}

/// Why setting `path` in `doc` would grow an array by more than one element ("" if it would
/// not): an index past the end of an existing array, or a number token below a member that
/// does not exist (nlohmann would create an array of index + 1 nulls: 99,999,999 took 3.9 GB).
/// "-" (append) is allowed.
std::string unsettable_index(const nlohmann::json& doc, const nlohmann::json::json_pointer& path) {
  const nlohmann::json* node = &doc;
  std::string prefix;
  const std::string text = path.to_string();
  std::size_t start = 1;
  while (start <= text.size() && !text.empty()) {
    const std::size_t end = std::min(text.find('/', start), text.size());
    const std::string raw = text.substr(start, end - start);
    std::string token;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] == '~' && i + 1 < raw.size()) {
        token += raw[++i] == '0' ? '~' : '/';
      } else {
        token += raw[i];
      }
    }
    const bool digits =
        !token.empty() && token.find_first_not_of("0123456789") == std::string::npos;
    if (node != nullptr && node->is_array()) {
      if (token != "-") {
        if (!digits) return "";  // nlohmann reports the bad token itself
        if (token.size() > 9 || std::stoull(token) >= node->size()) {
          return "index " + token + " is past the end of " + (prefix.empty() ? "/" : prefix) +
                 " (" + std::to_string(node->size()) + " elements; use \"-\" to append)";
        }
      }
      node = token == "-" ? nullptr : &(*node)[std::stoull(token)];
    } else if (node != nullptr && node->is_object() && node->contains(token)) {
      node = &(*node)[token];
    } else {
      if (node != nullptr && !node->is_object() && !node->is_null()) return "";  // type error
      node = nullptr;  // from here on the path is created
      if (digits) {
        return "index " + token + " below " + (prefix.empty() ? "/" : prefix) +
               ", which does not exist, would create an array of " + token + " nulls";
      }
    }
    prefix += "/" + raw;
    start = end + 1;
  }
  return "";
}

bool json_equal(const nlohmann::json& a, const nlohmann::json& b) {
  if (a.is_number() && b.is_number()) return canonical_json(a) == canonical_json(b);
  if (a.type() != b.type() && !(a.is_number() && b.is_number())) return false;
  return canonical_json(a) == canonical_json(b);
}

}  // namespace

Study Study::load(const std::string& path, const std::string& ref_root) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the study file");
  std::stringstream text;
  text << in.rdbuf();
  return from_json(parse_json_input(text.str(), path), path, ref_root);
}

Study Study::from_json(const nlohmann::json& document, const std::string& study_path,
                       const std::string& ref_root) {
  validate_study_schema(document);
  Study s;
  s.name_ = document.at("name").get<std::string>();
  s.description_ = document.value("description", std::string());

  // Base: inline, or {"$ref": file relative to the study, other members merged over it}.
  nlohmann::json base = document.at("base");
  nlohmann::json definition = document;
  if (const auto ref = base.find("$ref"); ref != base.end()) {
    const std::filesystem::path dir = study_path.empty()
                                          ? std::filesystem::path(".")
                                          : std::filesystem::path(study_path).parent_path();
    const std::string ref_text = ref->get<std::string>();
    std::filesystem::path file;
    try {
      file = confined_ref(ref_text, dir, ref_root);
    } catch (const std::filesystem::filesystem_error& e) {
      fail("/base/$ref", std::string("cannot resolve the reference: ") + e.what());
    }
    nlohmann::json loaded = read_json_file(file, "/base/$ref");
    if (!loaded.is_object()) fail("/base/$ref", "\"" + ref_text + "\" must hold a JSON object");
    nlohmann::json patch = base;
    patch.erase("$ref");
    loaded.merge_patch(patch);
    definition["base_ref"] = ref_text;
    base = std::move(loaded);
  }
  definition["base"] = base;
  s.base_ = base;

  // Axes, the implicit analysis axis first.
  std::map<std::string, std::string> label_owner;  // label -> pointer of its axis
  if (const auto analyses = document.find("analyses"); analyses != document.end()) {
    Axis a;
    a.path = "/analysis";
    a.label = "analysis";
    a.values = *analyses;
    s.axes_.push_back(std::move(a));
    label_owner["analysis"] = "/analyses";
  }
  const auto& axes = document.at("axes");
  for (std::size_t k = 0; k < axes.size(); ++k) {
    const std::string pointer = "/axes/" + std::to_string(k);
    Axis a = Axis::from_json(axes[k], pointer);
    if (a.path == "/analysis" && document.contains("analyses")) {
      fail(pointer + "/path", "\"analyses\" already sets /analysis");
    }
    for (const Axis& other : s.axes_) {
      if (other.path == a.path) fail(pointer + "/path", "path " + a.path + " is swept twice");
    }
    if (reserved_columns().count(a.label) != 0) {
      fail(pointer + (axes[k].contains("label") ? "/label" : "/path"),
           "label \"" + a.label + "\" is reserved; set another \"label\"");
    }
    if (const auto it = label_owner.find(a.label); it != label_owner.end()) {
      fail(pointer + (axes[k].contains("label") ? "/label" : "/path"),
           "label \"" + a.label + "\" is already used by " + it->second +
               "; set a distinct \"label\"");
    }
    label_owner[a.label] = pointer;
    s.axes_.push_back(std::move(a));
  }
  const auto axis_by_label = [&](const std::string& key) -> std::ptrdiff_t {
    for (std::size_t i = 0; i < s.axes_.size(); ++i) {
      if (s.axes_[i].label == key || s.axes_[i].path == key) return static_cast<std::ptrdiff_t>(i);
    }
    return -1;
  };

  // Groups: zip groups, then every other axis alone; ordered by their first axis.
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  s.group_of_axis_.assign(s.axes_.size(), kNone);
  std::vector<std::vector<std::size_t>> groups;
  if (const auto zip = document.find("zip"); zip != document.end()) {
    for (std::size_t g = 0; g < zip->size(); ++g) {
      std::vector<std::size_t> members;
      for (std::size_t m = 0; m < (*zip)[g].size(); ++m) {
        const std::string pointer = "/zip/" + std::to_string(g) + "/" + std::to_string(m);
        const std::string label = (*zip)[g][m].get<std::string>();
        const std::ptrdiff_t axis = axis_by_label(label);
        if (axis < 0) fail(pointer, "no axis labelled \"" + label + "\"");
        const auto a = static_cast<std::size_t>(axis);
        if (s.group_of_axis_[a] != kNone)
          fail(pointer, "axis \"" + label + "\" is in two zip groups");
        if (!members.empty() && s.axes_[a].size() != s.axes_[members.front()].size()) {
          fail(pointer, "zipped axes need the same number of values (\"" +
                            s.axes_[members.front()].label + "\" has " +
                            std::to_string(s.axes_[members.front()].size()) + ", \"" + label +
                            "\" has " + std::to_string(s.axes_[a].size()) + ")");
        }
        s.group_of_axis_[a] = groups.size();
        members.push_back(a);
      }
      groups.push_back(std::move(members));
    }
  }
  for (std::size_t a = 0; a < s.axes_.size(); ++a) {
    if (s.group_of_axis_[a] == kNone) {
      s.group_of_axis_[a] = groups.size();
      groups.push_back({a});
    }
  }
  // Order groups by their smallest axis index, then renumber.
  std::vector<std::size_t> order(groups.size());
  for (std::size_t g = 0; g < groups.size(); ++g) order[g] = g;
  const auto first_axis = [&](std::size_t g) {
    std::size_t m = kNone;
    for (std::size_t a : groups[g]) m = std::min(m, a);
    return m;
  };
  std::sort(order.begin(), order.end(),
            [&](std::size_t x, std::size_t y) { return first_axis(x) < first_axis(y); });
  for (std::size_t pos = 0; pos < order.size(); ++pos) {
    Group group;
    group.axes = groups[order[pos]];
    group.size = s.axes_[group.axes.front()].size();
    for (std::size_t a : group.axes) s.group_of_axis_[a] = pos;
    s.groups_.push_back(std::move(group));
  }
  constexpr std::uint64_t kMaxPoints = std::uint64_t{1} << 62;
  s.product_size_ = 1;
  for (std::size_t g = s.groups_.size(); g-- > 0;) {
    s.groups_[g].stride = s.product_size_;
    if (s.groups_[g].size > kMaxPoints / s.product_size_) {
      fail("/axes", "the product has more than 2^62 points");
    }
    s.product_size_ *= s.groups_[g].size;
  }

  // Exclude rules.
  static const std::set<std::string> kOperators = {"eq", "ne", "lt", "le", "gt", "ge", "in"};
  if (const auto exclude = document.find("exclude"); exclude != document.end()) {
    for (std::size_t k = 0; k < exclude->size(); ++k) {
      ExcludeRule rule;
      for (const auto& [key, cond] : (*exclude)[k].items()) {
        const std::string pointer = "/exclude/" + std::to_string(k) + "/" + escape_token(key);
        const std::ptrdiff_t axis = axis_by_label(key);
        if (axis < 0) fail(pointer, "no axis labelled (or at path) \"" + key + "\"");
        bool is_operator_object = cond.is_object() && !cond.empty();
        if (is_operator_object) {
          for (const auto& [op, operand] : cond.items()) {
            if (kOperators.count(op) == 0) is_operator_object = false;
          }
        }
        if (!is_operator_object) {
          rule.conditions.push_back({static_cast<std::size_t>(axis), "eq", cond});
          continue;
        }
        for (const auto& [op, operand] : cond.items()) {
          if ((op == "lt" || op == "le" || op == "gt" || op == "ge") && !operand.is_number()) {
            fail(pointer + "/" + op, "a number");
          }
          if (op == "in" && !operand.is_array()) fail(pointer + "/in", "an array of values");
          rule.conditions.push_back({static_cast<std::size_t>(axis), op, operand});
        }
      }
      s.excludes_.push_back(std::move(rule));
    }
  }

  // Outputs: {name: selector} (sorted by name) or [{name, select}] (in order).
  std::set<std::string> output_names;
  const auto add_output = [&](const std::string& name, const std::string& selector,
                              const std::string& pointer) {
    if (reserved_columns().count(name) != 0)
      fail(pointer, "output name \"" + name + "\" is reserved");
    if (label_owner.count(name) != 0) {
      fail(pointer, "output name \"" + name + "\" is also an axis label");
    }
    if (!output_names.insert(name).second) fail(pointer, "output \"" + name + "\" defined twice");
    try {
      s.outputs_.push_back({name, OutputSelector(selector), pointer});
    } catch (const std::invalid_argument& e) {
      fail(pointer, e.what());
    }
  };
  if (const auto outputs = document.find("outputs"); outputs != document.end()) {
    if (outputs->is_object()) {
      for (const auto& [name, selector] : outputs->items()) {
        add_output(name, selector.get<std::string>(), "/outputs/" + escape_token(name));
      }
    } else {
      for (std::size_t k = 0; k < outputs->size(); ++k) {
        add_output((*outputs)[k].at("name").get<std::string>(),
                   (*outputs)[k].at("select").get<std::string>(),
                   "/outputs/" + std::to_string(k) + "/select");
      }
    }
  }

  for (const Axis& a : s.axes_) s.pointers_.emplace_back(a.path);
  s.definition_ = std::move(definition);
  s.hash_ = Sha256::hex(canonical_json(s.definition_));
  // Every axis path must be settable in the base (checked on the first point).
  if (s.product_size_ > 0) {
    nlohmann::json probe = s.base_;
    for (std::size_t a = 0; a < s.axes_.size(); ++a) {
      const std::string at =
          a == 0 && document.contains("analyses")
              ? "/analyses"
              : "/axes/" + std::to_string(a - (document.contains("analyses") ? 1 : 0)) + "/path";
      if (const std::string why = unsettable_index(probe, s.pointers_[a]); !why.empty()) {
        fail(at, "cannot set " + s.axes_[a].path + " in the base job: " + why);
      }
      try {
        probe[s.pointers_[a]] = s.axes_[a].values.front();
      } catch (const nlohmann::json::exception& e) {
        fail(at, "cannot set " + s.axes_[a].path + " in the base job (" + e.what() + ")");
      }
    }
  }
  return s;
}

std::size_t Study::value_index(std::size_t axis, std::uint64_t index) const {
  const Group& g = groups_[group_of_axis_[axis]];
  return static_cast<std::size_t>((index / g.stride) % g.size);
}

bool Study::holds(const Condition& c, const nlohmann::json& value) {
  if (c.op == "eq") return json_equal(value, c.operand);
  if (c.op == "ne") return !json_equal(value, c.operand);
  if (c.op == "in") {
    for (const auto& candidate : c.operand) {
      if (json_equal(value, candidate)) return true;
    }
    return false;
  }
  if (!value.is_number()) return false;
  const double v = value.get<double>();
  const double o = c.operand.get<double>();
  if (c.op == "lt") return v < o;
  if (c.op == "le") return v <= o;
  if (c.op == "gt") return v > o;
  return v >= o;  // "ge"
}

bool Study::excluded(std::uint64_t index) const {
  for (const ExcludeRule& rule : excludes_) {
    bool all = true;
    for (const Condition& c : rule.conditions) {
      if (!holds(c, axes_[c.axis].values[value_index(c.axis, index)])) {
        all = false;
        break;
      }
    }
    if (all) return true;
  }
  return false;
}

nlohmann::json Study::axis_values(std::uint64_t index) const {
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t a = 0; a < axes_.size(); ++a) {
    out[axes_[a].label] = axes_[a].values[value_index(a, index)];
  }
  return out;
}

nlohmann::json Study::spec(std::uint64_t index) const {
  if (index >= product_size_) throw std::out_of_range("study point index out of range");
  nlohmann::json out = base_;
  for (std::size_t a = 0; a < axes_.size(); ++a) {
    try {
      out[pointers_[a]] = axes_[a].values[value_index(a, index)];
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(axes_[a].path + ": cannot set the axis value (" + e.what() + ")");
    }
  }
  return out;
}

StudyPoint Study::point(std::uint64_t index) const {
  return StudyPoint{index, axis_values(index), spec(index)};
}

std::string Study::describe(std::uint64_t index) const {
  std::string out;
  for (std::size_t a = 0; a < axes_.size(); ++a) {
    if (!out.empty()) out += ", ";
    out += axes_[a].label + "=" + axes_[a].values[value_index(a, index)].dump();
  }
  return out.empty() ? "no axes" : out;
}

}  // namespace rotorsweep::sched
