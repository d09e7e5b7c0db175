#include "engine/analysis/AveragedJacobian.hpp"

#include <stdexcept>
#include <vector>

#include "engine/core/FiniteDifference.hpp"
#include "engine/core/SpecError.hpp"

namespace rotorsweep {

Eigen::MatrixXd averaged_jacobian(const OdeSystem& sys, const Eigen::VectorXd& x0, double period,
                                  const IntegratorOptions& integ, double fd_eps, int points,
                                  long* rhs_evaluations) {
  if (points < 1) throw std::invalid_argument("averaged_jacobian: points must be >= 1");
  if (!(period > 0.0)) throw std::invalid_argument("averaged_jacobian: period must be > 0");
  const int n = sys.size();
  auto local = sys.clone();
  std::vector<double> psi(points);
  for (int k = 0; k < points; ++k) psi[k] = period * k / points;
  std::vector<Eigen::VectorXd> orbit;
  CvodeIntegrator integrator(*local, integ);
  integrator.integrate_sampled(0.0, x0, psi, orbit);
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd J(n, n);
  FiniteDifference::Workspace ws;
  for (int k = 0; k < points; ++k) {
    const int rc = FiniteDifference::jacobian(*local, psi[k], orbit[k], fd_eps, J, ws);
    if (rc != 0)
      throw PhysicsError("averaged Jacobian: OdeSystem::rhs returned " + std::to_string(rc) +
                         " at psi = " + std::to_string(psi[k]) + " rad");
    sum += J;
  }
  if (rhs_evaluations != nullptr) *rhs_evaluations = integrator.rhs_evaluations() + 2L * n * points;
  return sum / static_cast<double>(points);
}

}  // namespace rotorsweep
