#pragma once
/// \file Termination.hpp
/// How an analysis ended: the closed set of values of the result's `summary.termination`
/// (schemas/result.schema.json lists the same strings; a test compares them).

#include <array>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

namespace rotorsweep {

/// Termination reason of an analysis (Summary::termination).
enum class Termination {
  kOk,             ///< "ok": converged to the requested tolerance
  kMaxIterations,  ///< "max_iterations": the iteration cap was reached before the tolerance
  kDiverged,       ///< "diverged": no step lowered the residual, even with a fresh Jacobian
  kSolverError,    ///< "solver_error": the nonlinear solver library stopped with an error
  kBudget,         ///< "budget": the right-hand-side or wall-time budget was exhausted
  kCancelled,      ///< "cancelled": a stop was requested (Budget::cancel)
  kFailed,         ///< "failed": a right-hand side or integration failed, or the job threw
};

/// Every value, in declaration order (for tests and documentation).
inline constexpr std::array<Termination, 7> kAllTerminations = {
    Termination::kOk,          Termination::kMaxIterations, Termination::kDiverged,
    Termination::kSolverError, Termination::kBudget,        Termination::kCancelled,
    Termination::kFailed};

/// The result-JSON string of `t` ("ok", "max_iterations", ...).
constexpr std::string_view to_string(Termination t) {
  switch (t) {
    case Termination::kOk:
      return "ok";
    case Termination::kMaxIterations:
      return "max_iterations";
    case Termination::kDiverged:
      return "diverged";
    case Termination::kSolverError:
      return "solver_error";
    case Termination::kBudget:
      return "budget";
    case Termination::kCancelled:
      return "cancelled";
    case Termination::kFailed:
      return "failed";
  }
  return "failed";
}

/// The value whose to_string() is `s`; nullopt for any other string.
constexpr std::optional<Termination> termination_from_string(std::string_view s) {
  for (Termination t : kAllTerminations)
    if (to_string(t) == s) return t;
  return std::nullopt;
}

/// Streams to_string(t) (messages and test output).
inline std::ostream& operator<<(std::ostream& os, Termination t) { return os << to_string(t); }

}  // namespace rotorsweep
