/// \file peters_he_matrices_test.cpp
/// Closed forms of the Peters-He generalized dynamic wake (inflow/PetersHeMatrices,
/// REFERENCE section 6).
///
/// Validation: state counts of the optimum truncation; the radial shape functions at
/// r = 0.7, the apparent masses K and the hover Gamma blocks against REFERENCE section 6
/// (typed to 6 digits: tolerance half a unit of the last digit); the shape functions against
/// the normalized associated Legendre functions Pbar_n^m(nu) / nu of the C++ library, their
/// orthonormality with the weight nu r dr, and the hover Gamma as the Galerkin integral
/// int nu^2 phi_j phi_n r dr of the axial-flow momentum balance w = Delta p / (2 V), all to
/// 1e-10 (quadrature here, independent of the closed forms).
/// The three-state truncation (M = 1) against Pitt-Peters (REFERENCE section 7) in physical
/// states: the same apparent masses; the static gains of this normalization differ from
/// Pitt-Peters' by the factors derived in the test (validation of the derivation).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "engine/inflow/PetersHeMatrices.hpp"
#include "engine/inflow/PittPetersInflow.hpp"

namespace rotorsweep::test {
namespace {

using namespace inflow;
constexpr double kPi = std::numbers::pi;

TEST(PetersHe, OptimumTruncationStateCounts) {
  const int M[] = {1, 2, 3, 4, 6, 8}, count[] = {3, 6, 10, 15, 28, 45};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(static_cast<int>(peters_he_terms(M[i]).size()), count[i]) << M[i];
    EXPECT_EQ(count[i], (M[i] + 1) * (M[i] + 2) / 2);
    for (const auto& t : peters_he_terms(M[i])) {
      EXPECT_EQ((t.n - t.m) % 2, 1);
      EXPECT_LE(t.n, M[i] + 1);
      EXPECT_TRUE(!t.sine || t.m >= 1);
    }
  }
}

TEST(PetersHe, ShapeFunctionsAndApparentMassAgainstReference) {
  struct V {
    int n, m;
    double v;
  };
  for (const V& c : {V{1, 0, 1.732051}, V{3, 0, -0.595294}, V{2, 1, 1.917029}, V{4, 1, 0.669143},
                     V{3, 2, 1.775194}, V{4, 3, 1.521912}})
    EXPECT_NEAR(peters_he_shape(c.n, c.m, 0.7), c.v, 5e-7) << c.n << "," << c.m;
  struct K {
    int m, n;
    double v;
  };
  for (const K& c :
       {K{0, 1, 0.63662}, K{0, 3, 0.28294}, K{1, 2, 0.42441}, K{2, 3, 0.33953}, K{3, 4, 0.29103}})
    EXPECT_NEAR(peters_he_K(c.n, c.m), c.v, 5e-6) << c.m << "," << c.n;
}

/// Gauss-Legendre nodes on [-1, 1] (Newton on P_n), for the quadratures of the tests.
void gauss(int n, std::vector<double>& x, std::vector<double>& w) {
  x.resize(n);
  w.resize(n);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    x[i] = z;
    w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
}

/// int_0^1 f(r) nu^k r dr with r = sin(t): int_0^{pi/2} f(sin t) cos^(k+1) t sin t dt.
template <class F>
double disk_integral(F f, int k) {
  std::vector<double> x, w;
  gauss(48, x, w);
  double s = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = 0.25 * kPi * (x[i] + 1.0);
    s += 0.25 * kPi * w[i] * f(std::sin(t)) * std::pow(std::cos(t), k + 1) * std::sin(t);
  }
  return s;
}

TEST(PetersHe, ShapeFunctionsAreNormalizedLegendreOverNuAndOrthonormal) {
  for (int m = 0; m <= 6; ++m) {
    for (int n = m + 1; n <= 9; n += 2) {
      // Pbar_n^m with int_0^1 Pbar^2 dnu = 1; std::assoc_legendre has no Condon-Shortley phase.
      double fac = 1.0;
      for (int k = n - m + 1; k <= n + m; ++k) fac *= k;
      const double norm = std::sqrt((2.0 * n + 1.0) / fac);
      for (double r : {0.1, 0.45, 0.7, 0.93}) {
        const double nu = std::sqrt(1.0 - r * r);
        const double legendre = norm * std::assoc_legendre(n, m, nu) / nu;
        EXPECT_NEAR(peters_he_shape(n, m, r), legendre, 1e-10 * std::max(1.0, std::abs(legendre)))
            << n << "," << m << " r " << r;
      }
      for (int j = m + 1; j <= 9; j += 2) {
        const double ip = disk_integral(
            [&](double r) { return peters_he_shape(j, m, r) * peters_he_shape(n, m, r); }, 1);
        EXPECT_NEAR(ip, j == n ? 1.0 : 0.0, 1e-10) << m << ": " << j << "," << n;
      }
    }
  }
}

