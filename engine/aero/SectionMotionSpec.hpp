#pragma once
/// \file SectionMotionSpec.hpp
/// Prescribed harmonic motion of a 2-D section (the `section` block of a section job).

#include <cmath>

#include "engine/aero/LeishmanBeddoes.hpp"

namespace rotorsweep::aero {

/// alpha = alpha0 + alpha1 sin(k s), h / b = plunge sin(k s) (h positive down), s = 2 V t / c
/// (semichords), k = omega b / V.
struct SectionMotionSpec {
  double mach = 0.3;
  double reduced_frequency = 0.1;  ///< k
  double alpha0 = 0.0;             ///< rad
  double alpha1 = 0.0;             ///< rad
  double plunge = 0.0;             ///< plunge amplitude over the semichord
  int cycles = 4;                  ///< cycles integrated; the last one is returned

  /// The motion at s.
  SectionMotion at(double s) const {
    const double k = reduced_frequency, sn = std::sin(k * s), cs = std::cos(k * s);
    SectionMotion m;
    m.alpha = alpha0 + alpha1 * sn;
    m.dalpha = alpha1 * k * cs;
    m.ddalpha = -alpha1 * k * k * sn;
    m.w = plunge * k * cs;
    m.dw = -plunge * k * k * sn;
    return m;
  }
  /// One cycle in s.
  double period() const { return 2.0 * 3.141592653589793 / reduced_frequency; }
};

}  // namespace rotorsweep::aero
