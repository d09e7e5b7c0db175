#include "engine/analysis/PeriodicResponse.hpp"

#include <numbers>
#include <stdexcept>

namespace rotorsweep {

std::vector<Eigen::VectorXd> sample_periodic(OdeSystem& sys, const Eigen::VectorXd& x0,
                                             int n_points, const IntegratorOptions& integ) {
  if (n_points < 1) throw std::invalid_argument("sample_periodic: n_points must be >= 1");
  const double T = sys.period() > 0.0 ? sys.period() : 2.0 * std::numbers::pi;
  std::vector<double> psi(n_points);
  for (int k = 0; k < n_points; ++k) psi[k] = T * k / n_points;
  std::vector<Eigen::VectorXd> out;
  CvodeIntegrator integrator(sys, integ);
  integrator.integrate_sampled(0.0, x0, psi, out);
  return out;
}

}  // namespace rotorsweep
