#pragma once
/// \file InflowParams.hpp
/// Parameters of the algebraic inflow models.

namespace rotorsweep::inflow {

/// Inflow model family (algebraic ones implemented here; dynamic ones arrive later).
enum class InflowKind { kConstant, kUniform, kLinear };

/// First-harmonic distribution of the linear inflow models (REFERENCE section 8).
enum class LinearModel { kDrees, kColeman, kPittPeters, kWhiteBlake, kHowlett };

struct InflowParams {
  InflowKind kind = InflowKind::kUniform;
  LinearModel linear_model = LinearModel::kDrees;
  double lambda = 0.0;  ///< total inflow ratio for kConstant (positive down through the disk)
};

}  // namespace rotorsweep::inflow
