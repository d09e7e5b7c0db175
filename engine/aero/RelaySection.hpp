#pragma once
/// \file RelaySection.hpp
/// A verification section model with switching events (not a physical model): a hysteresis
/// relay on the quasi-steady angle of attack alpha with one state per station, the lift
/// factor f, and one discrete mode per station (0 attached, 1 separated):
///   f' = (F_mode - f) / tau,   F_0 = 1, F_1 = separated,
///   loads: the quasi-steady loads at the circulatory angle f alpha.
/// Events per station: g_0 = alpha - alpha_on (rising only: mode 0 -> 1) and g_1 = alpha -
/// alpha_off (falling only: mode 1 -> 0), alpha_off < alpha_on. With prescribed kinematics
/// (blade coordinates held) the switching azimuths and the periodic f are known in closed
/// form, so the event plumbing from the sections through the rotor to CVODE, shooting and
/// Floquet is tested against them (tests/physics/events_rotor_test.cpp). Only C++ code
/// builds it (RotorConfig::relay); the job schema does not name it.

#include "engine/aero/QuasiSteady.hpp"
#include "engine/aero/RelayParams.hpp"
#include "engine/core/OdeSystem.hpp"

namespace rotorsweep::aero {

class RelaySection {
 public:
  RelaySection(const QuasiSteady& base, const RelayParams& p) : base_(base), p_(p) {}

  int num_states() const { return 1; }
  StateInfo state_info(int /*i*/) const {
    StateInfo s;
    s.name = "lift_factor";
    s.dof = "aero";
    s.unit = "1";
    s.scale = 1.0;
    s.component = "aero";
    return s;
  }
  int num_events() const { return 2; }
  int event_direction(int i) const { return i == 0 ? +1 : -1; }
  /// g_0 = alpha - alpha_on, g_1 = alpha - alpha_off (rad); drag-only stations never switch.
  void events(const structure::PointKinematics& k, const Eigen::Vector3d& air, bool lifting,
              const double* /*s*/, int /*mode*/, double* g) const {
    const double a = lifting ? base_.angle_of_attack(k, air) : 0.0;
    g[0] = lifting ? a - p_.alpha_on : -1.0;
    g[1] = lifting ? a - p_.alpha_off : 1.0;
  }
  /// The mode after the triggered events (triggered[i] = +1 rose, -1 fell, 0 not).
  int on_event(const structure::PointKinematics&, const Eigen::Vector3d&, bool, double*, int mode,
               const int* triggered) const {
    if (triggered[0] == +1) mode = 1;
    if (triggered[1] == -1) mode = 0;
    return mode;
  }
  /// Separated above alpha_on, attached below (inside the hysteresis band: attached).
  int initial_mode(const structure::PointKinematics& k, const Eigen::Vector3d& air, bool lifting,
                   const double* /*s*/) const {
    return lifting && base_.angle_of_attack(k, air) >= p_.alpha_on ? 1 : 0;
  }
  SectionLoads loads(const structure::PointKinematics& k, const Eigen::Vector3d& air, bool lifting,
                     const double* s, int /*mode*/) const {
    return base_.loads(k, air, lifting, s[0] * base_.angle_of_attack(k, air));
  }
  void derivative(const structure::PointKinematics&, const Eigen::Vector3d&, bool lifting,
                  const double* s, int mode, double* sdot) const {
    const double target = !lifting || mode == 0 ? 1.0 : p_.separated;
    sdot[0] = (target - s[0]) / p_.tau;
  }
  void steady_state(const structure::PointKinematics&, const Eigen::Vector3d&, bool,
                    double* s) const {
    s[0] = 1.0;
  }
  const RelayParams& params() const { return p_; }

 private:
  QuasiSteady base_;
  RelayParams p_;
};

}  // namespace rotorsweep::aero
