#pragma once
/// \file SunContext.hpp
/// RAII owner of one SUNDIALS context (SUNDIALS >= 6 requires one per solver object family).

#include <sundials/sundials_context.h>

namespace rotorsweep {

/// Owns a `SUNContext` (SUNContext_Create / SUNContext_Free). Every SUNDIALS object that a
/// solver creates (vectors, matrices, linear and nonlinear solvers, integrator memory) is tied to
/// the context it was created with, so each solver object owns its own context and no context is
/// ever shared between threads. Non-copyable; movable (a moved-from object holds no context).
class SunContext {
 public:
  /// Creates a context without MPI communicator. Throws std::runtime_error if SUNDIALS fails.
  SunContext();
  ~SunContext();

  SunContext(const SunContext&) = delete;
  SunContext& operator=(const SunContext&) = delete;
  SunContext(SunContext&& other) noexcept;
  SunContext& operator=(SunContext&& other) noexcept;

  /// The raw context, for SUNDIALS constructors; nullptr after a move.
  SUNContext get() const { return ctx_; }

 private:
  void reset() noexcept;
  SUNContext ctx_ = nullptr;
};

}  // namespace rotorsweep
