#pragma once
/// \file LeishmanBeddoes.hpp
/// The Leishman-Beddoes dynamic-stall model of one 2-D section (Leishman and Beddoes, "A
/// semi-empirical model for dynamic stall", JAHS 34(3), 1989), in continuous-time state form
/// (after Leishman and Nguyen, AIAA J. 28(5), 1990) so that CVODE integrates it, with events
/// at its switches. Time is s = 2 V t / c (semichords travelled, constant V and Mach M);
/// beta = sqrt(1 - M^2), C_Na = 2 pi / beta unless given.
///
/// Eight states:
///   x1, x2   circulatory lags, x_i' = b_i beta^2 (A_i alpha_q - x_i); alpha_q = alpha + w +
///            alpha' (3/4-chord angle, pitch about the quarter chord, w = plunge velocity / V
///            positive down); effective angle alpha_E = (1 - A1 - A2) alpha_q + x1 + x2, so a
///            step in alpha_q gives C_N^C = C_Na (alpha_E - alpha0) with the indicial function
///            1 - A1 e^{-b1 beta^2 s} - A2 e^{-b2 beta^2 s};
///   x3, x4   impulsive lags of alpha + w and q = 2 alpha' with time constants 2 M K_alpha and
///            2 M K_q (K_alpha T_I, K_q T_I in semichords, T_I = c / a):
///            C_N^I = (4 / M)(alpha + w - x3) + (1 / M)(q - x4), the paper's indicial
///            impulsive functions (exponential decay from 4 / M and 1 / M);
///   x5       C_N', the potential C_N^C + C_N^I lagged by Tp (leading-edge pressure);
///   x6       f'', the Kirchhoff separation point f(alpha_f), alpha_f = x5 / C_Na + alpha0,
///            lagged by Tf (halved after the vortex has passed the trailing edge),
///            f = 1 - 0.3 e^{(|a| - alpha1) / S1} below alpha1, 0.04 + 0.66 e^{(alpha1 - |a|) / S2}
///            above;
///   x7       vortex lift C_N^v: x7' = [feeding] dC_v/ds - x7 / Tv (Tv / 2 once the vortex
///            has left the chord), C_v = C_N^C (1 - K_N), K_N = (1 + sqrt f'')^2 / 4;
///   x8       tau_v, the vortex clock (semichords since C_N' reached CN1).
/// Loads: C_N = C_Na K_N (alpha_E - alpha0) + C_N^I + x7; C_C = eta C_Na alpha_E^2 sqrt f'';
/// C_M = cm0 + [K0 + K1 (1 - f'') + K2 sin(pi f''^2)] C_N^C - x_cp C_N^v + C_M^I, x_cp =
/// (1 - cos(pi tau_v / Tvl)) / 4 while the vortex travels (1/2 after), C_M^I = -C_N^I_alpha
/// / 4 - (7 / 12 M)(q - x4) (the paper's impulsive moment with the normal force's lags: a
/// simplification); C_L = C_N cos alpha + C_C sin alpha, C_D = C_N sin alpha - C_C cos alpha
/// + cd0. Static limit: C_N = C_Na ((1 + sqrt f(alpha)) / 2)^2 (alpha - alpha0).
///
/// Discrete mode: 0 no leading-edge vortex, 1 vortex feeding and convecting (tau_v < Tvl),
/// 2 vortex past the trailing edge. Events: g_0 = |C_N'| - CN1 (rising: 0 -> 1 and tau_v = 0;
/// falling: -> 0), g_1 = tau_v - Tvl in mode 1 (rising: -> 2; -1 in the other modes). Not
/// modelled: secondary vortex shedding, the Tf changes at reattachment, compressibility of the
/// lags beyond beta^2, Df (the continuous form has no deficiency function for f').

#include <array>

#include "engine/aero/LeishmanBeddoesParams.hpp"

namespace rotorsweep::aero {

/// Prescribed section motion at one instant, per semichord time s.
struct SectionMotion {
  double alpha = 0.0;    ///< pitch angle, rad
  double dalpha = 0.0;   ///< d alpha / ds
  double ddalpha = 0.0;  ///< d^2 alpha / ds^2
  double w = 0.0;        ///< plunge velocity over V (positive down), rad
  double dw = 0.0;       ///< dw / ds
};

/// Section force and moment coefficients (moment about the quarter chord, nose up).
struct SectionCoefficients {
  double Cn = 0.0, Cc = 0.0, Cl = 0.0, Cd = 0.0, Cm = 0.0;
};

class LeishmanBeddoes {
 public:
  static constexpr int kStates = 8;
  static constexpr int kEvents = 2;
  using State = std::array<double, kStates>;

  explicit LeishmanBeddoes(const LeishmanBeddoesParams& p);

  int num_states() const { return kStates; }
  int num_events() const { return kEvents; }
  int event_direction(int i) const { return i == 0 ? 0 : +1; }

  /// s' (per semichord).
  void derivative(const SectionMotion& m, const double* x, int mode, double* xdot) const;
  SectionCoefficients loads(const SectionMotion& m, const double* x, int mode) const;
  void events(const SectionMotion& m, const double* x, int mode, double* g) const;
  /// The mode after the triggered events; resets tau_v when a vortex starts.
  int on_event(const SectionMotion& m, double* x, int mode, const int* triggered) const;
  /// The state at rest at a constant angle (no vortex) and its mode.
  void steady_state(double alpha, double* x) const;
  int initial_mode(const double* x) const;

  /// Kirchhoff separation point f(alpha) of the static curve.
  double separation(double alpha) const;
  /// The static normal force C_Na ((1 + sqrt f)/2)^2 (alpha - alpha0).
  double static_normal(double alpha) const;
  /// The attached indicial (circulatory) response to a unit step of alpha_q at s = 0:
  /// 1 - A1 e^{-b1 beta^2 s} - A2 e^{-b2 beta^2 s}.
  double circulatory_indicial(double s) const;
  /// The impulsive indicial response to a unit step of alpha: (4 / M) e^{-s / (2 M K_alpha)}.
  double impulsive_indicial(double s) const;
  double lift_slope() const { return cna_; }
  const LeishmanBeddoesParams& params() const { return p_; }

 private:
  LeishmanBeddoesParams p_;
  double beta2_, cna_, t_alpha_, t_q_;
};

}  // namespace rotorsweep::aero
