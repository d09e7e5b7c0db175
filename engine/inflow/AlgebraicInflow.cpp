#include "engine/inflow/AlgebraicInflow.hpp"

#include <cmath>
#include <numbers>

namespace rotorsweep::inflow {

AlgebraicInflow::AlgebraicInflow(const InflowParams& params, double mu, double shaft_angle)
    : params_(params),
      mu_(mu),
      shaft_angle_(shaft_angle),
      lambda_climb_(mu * std::tan(shaft_angle)) {}

void AlgebraicInflow::gradients(double lambda_i, double& kx, double& ky) const {
  kx = ky = 0.0;
  if (params_.kind != InflowKind::kLinear || mu_ <= 0.0) return;
  const double lam = mu_ * std::tan(shaft_angle_) + lambda_i;
  const double chi = std::atan2(mu_, lam);  // wake skew angle
  const double s = std::sin(chi);
  switch (params_.linear_model) {
    case LinearModel::kDrees:
      kx = s > 1e-12 ? (4.0 / 3.0) * (1.0 - std::cos(chi) - 1.8 * mu_ * mu_) / s : 0.0;
      ky = -2.0 * mu_;
      break;
    case LinearModel::kColeman:
      kx = std::tan(0.5 * chi);
      break;
    case LinearModel::kPittPeters:
      kx = (15.0 * std::numbers::pi / 23.0) * std::tan(0.5 * chi);
      break;
    case LinearModel::kWhiteBlake:
      kx = std::sqrt(2.0) * s;
      break;
    case LinearModel::kHowlett:
      kx = s * s;
      break;
  }
}

double AlgebraicInflow::lambda(double r, double psi, double lambda_i) const {
  if (params_.kind == InflowKind::kConstant) return params_.lambda;
  if (params_.kind == InflowKind::kUniform) return lambda_climb_ + lambda_i;
  double kx = 0.0, ky = 0.0;
  gradients(lambda_i, kx, ky);
  return lambda_climb_ + lambda_i * (1.0 + kx * r * std::cos(psi) + ky * r * std::sin(psi));
}

double AlgebraicInflow::momentum_lambda_i(double CT) const {
  if (params_.kind == InflowKind::kConstant) return 0.0;
  const double lc = mu_ * std::tan(shaft_angle_);
  if (mu_ == 0.0 && lc == 0.0) return std::copysign(std::sqrt(std::abs(CT) / 2.0), CT);
  // g(li) = 2 li sqrt(mu^2 + (lc + li)^2) - CT = 0, monotone for li >= 0 when lc >= 0.
  double li = std::sqrt(std::abs(CT) / 2.0) * (CT >= 0 ? 1.0 : -1.0);
  if (mu_ > 0.0) li = CT / (2.0 * std::hypot(mu_, lc + li));
  for (int it = 0; it < 100; ++it) {
    const double lam = lc + li;
    const double root = std::hypot(mu_, lam);
    const double g = 2.0 * li * root - CT;
    const double dg = 2.0 * root + 2.0 * li * lam / root;
    if (dg == 0.0) break;
    const double step = g / dg;
    li -= step;
    if (std::abs(step) < 1e-15) break;
  }
  return li;
}

}  // namespace rotorsweep::inflow
