#pragma once
/// \file OdeSystem.hpp
/// The first-order system x' = f(psi, x) that every analysis works on.

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

namespace rotorsweep {

/// What a state is, so that analyses can label modes by participation.
struct StateInfo {
  std::string name;      ///< e.g. "blade0.flap", "blade0.flap_rate", "inflow.nu0"
  std::string dof;       ///< family for labelling: "flap", "lag", "torsion", "axial", a mode
                         ///< label, "inflow", "aero"; empty for none
  bool is_rate = false;  ///< true for the velocity half of a second-order pair
  int blade = -1;        ///< owning blade, -1 for rotor-level states (inflow)
  double scale = 1.0;    ///< typical magnitude: finite-difference steps are eps * scale
  std::string unit;      ///< unit of the state ("rad", "rad/rev", "1" ...); empty if unknown
  int station = -1;      ///< aerodynamic station of a section state, -1 otherwise
  /// Owning component: "blade", "aero" (section states) or "inflow"; empty for systems that
  /// are not rotors.
  std::string component;
};

/// A dynamic system in azimuth time psi = Omega t (rad). Implementations own immutable
/// parameters and their scratch workspace; an instance is used by one thread at a time, and
/// `clone()` gives an independent copy for another thread (OpenMP across monodromy columns).
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;

  /// Number of states.
  virtual int size() const = 0;

  /// Right-hand side. Returns 0 on success, > 0 for a recoverable failure (the integrator
  /// retries with a smaller step), < 0 for a fatal one. Never throws.
  virtual int rhs(double psi, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) = 0;

  /// Description of every state (size() entries).
  virtual const std::vector<StateInfo>& states() const = 0;

  /// Period of the coefficients in psi (2 pi for a rotor in forward flight); 0 when the
  /// coefficients are constant (hover, axial flight).
  virtual double period() const = 0;

  /// An independent copy with its own workspace.
  virtual std::unique_ptr<OdeSystem> clone() const = 0;

  /// Number of rhs() calls made on this instance since construction.
  long rhs_count() const { return rhs_count_; }

 protected:
  long rhs_count_ = 0;
};

}  // namespace rotorsweep
