#pragma once
/// \file Explain.hpp
/// Why a point would (re)compute: its key is not in the store. For each such point, the
/// nearest stored ok job of the same kind and the JSON paths where the specs differ; and, if
/// the very same spec is stored under another model version, that (the key changed because
/// the physics model did).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "scheduler/SpecDifference.hpp"
#include "scheduler/Sweep.hpp"

namespace rotorsweep::sched {

/// The explanation of one point that is not cached ok.
struct PointExplanation {
  std::uint64_t point = 0;
  std::string description;  ///< "label=value, ..."
  std::string key;
  std::string state;        ///< "new", "failed", "timeout"
  std::string error;        ///< stored error (failed / timeout)
  std::string nearest_key;  ///< "" if the store has no ok job of this kind
  std::string nearest_model_version;
  std::vector<SpecDifference> differences;  ///< nearest spec -> this spec
  std::string same_spec_key;                ///< same spec stored under another model version
  std::string same_spec_model_version;
};

/// The plan of a study plus explanations of its first `max_points` points that miss.
struct StudyExplanation {
  SweepPlan plan;
  std::vector<PointExplanation> points;
};

/// Plans `study` against `db_path` (read-only; nothing is written) and explains up to
/// `max_points` missing or failed points, searching the `max_candidates` most recently
/// updated ok jobs of the same kind for the nearest one.
StudyExplanation explain_study(const Sweep& sweep, const JobKindRegistry& kinds, const Study& study,
                               const std::string& db_path, std::size_t max_points = 5,
                               std::size_t max_candidates = 5000);

}  // namespace rotorsweep::sched
