#pragma once
/// \file Gmres.hpp
/// Restarted, right-preconditioned GMRES (Saad & Schultz 1986; Saad, Iterative Methods for
/// Sparse Linear Systems, 2nd ed., SIAM 2003, Algorithm 9.5) for A x = b with A and M^{-1}
/// given as functions: it minimises ||b - A M^{-1} u|| over the Krylov space of A M^{-1} and
/// returns x = M^{-1} u, so the residual it reports is the true one (2-norm).

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <vector>

namespace rotorsweep {

struct GmresResult {
  bool converged = false;  ///< ||b - A x|| <= tolerance ||b||
  bool failed = false;     ///< an operator application returned false (x is the last iterate)
  int iterations = 0;      ///< products with A, all restarts together
  double residual = 0.0;   ///< ||b - A x|| (2-norm) as estimated by the Arnoldi recurrence
};

/// Operator y = Op(x); returns false on failure (the solve stops).
using LinearOperator = std::function<bool(const Eigen::VectorXd& x, Eigen::VectorXd& y)>;

/// Solves A x = b from x = 0. `precondition` applies M^{-1} (empty: identity). Stops when the
/// residual is at most `tolerance` ||b||, after `max_iterations` products, or when an operator
/// fails; restarts every `restart` iterations. Modified Gram-Schmidt with Givens rotations.
inline GmresResult gmres(const LinearOperator& A, const LinearOperator& precondition,
                         const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance,
                         int restart, int max_iterations) {
  GmresResult res;
  const int N = static_cast<int>(b.size());
  x.setZero(N);
  const double bnorm = b.norm();
  if (bnorm == 0.0) {
    res.converged = true;
    return res;
  }
  const double target = tolerance * bnorm;
  const int mr = std::max(1, restart);
  Eigen::MatrixXd V(N, mr + 1), H = Eigen::MatrixXd::Zero(mr + 1, mr);
  Eigen::VectorXd cs(mr), sn(mr), g(mr + 1), w(N), Mv(N), r = b;
  double beta = bnorm;
  while (res.iterations < max_iterations) {
    V.col(0) = r / beta;
    g.setZero();
    g(0) = beta;
    H.setZero();
    int k = 0;
    for (; k < mr && res.iterations < max_iterations; ++k) {
      if (precondition) {
        if (!precondition(V.col(k), Mv)) return res.failed = true, res;
      } else {
        Mv = V.col(k);
      }
      if (!A(Mv, w)) return res.failed = true, res;
      ++res.iterations;
      for (int i = 0; i <= k; ++i) {
        H(i, k) = w.dot(V.col(i));
        w -= H(i, k) * V.col(i);
      }
      H(k + 1, k) = w.norm();
      if (H(k + 1, k) > 0.0) V.col(k + 1) = w / H(k + 1, k);
      for (int i = 0; i < k; ++i) {
        const double t = cs(i) * H(i, k) + sn(i) * H(i + 1, k);
        H(i + 1, k) = -sn(i) * H(i, k) + cs(i) * H(i + 1, k);
        H(i, k) = t;
      }
      const double d = std::hypot(H(k, k), H(k + 1, k));
      cs(k) = d > 0.0 ? H(k, k) / d : 1.0;
      sn(k) = d > 0.0 ? H(k + 1, k) / d : 0.0;
      H(k, k) = d;
      H(k + 1, k) = 0.0;
      g(k + 1) = -sn(k) * g(k);
      g(k) = cs(k) * g(k);
      res.residual = std::abs(g(k + 1));
      if (res.residual <= target || H(k, k) == 0.0) {
        ++k;
        break;
      }
    }
    // x += M^{-1} V_k y, with H_k y = g_k (upper triangular).
    Eigen::VectorXd y = g.head(k);
    for (int i = k - 1; i >= 0; --i) {
      for (int j = i + 1; j < k; ++j) y(i) -= H(i, j) * y(j);
      y(i) = H(i, i) != 0.0 ? y(i) / H(i, i) : 0.0;
    }
    const Eigen::VectorXd u = V.leftCols(k) * y;
    if (precondition) {
      if (!precondition(u, Mv)) return res.failed = true, res;
      x += Mv;
    } else {
      x += u;
    }
    if (res.residual <= target) {
      res.converged = true;
      return res;
    }
    if (res.iterations >= max_iterations) break;
    // Restart from the true residual.
    if (!A(x, w)) return res.failed = true, res;
    r = b - w;
    beta = r.norm();
    res.residual = beta;
    if (beta <= target) {
      res.converged = true;
      return res;
    }
  }
  return res;
}

}  // namespace rotorsweep
