#pragma once
/// \file SpecDifference.hpp
/// Leaf-by-leaf differences between two JSON documents (job specs, study definitions), by
/// JSON pointer, for messages of the form "/path: old -> new".

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace rotorsweep::sched {

/// One differing leaf (or array of different length) between two documents.
struct SpecDifference {
  std::string pointer;                 ///< JSON pointer, e.g. "/condition/advance_ratio"
  std::optional<nlohmann::json> from;  ///< value in the old document (absent: nullopt)
  std::optional<nlohmann::json> to;    ///< value in the new document (absent: nullopt)
};

/// Leaf-by-leaf differences; numbers compare by value (1 == 1.0).
std::vector<SpecDifference> spec_differences(const nlohmann::json& from, const nlohmann::json& to);

/// "/path: old -> new" ("(absent)" for a missing side).
std::string difference_text(const SpecDifference& d);

}  // namespace rotorsweep::sched
