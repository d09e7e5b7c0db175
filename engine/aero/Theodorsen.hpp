#pragma once
/// \file Theodorsen.hpp
/// Frequency-domain thin-airfoil theory for harmonic motion (time factor e^{i omega t},
/// reduced frequency k = omega b / V, b the semichord):
///
///   Theodorsen's lift deficiency C(k) = H1(k) / (H1(k) + i H0(k)), H_n = J_n - i Y_n the
///   Hankel functions of the second kind (Theodorsen, NACA Report 496, 1935);
///   Loewy's C'(k, h, m) = [H1 + 2 J1 W] / [H1 + i H0 + 2 (J1 + i J0) W],
///   W = 1 / (e^{k h} e^{i 2 pi m} - 1), h the wake spacing in semichords, m = omega / Omega
///   (Loewy, J. Aero. Sci. 24, 1957; REFERENCE.md section 1); C' -> C as h -> infinity;
///   the flutter coefficients L_h, L_alpha, M_h, M_alpha and l_h, l_alpha, m_h, m_alpha of
///   seed 001 Eqs. 2-6 and 15-18 (Smilg and Wasserman's form):
///     L_h = 1 - 2 i C / k,  L_alpha = 1/2 - i (1 + 2 C) / k - 2 C / k^2,
///     M_h = 1/2,            M_alpha = 3/8 - i / k,
///     l_h = k^2 L_h,  l_alpha = k^2 [L_alpha - (1/2 + a) L_h],
///     m_h = k^2 [M_h - (1/2 + a) L_h],
///     m_alpha = k^2 [M_alpha - (1/2 + a) (L_alpha + M_h) + (1/2 + a)^2 L_h],
///   with h the plunge positive down and alpha nose up, a the elastic axis behind mid-chord
///   in semichords; lift L = -pi rho b^3 omega^2 [L_h h / b + (L_alpha - (1/2 + a) L_h)
///   alpha] (positive up) and moment about the axis M = pi rho b^4 omega^2 [...]: identical to
///   Theodorsen's time-domain lift and moment (tested). The seed's OCR text prints the lift
///   coefficients with the opposite overall sign (its h and L are positive the other way) and
///   3/6 for 3/8; the forms here are those of Bisplinghoff, Ashley and Halfman (1955) ch. 5.

#include <complex>

namespace rotorsweep::aero {

/// Theodorsen's C(k) for k > 0 (k = 0 returns 1).
std::complex<double> theodorsen(double k);

/// Loewy's C'(k, h, m): h wake spacing in semichords (> 0), m = omega / Omega. k > 0.
std::complex<double> loewy(double k, double h, double m);

/// Complex flutter coefficients of one section (Theodorsen.hpp).
struct FlutterCoefficients {
  std::complex<double> l_h, l_alpha, m_h, m_alpha;
};

/// The coefficients for lift deficiency `C` (Theodorsen's or Loewy's) at reduced frequency
/// k > 0 and axis position a (semichords behind mid-chord).
FlutterCoefficients flutter_coefficients(std::complex<double> C, double k, double a);

}  // namespace rotorsweep::aero
