#pragma once
/// \file BudgetExceeded.hpp
/// The exception a solver throws when the work Budget of its analysis is spent.

#include <string>

#include "engine/core/SpecError.hpp"

namespace rotorsweep {

/// Thrown when a Budget ends a solve: too many right-hand sides, the wall time spent, or a stop
/// request from another thread. A PhysicsError (the job fails with this message), distinguished
/// so that a solver can report termination "budget" or "cancelled" instead of a failure of the
/// physics. The message starts with "budget exceeded (<limit>)" naming the limit.
class BudgetExceeded : public PhysicsError {
 public:
  /// Which limit of the Budget was reached.
  enum class Limit {
    rhs,          ///< Budget::max_rhs right-hand-side evaluations
    wall_time,    ///< Budget::max_wall_s seconds since Budget::start
    stop_request  ///< Budget::cancel set
  };

  /// \param detail what was reached and where, e.g. "more than max_rhs = 1000 ... at psi = 2.1"
  BudgetExceeded(Limit limit, const std::string& detail)
      : PhysicsError(std::string("budget exceeded (") + name(limit) + "): " + detail),
        limit_(limit) {}

  Limit limit() const { return limit_; }

  /// "right-hand sides", "wall time" or "stop request".
  static const char* name(Limit limit) {
    switch (limit) {
      case Limit::rhs:
        return "right-hand sides";
      case Limit::wall_time:
        return "wall time";
      case Limit::stop_request:
        return "stop request";
    }
    return "unknown";
  }

 private:
  Limit limit_;
};

}  // namespace rotorsweep
