#pragma once
/// \file StudyPoint.hpp
/// One point of an expanded study.

#include <cstdint>
#include <nlohmann/json.hpp>

namespace rotorsweep::sched {

/// A point: its index in the full product, its axis values and its job spec.
struct StudyPoint {
  std::uint64_t index = 0;  ///< index in the product (before excludes)
  nlohmann::json axis_values = nlohmann::json::object();  ///< label -> value
  nlohmann::json spec;                                    ///< base with the axis values set
};

}  // namespace rotorsweep::sched