TEST(PetersHe, HoverGammaBlocksAgainstReferenceAndGalerkinIntegral) {
  const double m0[3][3] = {
      {0.75, 0.190941, -0.029920}, {0.190941, 0.65625, 0.205663}, {-0.029920, 0.205663, 0.644531}};
  const int n0[3] = {1, 3, 5};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      EXPECT_NEAR(peters_he_Gamma(0, n0[a], 0, n0[b]), m0[a][b], 5e-7) << a << b;
  const int n1[3] = {2, 4, 6};
  const double d1[3] = {0.625, 0.632813, 0.634766};
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(peters_he_Gamma(1, n1[a], 1, n1[a]), d1[a], 5e-7);
  EXPECT_NEAR(peters_he_Gamma(1, 2, 1, 4), 0.191366, 5e-7);
  EXPECT_NEAR(peters_he_Gamma(1, 2, 1, 6), -0.033329, 5e-7);
  EXPECT_NEAR(peters_he_Gamma(1, 4, 1, 6), 0.204099, 5e-7);
  // Axial flow: Gamma_jn^mm = int nu^2 phi_j^m phi_n^m r dr, for every harmonic.
  for (int m = 0; m <= 5; ++m)
    for (int j = m + 1; j <= 9; j += 2)
      for (int n = m + 1; n <= 9; n += 2) {
        const double g = disk_integral(
            [&](double r) { return peters_he_shape(j, m, r) * peters_he_shape(n, m, r); }, 2);
        EXPECT_NEAR(peters_he_Gamma(m, j, m, n), g, 1e-10) << m << ": " << j << "," << n;
      }
  // The hover gain matrix is Gamma on the diagonal blocks, nothing between harmonics.
  const auto terms = peters_he_terms(4);
  const Eigen::MatrixXd L = peters_he_gain(terms, 0.0);
  for (std::size_t a = 0; a < terms.size(); ++a)
    for (std::size_t b = 0; b < terms.size(); ++b) {
      const bool same = terms[a].m == terms[b].m && terms[a].sine == terms[b].sine;
      EXPECT_NEAR(L(a, b),
                  same ? peters_he_Gamma(terms[a].m, terms[a].n, terms[b].m, terms[b].n) : 0.0,
                  1e-15);
    }
}

// M = 1 against Pitt-Peters (REFERENCE 7). Physical states: nu0 = phi_1^0 alpha_1^0 =
// sqrt(3) alpha_1^0 and nuc r = phi_2^1 alpha_2^1c with phi_2^1 = sqrt(15/2) r (likewise nus);
// forcing tau_1^0 = (sqrt(3) / 2) CT, tau_2^1c = sqrt(15/2) Fc with Fc = int L r cos psi in
// coefficient form (likewise Fs). Then K alpha' + V L^-1 alpha = tau / 2 reads
// M' nu' + V (G)^-1 nu = F with M' = diag(K / (c f)) and G = diag(c) L diag(f),
// c = (sqrt 3, sqrt 7.5, sqrt 7.5), f = (sqrt(3) / 4, sqrt(7.5) / 2, sqrt(7.5) / 2).
// Derived: M' is exactly Pitt-Peters' apparent mass; the static gains are (9/8) Pitt-Peters'
// for nu0 (the (0,1) pressure is elliptic and the Galerkin weight nu gives its nu-weighted
// mean) and (75/64) for the cyclic states, and the skew couplings are -+(3 pi / 8) X against
// Pitt-Peters' -+(15 pi / 64) X, with the same signs.
TEST(PetersHe, ThreeStateTruncationAgainstPittPeters) {
  const auto terms = peters_he_terms(1);  // (0,1)c, (1,2)c, (1,2)s
  ASSERT_EQ(terms.size(), 3u);
  const double s0 = std::sqrt(3.0), s1 = std::sqrt(7.5);
  EXPECT_NEAR(peters_he_shape(1, 0, 0.37), s0, 1e-14);
  EXPECT_NEAR(peters_he_shape(2, 1, 0.37), s1 * 0.37, 1e-14);
  const Eigen::Vector3d f(s0 / 4.0, s1 / 2.0, s1 / 2.0), c(s0, s1, s1);
  const Eigen::Matrix3d Mpp = PittPetersInflow::apparent_mass();  // order (0, s, c)
  EXPECT_NEAR(peters_he_K(1, 0) / (c(0) * f(0)), Mpp(0, 0), 1e-14);
  EXPECT_NEAR(peters_he_K(2, 1) / (c(1) * f(1)), Mpp(2, 2), 1e-14);
  EXPECT_NEAR(peters_he_K(2, 1) / (c(2) * f(2)), Mpp(1, 1), 1e-14);
  for (double X : {0.0, 0.3, 0.8}) {
    const Eigen::MatrixXd L = peters_he_gain(terms, X);
    const Eigen::Matrix3d G = c.asDiagonal() * L * f.asDiagonal();  // order (0, c, s)
    const Eigen::Matrix3d P = PittPetersInflow::gain(X);
    EXPECT_NEAR(G(0, 0), 9.0 / 8.0 * P(0, 0), 1e-14);
    EXPECT_NEAR(G(1, 1), 75.0 / 64.0 * P(2, 2), 1e-14);
    EXPECT_NEAR(G(2, 2), 75.0 / 64.0 * P(1, 1), 1e-14);
    EXPECT_NEAR(G(1, 0), 3.0 * kPi / 8.0 * X, 1e-14);
    EXPECT_NEAR(G(0, 1), -3.0 * kPi / 8.0 * X, 1e-14);
    EXPECT_NEAR(P(2, 0), 15.0 * kPi / 64.0 * X, 1e-14);
    EXPECT_NEAR(G(0, 2), 0.0, 1e-15);
    EXPECT_NEAR(G(2, 0), 0.0, 1e-15);
  }
}

}  // namespace
}  // namespace rotorsweep::test
