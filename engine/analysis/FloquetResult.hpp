#pragma once
/// \file FloquetResult.hpp
/// Result of a stability analysis: Floquet (periodic coefficients) or eigen (constant).

#include <Eigen/Dense>
#include <vector>

#include "engine/analysis/StabilityMode.hpp"
#include "engine/core/Summary.hpp"

namespace rotorsweep {

struct FloquetResult {
  Eigen::MatrixXd monodromy;         ///< Phi(T), n x n (constant coefficients: exp(2 pi A))
  double determinant = 0.0;          ///< det Phi(T) (Liouville: exp of the integral of trace A)
  std::vector<StabilityMode> modes;  ///< by increasing frequency, labelled
  Summary summary;
};

}  // namespace rotorsweep
