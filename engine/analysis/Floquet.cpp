#include "engine/analysis/Floquet.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "engine/analysis/Assignment.hpp"
#include "engine/analysis/AveragedJacobian.hpp"
#include "engine/analysis/ModeLabelling.hpp"
#include "engine/analysis/Monodromy.hpp"
#include "engine/core/SpecError.hpp"

namespace rotorsweep {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// Columns divided by the state scales and normalised to unit 2-norm.
Eigen::MatrixXcd scaled_unit_columns(const Eigen::MatrixXcd& V, const std::vector<StateInfo>& st) {
  Eigen::MatrixXcd W = V;
  for (int i = 0; i < W.rows(); ++i) W.row(i) /= st[i].scale;
  for (int j = 0; j < W.cols(); ++j) {
    const double nrm = W.col(j).norm();
    if (nrm > 0.0) W.col(j) /= nrm;
  }
  return W;
}

/// omega = (theta + 2 pi k) / T with the integer k that puts omega nearest `target`.
double nearest_branch(double theta, double target, double T) {
  const double k = std::round((target * T - theta) / kTwoPi);
  return (theta + kTwoPi * k) / T;
}

}  // namespace

FloquetResult floquet(const OdeSystem& sys, const Eigen::VectorXd& x0_periodic,
                      const FloquetOptions& opt) {
  const auto start = std::chrono::steady_clock::now();
  const int n = sys.size();
  if (x0_periodic.size() != n) throw std::invalid_argument("floquet: x0 has the wrong size");
  const double T = sys.period() > 0.0 ? sys.period() : kTwoPi;
  const auto& states = sys.states();
  Monodromy mono = compute_monodromy(sys, x0_periodic, T, opt.integ, opt.fd_eps, opt.threads);
  long avg_evals = 0;
  const Eigen::MatrixXd Abar = averaged_jacobian(sys, x0_periodic, T, opt.integ, opt.fd_eps,
                                                 opt.averaging_points, &avg_evals);
  FloquetResult out = floquet_from_monodromy(mono.matrix, Abar, states, T);
  out.summary.absorb(mono.summary);
  out.summary.rhs_evaluations += avg_evals;
  out.summary.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

FloquetResult floquet_from_monodromy(const Eigen::MatrixXd& monodromy, const Eigen::MatrixXd& Abar,
                                     const std::vector<StateInfo>& states, double T) {
  const auto start = std::chrono::steady_clock::now();
  const int n = static_cast<int>(monodromy.rows());
  if (monodromy.cols() != n || Abar.rows() != n || Abar.cols() != n ||
      static_cast<int>(states.size()) != n)
    throw std::invalid_argument("floquet_from_monodromy: inconsistent sizes");
  FloquetResult out;
  out.monodromy = monodromy;
  out.determinant = out.monodromy.determinant();

  Eigen::EigenSolver<Eigen::MatrixXd> esM(out.monodromy, true);
  Eigen::EigenSolver<Eigen::MatrixXd> esA(Abar, true);
  if (esM.info() != Eigen::Success || esA.info() != Eigen::Success)
    throw PhysicsError("floquet: eigen-decomposition did not converge");
  const Eigen::VectorXcd lam = esM.eigenvalues();
  const Eigen::MatrixXcd V = esM.eigenvectors();
  const Eigen::MatrixXcd Wl = left_eigenvectors(V);
  const Eigen::VectorXcd mu = esA.eigenvalues();
  const Eigen::MatrixXcd U = esA.eigenvectors();

  const Eigen::MatrixXd overlap =
      (scaled_unit_columns(V, states).adjoint() * scaled_unit_columns(U, states)).cwiseAbs();
  const std::vector<int> match = max_weight_assignment(overlap);

  for (int j = 0; j < n; ++j) {
    const std::complex<double> L = lam[j];
    if (L.imag() < 0.0) continue;  // the conjugate partner of a pair: handled with its leader
    const double sigma = std::log(std::abs(L)) / T;
    if (L.imag() > 0.0) {
      int partner = -1;
      for (int q = 0; q < n && partner < 0; ++q)
        if (q != j && lam[q] == std::conj(L)) partner = q;
      double target = mu[match[j]].imag();
      if (partner >= 0 && overlap(partner, match[partner]) > overlap(j, match[j]))
        target = -mu[match[partner]].imag();
      const double omega = nearest_branch(std::arg(L), target, T);
      if (omega > 0.0)
        out.modes.push_back(make_mode({sigma, omega}, L, V.col(j), Wl.col(j), states, true));
      else
        out.modes.push_back(make_mode({sigma, -omega}, std::conj(L), V.col(j).conjugate(),
                                      Wl.col(j).conjugate(), states, true));
    } else {
      const double theta = L.real() > 0.0 ? 0.0 : std::numbers::pi;
      const double omega = std::abs(nearest_branch(theta, std::abs(mu[match[j]].imag()), T));
      out.modes.push_back(make_mode({sigma, omega}, L, V.col(j), Wl.col(j), states, false));
    }
  }
  label_modes(out.modes, states);

  const double liouville = std::abs(std::log(std::abs(out.determinant)) - T * Abar.trace());
  out.summary.termination = Termination::kOk;
  out.summary.residual_norm = liouville;
  std::ostringstream msg;
  msg.precision(3);
  msg << "Floquet: " << n << " states, " << out.modes.size() << " modes, period " << T
      << " rad; Liouville defect |ln det Phi - T tr Abar| = " << liouville;
  out.summary.message = msg.str();
  out.summary.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace rotorsweep
