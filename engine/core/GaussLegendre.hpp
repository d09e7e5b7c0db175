#pragma once
/// \file GaussLegendre.hpp
/// Gauss-Legendre quadrature nodes and weights on an interval.

#include <vector>

namespace rotorsweep {

/// n-point Gauss-Legendre rule mapped to [a, b] (exact for polynomials of degree 2n - 1).
struct GaussRule {
  std::vector<double> nodes;
  std::vector<double> weights;
};

/// Nodes by Newton iteration on P_n (deterministic, accurate to roundoff for n <= 64).
GaussRule gauss_legendre(int n, double a, double b);

}  // namespace rotorsweep
