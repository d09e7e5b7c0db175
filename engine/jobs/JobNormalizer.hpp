#pragma once
/// \file JobNormalizer.hpp
/// Validation and normalization of job specs for one thread, with a memory of the rigid blades
/// it has sized, so that a sweep sizes the springs of each distinct blade once.

#include <cstddef>
#include <nlohmann/json.hpp>
#include <unordered_set>

#include "engine/jobs/SchemaMemberMemo.hpp"
#include "engine/structure/RigidBladeParams.hpp"

namespace rotorsweep::jobs {

/// What normalize_job() and validate_job() do, for a stream of specs on one thread. The
/// spring sizing of a rigid blade (the RigidBlade constructor, which throws SpecError when a
/// target frequency cannot be met) depends only on the blade's parameters: a spec whose blade
/// equals one already sized without error is not sized again (up to kMaxRemembered blades;
/// the memory starts afresh when full). The schema check remembers each top-level member last
/// seen valid (SchemaMemberMemo). Results are identical to normalize_job().
/// Not thread-safe: give each planning worker its own.
class JobNormalizer {
 public:
  /// normalize_job(spec): schema check, defaults, semantic checks; the defaulted spec.
  nlohmann::json normalize(const nlohmann::json& spec);
  /// normalize(spec), the defaults merged into `spec` itself (no copy of it).
  nlohmann::json normalize(nlohmann::json&& spec);
  /// validate_job(spec): the same checks, no result.
  void validate(const nlohmann::json& spec);

 private:
  void check_defaulted(const nlohmann::json& defaulted);

  /// Hash of the fields that sweeps vary most (equality compares every field).
  struct BladeHash {
    std::size_t operator()(const structure::RigidBladeParams& p) const;
  };
  static constexpr std::size_t kMaxRemembered = 4096;  ///< blades (about 150 bytes each)
  std::unordered_set<structure::RigidBladeParams, BladeHash> sized_;  ///< sized without error
  SchemaMemberMemo schema_memo_;  ///< members last seen valid against the job schema
};

}  // namespace rotorsweep::jobs
