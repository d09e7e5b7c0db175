#include "engine/aero/LeishmanBeddoesParams.hpp"

#include <array>
#include <cstddef>

namespace rotorsweep::aero {

namespace {

constexpr double kDeg = 0.017453292519943295;

/// Leishman and Beddoes (1989) Table 1 for NACA 0012, as transcribed in REFERENCE.md
/// section 5 (grade B): rows M, alpha1 (deg), S1 (deg), S2 (deg), K0, K1, K2, CN1, Tp, Tf,
/// Tv, Tvl, eta, Df.
constexpr std::size_t kCols = 7;
constexpr std::array<std::array<double, kCols>, 14> kTable = {{
    {0.30, 0.40, 0.50, 0.60, 0.70, 0.75, 0.80},
    {15.25, 12.5, 10.5, 8.5, 5.6, 3.5, 0.7},
    {3.0, 3.25, 3.5, 4.0, 4.5, 3.5, 0.7},
    {2.3, 1.6, 1.2, 0.7, 0.5, 0.8, 0.18},
    {0.0025, 0.006, 0.02, 0.038, 0.03, 0.001, -0.01},
    {-0.135, -0.135, -0.125, -0.12, -0.09, -0.13, 0.02},
    {0.04, 0.05, 0.04, 0.04, 0.15, -0.02, -0.01},
    {1.45, 1.2, 1.05, 0.92, 0.68, 0.5, 0.18},
    {1.7, 1.8, 2.0, 2.5, 3.0, 3.3, 4.3},
    {3.0, 2.5, 2.2, 2.0, 2.0, 2.0, 2.0},
    {6, 6, 6, 6, 6, 6, 4},
    {7, 9, 9, 9, 9, 9, 9},
    {0.965, 0.96, 0.96, 0.96, 0.96, 0.955, 0.955},
    {8.0, 7.75, 6.2, 6.0, 5.9, 5.5, 4.0},
}};

}  // namespace

LeishmanBeddoesParams naca0012_leishman_beddoes(double mach) {
  const auto& M = kTable[0];
  std::size_t i = 0;
  double w = 0.0;  // weight of column i + 1
  if (mach <= M.front()) {
    i = 0;
  } else if (mach >= M.back()) {
    i = kCols - 2;
    w = 1.0;
  } else {
    while (mach > M[i + 1]) ++i;
    w = (mach - M[i]) / (M[i + 1] - M[i]);
  }
  auto v = [&](int row) { return (1.0 - w) * kTable[row][i] + w * kTable[row][i + 1]; };
  LeishmanBeddoesParams p;
  p.mach = mach;
  p.alpha1 = v(1) * kDeg;
  p.S1 = v(2) * kDeg;
  p.S2 = v(3) * kDeg;
  p.K0 = v(4);
  p.K1 = v(5);
  p.K2 = v(6);
  p.CN1 = v(7);
  p.Tp = v(8);
  p.Tf = v(9);
  p.Tv = v(10);
  p.Tvl = v(11);
  p.eta = v(12);
  p.Df = v(13);
  return p;
}

}  // namespace rotorsweep::aero
