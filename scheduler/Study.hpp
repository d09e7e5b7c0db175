#pragma once
/// \file Study.hpp
/// A parsed "rotorsweep.study/1" file and its lazy, deterministic expansion into points.
///
/// Order: axes not named in a zip group form groups of their own; groups are ordered by the
/// position of their first axis in "axes" (the implicit "analysis" axis of "analyses" comes
/// first), and the point index runs over the product of the groups like nested loops in that
/// order: the LAST group varies fastest. Index i -> point is computed on demand (point(i)), so
/// a 10^6-point product is never materialized. Excluded points keep their index (indices are
/// positions in the full product, and are stable when the exclude list changes).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scheduler/Axis.hpp"
#include "scheduler/OutputSelector.hpp"
#include "scheduler/StudyPoint.hpp"

namespace rotorsweep::sched {

/// A named output column.
struct StudyOutput {
  std::string name;         ///< column name
  OutputSelector selector;  ///< what it picks from the result
  std::string pointer;      ///< JSON pointer of the selector in the study file, for messages
};

/// A study, validated and with its base job resolved.
class Study {
 public:
  /// Reads, validates (schema + semantics) and resolves a study file. Throws
  /// std::runtime_error "<json pointer>: <message>" (prefixed with the file name for I/O and
  /// parse errors).
  /// `ref_root` confines the base's "$ref" (see from_json).
  static Study load(const std::string& path, const std::string& ref_root = "");

  /// Same from a parsed document; `study_path` is the file it came from (its directory
  /// resolves "$ref"s; may be "" for inline bases).
  /// A "$ref" must be a relative path that, symlinks resolved, stays inside `ref_root` (the
  /// working directory when ""), and name a regular file of at most kMaxRefBytes.
  static Study from_json(const nlohmann::json& document, const std::string& study_path,
                         const std::string& ref_root = "");

  /// Largest file a base "$ref" may name, bytes.
  static constexpr std::uintmax_t kMaxRefBytes = std::uintmax_t{16} << 20;

  const std::string& name() const { return name_; }
  const std::string& description() const { return description_; }
  /// The study with its base resolved inline: what is stored and hashed.
  const nlohmann::json& definition() const { return definition_; }
  /// SHA-256 of the canonical definition.
  const std::string& hash() const { return hash_; }
  /// The resolved base job.
  const nlohmann::json& base() const { return base_; }
  /// Axes in column order (the implicit "analysis" axis first when "analyses" is given).
  const std::vector<Axis>& axes() const { return axes_; }
  /// Output columns in order.
  const std::vector<StudyOutput>& outputs() const { return outputs_; }

  /// Number of points of the full product (excluded points included).
  std::uint64_t product_size() const { return product_size_; }

  /// True if point `index` is excluded by an "exclude" entry.
  bool excluded(std::uint64_t index) const;

  /// label -> value of point `index`.
  nlohmann::json axis_values(std::uint64_t index) const;

  /// The job spec of point `index`: the base with every axis value set at its path (missing
  /// parent objects are created). Throws std::runtime_error if a path cannot be set.
  nlohmann::json spec(std::uint64_t index) const;

  /// Index, axis values and spec of point `index`.
  StudyPoint point(std::uint64_t index) const;

  /// "label=value, label=value" of point `index`, for messages.
  std::string describe(std::uint64_t index) const;

 private:
  struct Condition {
    std::size_t axis = 0;
    std::string op;  ///< "eq", "ne", "lt", "le", "gt", "ge", "in"
    nlohmann::json operand;
  };
  struct ExcludeRule {
    std::vector<Condition> conditions;  ///< all must hold
  };
  struct Group {
    std::vector<std::size_t> axes;
    std::uint64_t size = 0;
    std::uint64_t stride = 1;
  };

  std::size_t value_index(std::size_t axis, std::uint64_t index) const;
  static bool holds(const Condition& c, const nlohmann::json& value);

  std::string name_;
  std::string description_;
  nlohmann::json definition_;
  std::string hash_;
  nlohmann::json base_;
  std::vector<Axis> axes_;
  std::vector<std::size_t> group_of_axis_;
  std::vector<Group> groups_;
  std::vector<ExcludeRule> excludes_;
  std::vector<StudyOutput> outputs_;
  std::vector<nlohmann::json::json_pointer> pointers_;
  std::uint64_t product_size_ = 1;
};

}  // namespace rotorsweep::sched
