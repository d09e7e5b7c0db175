#pragma once
/// \file OdeSystem.hpp
/// The first-order system x' = f(psi, x) that every analysis works on.

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <utility>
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

/// A StateInfo from its first five fields (the others default).
inline StateInfo make_state_info(std::string name, std::string dof, bool is_rate, int blade,
                                 double scale) {
  StateInfo s;
  s.name = std::move(name);
  s.dof = std::move(dof);
  s.is_rate = is_rate;
  s.blade = blade;
  s.scale = scale;
  return s;
}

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

  /// \name Switching events (CVODE root finding)
  /// A system with switching behaviour (a stall model that changes branch, a relay, an impact)
  /// declares event functions g_i(psi, x); the integrator locates each azimuth where one changes
  /// sign, stops there, calls on_event() and, when that changed the state or the mode, restarts
  /// CVODE from the new state, so that no step straddles a discontinuity of the right-hand side.
  ///
  /// **Discrete mode.** The branch a switching system is on (e.g. attached or separated flow at
  /// each station) is state that neither x nor the integrator holds: the system keeps it as a
  /// small integer vector, exposed by mode() / set_mode(). on_event() changes it; rhs() and
  /// events() read it. An integrate call leaves the system in the mode reached at its end, so
  /// consecutive calls continue one trajectory. A caller that re-runs a trajectory (a shooting
  /// iteration, a Jacobian column, a determinism check) saves mode() with the initial state
  /// and calls set_mode() before each run: the same (psi0, x0, mode) then gives the same bytes.
  /// clone() copies the mode with the rest of the system.
  /// @{

  /// Number of event functions (fixed for the lifetime of the instance); 0 (the default) for a
  /// smooth system, which then never sees events() or on_event().
  virtual int num_events() const { return 0; }

  /// Which sign changes of event i stop the integration, in the direction of integration:
  /// +1 rising only (g_i from negative to positive), -1 falling only, 0 both (the default).
  /// A filtered crossing is not located at all (no stop, no restart).
  virtual int event_direction(int /*i*/) const { return 0; }

  /// Fills g (preallocated with num_events() entries) with the event functions at (psi, x)
  /// under the current mode; units are the system's own (an event is g_i = 0). Returns 0 on
  /// success, nonzero for a failure (the integrate call throws PhysicsError). Called from a C
  /// callback: never throws (an exception is caught and reported as a failure).
  virtual int events(double /*psi*/, const Eigen::VectorXd& /*x*/, Eigen::VectorXd& /*g*/) {
    return 0;
  }

  /// Called at the azimuth psi (rad) of a located event, with x the state there. `triggered`
  /// has num_events() entries: +1 where g_i rose through zero, -1 where it fell (in the
  /// direction of integration), 0 for the others; several may be set at once. May change the
  /// mode and modify x in place (e.g. an impact reverses a velocity); returns whether x was
  /// changed. The integrator restarts CVODE from (psi, x) when x or mode() changed (a new mode
  /// changes the right-hand side); when neither did (a monitoring event) it goes on with its
  /// step history, as it would have without the event. Called outside CVODE: an exception
  /// propagates to the caller of integrate.
  virtual bool on_event(double /*psi*/, Eigen::VectorXd& /*x*/,
                        const std::vector<int>& /*triggered*/) {
    return false;
  }

  /// The discrete mode (empty, the default, for a system without one). Every discrete state
  /// that rhs() or events() read must be in it: the integrator compares it before and after
  /// on_event() to decide whether to restart.
  virtual std::vector<int> mode() const { return {}; }

  /// Sets the discrete mode to one returned by mode() (ignored by a system without one).
  virtual void set_mode(const std::vector<int>& /*m*/) {}
  /// @}

  /// Number of rhs() calls made on this instance since construction.
  long rhs_count() const { return rhs_count_; }

 protected:
  long rhs_count_ = 0;
};

}  // namespace rotorsweep
