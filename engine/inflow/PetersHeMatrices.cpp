#include "engine/inflow/PetersHeMatrices.hpp"

#include <cmath>
#include <numbers>

namespace rotorsweep::inflow {

double double_factorial(int n) {
  double f = 1.0;
  for (int k = n; k > 1; k -= 2) f *= k;
  return f;
}

double peters_he_H(int n, int m) {
  return double_factorial(n + m - 1) * double_factorial(n - m - 1) /
         (double_factorial(n + m) * double_factorial(n - m));
}

double peters_he_shape(int n, int m, double r) {
  double sum = 0.0;
  for (int q = m; q <= n - 1; q += 2) {
    const double sign = ((q - m) / 2) % 2 == 0 ? 1.0 : -1.0;
    sum += std::pow(r, q) * sign * double_factorial(n + q) /
           (double_factorial(q - m) * double_factorial(q + m) * double_factorial(n - q - 1));
  }
  return std::sqrt((2.0 * n + 1.0) * peters_he_H(n, m)) * sum;
}

double peters_he_K(int n, int m) { return 2.0 / std::numbers::pi * peters_he_H(n, m); }

double peters_he_Gamma(int r, int j, int m, int n) {
  const double HH = std::sqrt(peters_he_H(n, m) * peters_he_H(j, r));
  if ((r + m) % 2 == 0) {
    const double sign = ((n + j - 2 * r) / 2) % 2 == 0 ? 1.0 : -1.0;
    const double d = (n - j) * (n - j) - 1.0;
    return sign * 2.0 * std::sqrt((2.0 * n + 1.0) * (2.0 * j + 1.0)) /
           (HH * (n + j) * (n + j + 2.0) * d);
  }
  if (std::abs(j - n) != 1) return 0.0;
  const double sgn = r > m ? 1.0 : -1.0;
  return sgn * std::numbers::pi / (2.0 * HH) / std::sqrt((2.0 * n + 1.0) * (2.0 * j + 1.0));
}

std::vector<WakeTerm> peters_he_terms(int M) {
  std::vector<WakeTerm> t;
  for (int m = 0; m <= M; ++m) {
    for (int n = m + 1; n <= M + 1; n += 2) t.push_back({m, n, false});
    if (m >= 1)
      for (int n = m + 1; n <= M + 1; n += 2) t.push_back({m, n, true});
  }
  return t;
}

Eigen::MatrixXd peters_he_gain(const std::vector<WakeTerm>& terms, double X) {
  const int n = static_cast<int>(terms.size());
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, n);
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      const WakeTerm& row = terms[a];
      const WakeTerm& col = terms[b];
      if (row.sine != col.sine) continue;
      const int r = row.m, m = col.m;
      const double G = peters_he_Gamma(r, row.n, m, col.n);
      if (G == 0.0) continue;
      double f = 0.0;
      if (!row.sine && r == 0) {
        f = std::pow(X, m);
      } else {
        const double sign = std::min(r, m) % 2 == 0 ? 1.0 : -1.0;
        const double a1 = std::pow(X, std::abs(m - r)), a2 = std::pow(X, m + r);
        f = row.sine ? a1 - sign * a2 : a1 + sign * a2;
      }
      L(a, b) = f * G;
    }
  }
  return L;
}

}  // namespace rotorsweep::inflow
