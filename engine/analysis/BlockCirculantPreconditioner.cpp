#include "engine/analysis/BlockCirculantPreconditioner.hpp"

#include <cmath>
#include <numbers>

namespace rotorsweep::balance {

bool BlockCirculantPreconditioner::setup(BalanceEquations& eq, const Eigen::VectorXd& z) {
  ready_ = false;
  n_ = eq.states();
  P_ = eq.points();
  H_ = (P_ - 1) / 2;
  m_ = eq.parameters();
  Eigen::MatrixXd Abar, B, Dp;
  if (!eq.coarse_jacobian(z, nullptr, Abar, C_, B, Dp)) return false;
  const double two_pi = 2.0 * std::numbers::pi;
  F_.resize(P_, H_ + 1);
  G_.resize(H_ + 1, P_);
  for (int j = 0; j < P_; ++j) {
    for (int k = 0; k <= H_; ++k) {
      // (k j mod P) 2 pi / P: exact angle reduction.
      const double a = two_pi * static_cast<double>((static_cast<long>(k) * j) % P_) / P_;
      const std::complex<double> e(std::cos(a), std::sin(a));
      F_(j, k) = std::conj(e) / static_cast<double>(P_);
      G_(k, j) = (k == 0 ? 1.0 : 2.0) * e;
    }
  }
  lu_.clear();
  lu_.reserve(H_ + 1);
  const Eigen::MatrixXcd Ac = Abar.cast<std::complex<double>>();
  for (int k = 0; k <= H_; ++k) {
    Eigen::MatrixXcd K = -Ac;
    K.diagonal().array() += std::complex<double>(0.0, k * eq.omega());
    lu_.emplace_back(K);
    if (!lu_.back().matrixLU().diagonal().allFinite() ||
        lu_.back().matrixLU().diagonal().cwiseAbs().minCoeff() == 0.0)
      return false;
  }
  if (m_ > 0) {
    W_.resize(P_ * n_, m_);
    for (int i = 0; i < m_; ++i) {
      Eigen::Map<const Eigen::MatrixXd> b(B.col(i).data(), n_, P_);
      Eigen::Map<Eigen::MatrixXd> w(W_.col(i).data(), n_, P_);
      apply_states(b, w);
    }
    const Eigen::MatrixXd S = Dp - C_ * W_;
    schur_.compute(S);
    if (!S.allFinite() || schur_.matrixLU().diagonal().cwiseAbs().minCoeff() == 0.0) return false;
  }
  ready_ = true;
  return true;
}

void BlockCirculantPreconditioner::apply_states(const Eigen::Ref<const Eigen::MatrixXd>& r,
                                                Eigen::Ref<Eigen::MatrixXd> u) const {
  const Eigen::MatrixXcd c = r.cast<std::complex<double>>() * F_;  // n x (H + 1)
  Eigen::MatrixXcd v(n_, H_ + 1);
  for (int k = 0; k <= H_; ++k) v.col(k) = lu_[k].solve(c.col(k));
  u = (v * G_).real();
}

void BlockCirculantPreconditioner::apply(const Eigen::VectorXd& r, Eigen::VectorXd& out) const {
  out.resize(size());
  const int N = P_ * n_;
  Eigen::Map<const Eigen::MatrixXd> rx(r.data(), n_, P_);
  Eigen::Map<Eigen::MatrixXd> ux(out.data(), n_, P_);
  apply_states(rx, ux);
  if (m_ > 0) {
    const Eigen::VectorXd dp = schur_.solve(r.tail(m_) - C_ * out.head(N));
    out.head(N) -= W_ * dp;
    out.tail(m_) = dp;
  }
}

}  // namespace rotorsweep::balance
