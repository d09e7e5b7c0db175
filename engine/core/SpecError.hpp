#pragma once
/// \file SpecError.hpp
/// Error in a job spec, qualified by the JSON pointer of the offending field.

#include <stdexcept>
#include <string>

namespace rotorsweep {

/// Thrown at the engine boundary for invalid input; never from inside a solver callback.
class SpecError : public std::runtime_error {
 public:
  /// \param pointer JSON pointer of the field, e.g. "/rotor/blade/flap_frequency_per_rev"
  /// \param what_expected what was expected there, e.g. "a number > 0"
  SpecError(std::string pointer, const std::string& what_expected)
      : std::runtime_error((pointer.empty() ? std::string("/") : pointer) + ": " + what_expected),
        pointer_(std::move(pointer)) {}
  const std::string& pointer() const { return pointer_; }

 private:
  std::string pointer_;
};

/// Thrown when a physics solve fails (no convergence, integrator failure): the job is stored
/// as failed with this message; other jobs go on.
class PhysicsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace rotorsweep
