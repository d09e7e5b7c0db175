#pragma once
/// \file SchemaMemberMemo.hpp
/// What a SchemaValidator has already seen valid in a stream of similar documents: for each
/// object of the schema's property tree, the last value of each of its plain members that
/// validated against the member's subschema, and the same record for its object members. A
/// study's points repeat the base job's fields but for the swept ones, so a planning worker
/// validates mostly what changed. One per thread: not thread-safe.

#include <cstddef>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

namespace rotorsweep::jobs {

class SchemaMemberMemo {
 public:
  /// True if `value` is identical (same JSON types, same values) to the last valid value
  /// remembered for member `name`.
  bool known_valid(const std::string& name, const nlohmann::json& value) const {
    const auto it = valid_.find(name);
    return it != valid_.end() && identical(it->second, value);
  }
  /// Remembers `value` as the valid value of member `name` (one value per member).
  void remember(const std::string& name, nlohmann::json value) { valid_[name] = std::move(value); }
  /// The record of object member `name`.
  SchemaMemberMemo& child(const std::string& name) {
    std::unique_ptr<SchemaMemberMemo>& slot = children_[name];
    if (!slot) slot = std::make_unique<SchemaMemberMemo>();
    return *slot;
  }

 private:
  /// Equality that also compares JSON types: nlohmann's == says 4 == 4.0, which a schema's
  /// "integer" may tell apart.
  static bool identical(const nlohmann::json& a, const nlohmann::json& b) {
    if (a.type() != b.type()) return false;
    if (a.is_object()) {
      if (a.size() != b.size()) return false;
      for (auto i = a.begin(), j = b.begin(); i != a.end(); ++i, ++j) {
        if (i.key() != j.key() || !identical(*i, *j)) return false;
      }
      return true;
    }
    if (a.is_array()) {
      if (a.size() != b.size()) return false;
      for (std::size_t k = 0; k < a.size(); ++k) {
        if (!identical(a[k], b[k])) return false;
      }
      return true;
    }
    return a == b;
  }

  std::map<std::string, nlohmann::json, std::less<>> valid_;
  std::map<std::string, std::unique_ptr<SchemaMemberMemo>, std::less<>> children_;
};

}  // namespace rotorsweep::jobs
