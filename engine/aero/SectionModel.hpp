#pragma once
/// \file SectionModel.hpp
/// The section-aerodynamics family: one alternative per model, all with the same members.
///
///   int num_states() const                     states per aerodynamic station (0: algebraic)
///   StateInfo state_info(int i) const          name, family "aero", unit, scale of state i
///   int num_events() const                     switching events (none yet; see CvodeIntegrator)
///   SectionLoads loads(kin, air, lifting, s)   loads from the station kinematics and states
///   void derivative(kin, air, lifting, s, sd)  s' of the station's states
///   void steady_state(kin, air, lifting, s)    states at rest for these kinematics (a guess)
///
/// kin is the station's structure::PointKinematics, air the air velocity at the station
/// (rotating-frame components, over Omega R), s a pointer to the station's num_states()
/// states in the rotor's state vector. The rotor visits the variant once per blade and runs
/// its station loop inside, so the calls in the loop are static.

#include <variant>

#include "engine/aero/LaggedQuasiSteady.hpp"
#include "engine/aero/QuasiSteady.hpp"

namespace rotorsweep::aero {

/// Quasi-steady strip theory seen through the section-model members (no states).
class QuasiSteadySection {
 public:
  explicit QuasiSteadySection(const QuasiSteady& qs) : qs_(qs) {}
  int num_states() const { return 0; }
  StateInfo state_info(int /*i*/) const { return {}; }
  int num_events() const { return 0; }
  SectionLoads loads(const structure::PointKinematics& k, const Eigen::Vector3d& air, bool lifting,
                     const double* /*s*/) const {
    return qs_.loads(k, air, lifting);
  }
  void derivative(const structure::PointKinematics&, const Eigen::Vector3d&, bool, const double*,
                  double*) const {}
  void steady_state(const structure::PointKinematics&, const Eigen::Vector3d&, bool,
                    double*) const {}
  const QuasiSteady& base() const { return qs_; }

 private:
  QuasiSteady qs_;
};

using SectionModel = std::variant<QuasiSteadySection, LaggedQuasiSteady>;

/// States per station of any section model.
inline int states_per_station(const SectionModel& m) {
  return std::visit([](const auto& s) { return s.num_states(); }, m);
}

}  // namespace rotorsweep::aero
