#include "engine/analysis/ConstantCoefficient.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>
#include <unsupported/Eigen/MatrixFunctions>

#include "engine/analysis/ModeLabelling.hpp"
#include "engine/core/FiniteDifference.hpp"
#include "engine/core/SpecError.hpp"

namespace rotorsweep {

FloquetResult constant_coefficient_modes(OdeSystem& sys, const Eigen::VectorXd& x_eq, double psi,
                                         double fd_eps) {
  const auto start = std::chrono::steady_clock::now();
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  const int n = sys.size();
  const Eigen::MatrixXd A = FiniteDifference::jacobian(sys, psi, x_eq, fd_eps);
  Eigen::EigenSolver<Eigen::MatrixXd> es(A, true);
  if (es.info() != Eigen::Success)
    throw PhysicsError("constant_coefficient_modes: eigen-decomposition did not converge");
  const Eigen::VectorXcd s = es.eigenvalues();
  const Eigen::MatrixXcd V = es.eigenvectors();
  const Eigen::MatrixXcd Wl = left_eigenvectors(V);

  FloquetResult out;
  const Eigen::MatrixXd twopiA = kTwoPi * A;
  out.monodromy = twopiA.exp();
  out.determinant = std::exp(twopiA.trace());
  for (int j = 0; j < n; ++j) {
    if (s[j].imag() < 0.0) continue;  // conjugate partner
    out.modes.push_back(make_mode(s[j], std::exp(kTwoPi * s[j]), V.col(j), Wl.col(j), sys.states(),
                                  s[j].imag() > 0.0));
  }
  label_modes(out.modes, sys.states());
  out.summary.termination = Termination::kOk;
  out.summary.rhs_evaluations = 2L * n;
  std::ostringstream msg;
  msg << "eigen-analysis of the Jacobian at psi = " << psi << " rad: " << n << " states, "
      << out.modes.size() << " modes";
  out.summary.message = msg.str();
  out.summary.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace rotorsweep
