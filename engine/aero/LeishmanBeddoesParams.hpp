#pragma once
/// \file LeishmanBeddoesParams.hpp
/// Constants of the Leishman-Beddoes dynamic-stall model (LeishmanBeddoes.hpp).

namespace rotorsweep::aero {

/// One Mach number's constants (Leishman and Beddoes, JAHS 34(3), 1989, Table 1; angles in
/// rad, time constants in semichords travelled, s = 2 V t / c).
struct LeishmanBeddoesParams {
  double mach = 0.3;
  double A1 = 0.3, A2 = 0.7, b1 = 0.14, b2 = 0.53;  ///< circulatory indicial constants
  double alpha0 = 0.17 * 0.017453292519943295;      ///< zero-lift angle, rad
  double cm0 = -0.0037, cd0 = 0.005;
  double lift_slope = 0.0;                       ///< C_N_alpha per rad; 0: 2 pi / sqrt(1 - M^2)
  double alpha1 = 15.25 * 0.017453292519943295;  ///< f = 0.7 break angle, rad
  double S1 = 3.0 * 0.017453292519943295, S2 = 2.3 * 0.017453292519943295;  ///< rad
  double K0 = 0.0025, K1 = -0.135, K2 = 0.04;
  double CN1 = 1.45;  ///< critical C_N' for leading-edge vortex shedding
  double Tp = 1.7, Tf = 3.0, Tv = 6.0, Tvl = 7.0;
  double eta = 0.965;  ///< chord-force recovery factor
  double Df = 8.0;     ///< (kept for the table; the continuous form does not use it)
};

/// The NACA 0012 constants of REFERENCE.md section 5 (the paper's Table 1 as transcribed,
/// trust grade B) at Mach number M, linearly interpolated between the tabulated M = 0.3,
/// 0.4, 0.5, 0.6, 0.7, 0.75, 0.8 and held at the end rows outside them.
LeishmanBeddoesParams naca0012_leishman_beddoes(double mach);

}  // namespace rotorsweep::aero
