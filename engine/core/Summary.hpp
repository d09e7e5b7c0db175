#pragma once
/// \file Summary.hpp
/// What every analysis reports about how it ended (stored with each result).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/core/Termination.hpp"

namespace rotorsweep {

/// Solver bookkeeping of one analysis. Wall time is provenance, not physics: it is emitted by
/// `to_json()` as `wall_s` and the store moves it out of the physics fields.
struct Summary {
  Termination termination = Termination::kOk;  ///< how it ended (Termination.hpp)
  std::string message;                         ///< human-readable detail of the termination
  int iterations = 0;                          ///< outer (Newton / trim) iterations
  long rhs_evaluations = 0;    ///< right-hand-side evaluations, all integrations together
  double residual_norm = 0.0;  ///< final residual (max norm), problem units
  double wall_s = 0.0;         ///< wall-clock seconds of the analysis
  /// What a user should know although the analysis ended "ok": an input that is not used, a
  /// fallback taken, a substitution made. Deterministic; a job's result carries them as its
  /// top-level "warnings" (not in to_json()).
  std::vector<std::string> warnings;

  /// Adds the counters (iterations, rhs evaluations) and warnings of a sub-analysis.
  void absorb(const Summary& other) {
    iterations += other.iterations;
    rhs_evaluations += other.rhs_evaluations;
    warnings.insert(warnings.end(), other.warnings.begin(), other.warnings.end());
  }

  nlohmann::json to_json() const {
    return {{"termination", to_string(termination)},
            {"message", message},
            {"iterations", iterations},
            {"rhs_evaluations", rhs_evaluations},
            {"residual_norm", residual_norm},
            {"wall_s", wall_s}};
  }
};

}  // namespace rotorsweep
