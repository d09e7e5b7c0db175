#include "engine/core/FiniteDifference.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/core/SpecError.hpp"

namespace rotorsweep::FiniteDifference {

void Workspace::resize(int n) {
  xp.resize(n);
  xm.resize(n);
  fp.resize(n);
  fm.resize(n);
}

int jacobian(OdeSystem& sys, double psi, const Eigen::VectorXd& x, double eps, Eigen::MatrixXd& J,
             Workspace& ws) {
  const int n = sys.size();
  const auto& info = sys.states();
  ws.resize(n);
  ws.xp = x;
  ws.xm = x;
  for (int i = 0; i < n; ++i) {
    const double h = eps * info[i].scale;
    ws.xp[i] = x[i] + h;
    ws.xm[i] = x[i] - h;
    const double step = ws.xp[i] - ws.xm[i];  // the step floating point really took
    int rc = sys.rhs(psi, ws.xp, ws.fp);
    if (rc != 0) return rc;
    rc = sys.rhs(psi, ws.xm, ws.fm);
    if (rc != 0) return rc;
    J.col(i) = (ws.fp - ws.fm) / step;
    ws.xp[i] = x[i];
    ws.xm[i] = x[i];
  }
  return 0;
}

double directional_step(const OdeSystem& sys, const Eigen::VectorXd& v, double eps) {
  const auto& info = sys.states();
  double m = 0.0;
  for (int i = 0; i < v.size(); ++i) m = std::max(m, std::abs(v[i]) / info[i].scale);
  return m > 0.0 ? eps / m : 0.0;
}

int directional_derivative(OdeSystem& sys, double psi, const Eigen::VectorXd& x,
                           const Eigen::VectorXd& v, double eps, Eigen::VectorXd& out,
                           Workspace& ws) {
  const double h = directional_step(sys, v, eps);
  if (h == 0.0) {
    out.setZero();
    return 0;
  }
  ws.resize(sys.size());
  ws.xp = x + h * v;
  ws.xm = x - h * v;
  int rc = sys.rhs(psi, ws.xp, ws.fp);
  if (rc != 0) return rc;
  rc = sys.rhs(psi, ws.xm, ws.fm);
  if (rc != 0) return rc;
  out = (ws.fp - ws.fm) / (2.0 * h);
  return 0;
}

namespace {
void check_sizes(const OdeSystem& sys, const Eigen::VectorXd& x) {
  if (x.size() != sys.size() || static_cast<int>(sys.states().size()) != sys.size())
    throw std::invalid_argument("FiniteDifference: state vector does not match the system");
}
[[noreturn]] void fail(int rc, double psi) {
  throw PhysicsError("finite difference: OdeSystem::rhs returned " + std::to_string(rc) +
                     " at psi = " + std::to_string(psi) + " rad");
}
}  // namespace

Eigen::MatrixXd jacobian(OdeSystem& sys, double psi, const Eigen::VectorXd& x, double eps) {
  check_sizes(sys, x);
  Eigen::MatrixXd J(sys.size(), sys.size());
  Workspace ws;
  const int rc = jacobian(sys, psi, x, eps, J, ws);
  if (rc != 0) fail(rc, psi);
  return J;
}

Eigen::VectorXd directional_derivative(OdeSystem& sys, double psi, const Eigen::VectorXd& x,
                                       const Eigen::VectorXd& v, double eps) {
  check_sizes(sys, x);
  check_sizes(sys, v);
  Eigen::VectorXd out(sys.size());
  Workspace ws;
  const int rc = directional_derivative(sys, psi, x, v, eps, out, ws);
  if (rc != 0) fail(rc, psi);
  return out;
}

}  // namespace rotorsweep::FiniteDifference
