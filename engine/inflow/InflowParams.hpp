#pragma once
/// \file InflowParams.hpp
/// Parameters of the inflow models (algebraic ones and the dynamic ones' options).

namespace rotorsweep::inflow {

/// Inflow model family: algebraic (AlgebraicInflow) or with states (PittPetersInflow, ...).
enum class InflowKind { kConstant, kUniform, kLinear, kPittPeters, kPetersHe };

/// First-harmonic distribution of the linear inflow models (REFERENCE section 8).
enum class LinearModel { kDrees, kColeman, kPittPeters, kWhiteBlake, kHowlett };

struct InflowParams {
  InflowKind kind = InflowKind::kUniform;
  LinearModel linear_model = LinearModel::kDrees;
  double lambda = 0.0;  ///< total inflow ratio for kConstant (positive down through the disk)
  /// Dynamic models: V, V_T and L frozen at the momentum inflow of `reference_CT`.
  bool constant_L = false;
  double reference_CT = 0.0;  ///< thrust coefficient for constant_L
  int harmonics = 4;          ///< kPetersHe: highest azimuthal harmonic M
};

}  // namespace rotorsweep::inflow
