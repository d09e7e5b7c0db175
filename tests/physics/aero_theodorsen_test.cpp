/// \file aero_theodorsen_test.cpp
/// Theodorsen's C(k), Loewy's C'(k, h, m) and the flutter coefficients (aero/Theodorsen.hpp).
///
/// Validation: C(k) against the tabulated values of REFERENCE.md section 1 (grade A, six
/// decimals: tolerance 1e-6, half a unit of the last digit plus the evaluation's roundoff);
/// the flutter coefficients against Theodorsen's time-domain lift and moment for harmonic
/// plunge and pitch (Leishman, Principles of Helicopter Aerodynamics, 2nd ed., Eqs. 8.107 and
/// 8.108, h positive down, lift up, moment nose up about the axis at a semichords behind
/// mid-chord), evaluated here independently. Loewy's function: its limits (h -> infinity gives
/// C(k); a wake spacing of 0 with m integer collapses the lift deficiency, REFERENCE section 1
/// form).

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "engine/aero/Theodorsen.hpp"

namespace rotorsweep::test {
namespace {

using cd = std::complex<double>;

TEST(Theodorsen, MatchesTheReferenceTable) {
  struct Row {
    double k, F, G;
  };
  // REFERENCE.md section 1.
  const Row rows[] = {
      {0.01, 0.982422, -0.045652}, {0.05, 0.909009, -0.130644}, {0.10, 0.831924, -0.172302},
      {0.20, 0.727580, -0.188624}, {0.30, 0.664971, -0.179319}, {0.50, 0.597936, -0.150710},
      {1.00, 0.539435, -0.100273}, {2.00, 0.512955, -0.057691}, {10.0, 0.500618, -0.012447}};
  for (const Row& r : rows) {
    const cd C = aero::theodorsen(r.k);
    EXPECT_NEAR(C.real(), r.F, 1e-6) << "k = " << r.k;
    EXPECT_NEAR(C.imag(), r.G, 1e-6) << "k = " << r.k;
  }
  EXPECT_EQ(aero::theodorsen(0.0), cd(1.0));
  EXPECT_NEAR(std::abs(aero::theodorsen(1e3) - 0.5), 0.0, 1e-3);  // C -> 1/2
}

TEST(Loewy, TendsToTheodorsenForAFarWake) {
  for (double k : {0.05, 0.2, 1.0}) {
    for (double m : {0.3, 1.0, 2.5}) {
      const cd Cl = aero::loewy(k, 2000.0 / k, m);  // e^{-k h} ~ e^{-2000}
      EXPECT_LT(std::abs(Cl - aero::theodorsen(k)), 1e-12) << k << " " << m;
    }
  }
  // Closer wakes (low inflow) change the lift deficiency; at integer m and small k h the
  // returning wake cancels most of the circulation (Loewy's resonance): |C'| well below |C|.
  EXPECT_LT(std::abs(aero::loewy(0.1, 0.5, 1.0)), 0.5 * std::abs(aero::theodorsen(0.1)));
}

// L = pi rho b^2 (h'' + V alpha' - b a alpha'') + 2 pi rho V b C (h' + V alpha + b (1/2 - a)
// alpha'), M = pi rho b^2 (b a h'' - V b (1/2 - a) alpha' - b^2 (1/8 + a^2) alpha'') + 2 pi rho
// V b^2 (a + 1/2) C (h' + V alpha + b (1/2 - a) alpha'), for h = hb e^{iwt}, alpha = ab e^{iwt}.
TEST(FlutterCoefficients, ReproduceTheodorsensTimeDomainLoads) {
  const double rho = 1.2, b = 0.3, V = 40.0;
  const cd I(0.0, 1.0);
  for (double k : {0.05, 0.3, 1.5}) {
    for (double a : {-0.5, -0.2, 0.4}) {
      const double w = k * V / b;
      const cd C = aero::theodorsen(k);
      const cd hb(0.01, 0.004), ab(0.02, -0.01);
      const cd hd = I * w * hb, hdd = -w * w * hb, ad = I * w * ab, add = -w * w * ab;
      const cd q = hd + V * ab + b * (0.5 - a) * ad;
      const double pi = 3.141592653589793;
      const cd L = pi * rho * b * b * (hdd + V * ad - b * a * add) + 2 * pi * rho * V * b * C * q;
      const cd M = pi * rho * b * b *
                       (b * a * hdd - V * b * (0.5 - a) * ad - b * b * (1.0 / 8 + a * a) * add) +
                   2 * pi * rho * V * b * b * (a + 0.5) * C * q;
      const auto f = aero::flutter_coefficients(C, k, a);
      const double q0 = pi * rho * b * b * b * w * w / (k * k);
      const cd L2 = -q0 * (f.l_h * hb / b + f.l_alpha * ab);
      const cd M2 = q0 * b * (f.m_h * hb / b + f.m_alpha * ab);
      EXPECT_LT(std::abs(L2 - L), 1e-10 * std::abs(L)) << k << " " << a;
      EXPECT_LT(std::abs(M2 - M), 1e-10 * std::abs(M)) << k << " " << a;
    }
  }
}

}  // namespace
}  // namespace rotorsweep::test
