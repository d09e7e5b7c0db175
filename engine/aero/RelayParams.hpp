#pragma once
/// \file RelayParams.hpp
/// Parameters of the verification section model aero::RelaySection (built from C++ only).

namespace rotorsweep::aero {

/// Hysteresis relay on the quasi-steady angle of attack (RelaySection.hpp). Enabled by
/// tau > 0.
struct RelayParams {
  double alpha_on = 0.0;   ///< rad: attached -> separated where alpha rises through it
  double alpha_off = 0.0;  ///< rad, < alpha_on: separated -> attached where alpha falls through it
  double separated = 0.5;  ///< F_1, the lift factor the state relaxes to when separated
  double tau = 0.0;        ///< relaxation time constant of the lift factor, rad of azimuth
};

}  // namespace rotorsweep::aero
