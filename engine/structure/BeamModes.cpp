#include "engine/structure/BeamModes.hpp"

#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "engine/core/SpecError.hpp"

namespace rotorsweep::structure {

namespace {

/// Eigenpairs of K x = lambda M x, ascending, x^T M x = 1 (columns).
struct EigenPairs {
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
};

/// All of them by the dense generalized symmetric eigensolver.
EigenPairs dense_pairs(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M) {
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M);
  if (es.info() != Eigen::Success) throw PhysicsError("beam modes: eigensolver failed");
  return {es.eigenvalues(), es.eigenvectors()};
}

/// Number of eigenvalues of K x = lambda M x below mu (Sylvester's law of inertia: the
/// negative pivots of K - mu M), or -1 when the factorization fails.
int count_below(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M,
                double mu) {
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> f(K - mu * M);
  if (f.info() != Eigen::Success) return -1;
  return int((f.vectorD().array() < 0.0).count());
}

/// The lowest m pairs by subspace iteration (Bathe) on the banded finite-element matrices
/// with the sparse LDL^T of K + M (shift -1 /rev^2): each iteration solves for p = max(2 m,
/// m + 8) vectors and projects (Rayleigh-Ritz), until the m lowest Ritz vectors move less
/// than 1e-12 in the M norm (or stall
/// below 1e-9 at roundoff). false when it cannot vouch for the result (the shift is not
/// below the spectrum, no convergence in 300 iterations, or the Sturm count at the end finds
/// an eigenvalue it missed): the caller then uses the dense solver.
bool subspace_pairs(const Eigen::MatrixXd& Kd, const Eigen::MatrixXd& Md, int m, EigenPairs& out) {
  const int n = int(Kd.rows());
  const int p = std::min(n, std::max(2 * m, m + 8));
  if (2 * p > n) return false;
  const Eigen::SparseMatrix<double> K = Kd.sparseView(), M = Md.sparseView();
  constexpr double kShift = -1.0;
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> f(K - kShift * M);
  if (f.info() != Eigen::Success || (f.vectorD().array() <= 0.0).any()) return false;
  // Deterministic start (a fixed linear congruential sequence in [-1, 1]).
  Eigen::MatrixXd X(n, p);
  std::uint64_t s = 0x9E3779B97F4A7C15ull;
  for (int j = 0; j < p; ++j)
    for (int i = 0; i < n; ++i) {
      s = s * 6364136223846793005ull + 1442695040888963407ull;
      X(i, j) = double(s >> 11) * (2.0 / 9007199254740992.0) - 1.0;
    }
  Eigen::MatrixXd old;
  double last = 1.0;
  for (int it = 0; it < 300; ++it) {
    const Eigen::MatrixXd Y = f.solve(M * X);
    const Eigen::MatrixXd KY = K * Y, MY = M * Y;
    Eigen::MatrixXd Kr = Y.transpose() * KY, Mr = Y.transpose() * MY;
    Kr = 0.5 * (Kr + Kr.transpose()).eval();
    Mr = 0.5 * (Mr + Mr.transpose()).eval();
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Kr, Mr);
    if (es.info() != Eigen::Success) return false;
    X = Y * es.eigenvectors();
    if (it > 0) {
      double change = 0.0;  // largest move of the m lowest Ritz vectors, M norm
      for (int k = 0; k < m; ++k) {
        const double sign = (M * X.col(k)).dot(old.col(k)) < 0.0 ? -1.0 : 1.0;
        const Eigen::VectorXd d = X.col(k) - sign * old.col(k);
        change = std::max(change, std::sqrt(d.dot(M * d)));
      }
      // Converged, or stalled at roundoff (no longer halving) once small.
      const bool stalled = change < 1e-9 && change > 0.5 * last;
      last = change;
      if (change < 1e-12 || stalled) {
        const double lm = es.eigenvalues()(m - 1), next = es.eigenvalues()(m);
        if (!(next > lm) || count_below(K, M, 0.5 * (lm + next)) != m) return false;
        out.values = es.eigenvalues().head(m);
        out.vectors = X.leftCols(m);
        return true;
      }
    }
    old = X;
  }
  return false;
}

}  // namespace

std::vector<BeamMode> beam_modes(const BeamFiniteElements& beam, int count) {
  const int n = beam.num_dofs();
  const int m = count <= 0 || count > n ? n : count;
  EigenPairs pairs;
  if (m == n || !subspace_pairs(beam.stiffness(), beam.mass(), m, pairs))
    pairs = dense_pairs(beam.stiffness(), beam.mass());
  std::vector<BeamMode> out(m);
  std::array<int, 4> numbered{0, 0, 0, 0};
  for (int k = 0; k < m; ++k) {
    BeamMode& mode = out[k];
    const double lam = pairs.values(k);
    mode.frequency = lam >= 0.0 ? std::sqrt(lam) : -std::sqrt(-lam);
    mode.shape = pairs.vectors.col(k);

    const Eigen::VectorXd Mx = beam.mass() * mode.shape;
    double total = 0.0;
    for (int i = 0; i < n; ++i) {
      const double part = std::max(0.0, mode.shape(i) * Mx(i));
      mode.share[int(beam.field(i))] += part;
      total += part;
    }
    for (double& s : mode.share) s /= total;
    const int f = int(std::max_element(mode.share.begin(), mode.share.end()) - mode.share.begin());
    mode.family = BeamField(f);
    mode.label = std::string(field_name(mode.family)) + std::to_string(++numbered[f]);
  }
  return out;
}

std::vector<BeamMode> beam_modes(const BeamFiniteElements& beam, const ModeCounts& counts) {
  std::vector<BeamMode> all = beam_modes(beam, 0);
  std::vector<BeamMode> out;
  ModeCounts kept{0, 0, 0, 0};
  for (auto& m : all)
    if (kept[int(m.family)] < counts[int(m.family)]) {
      ++kept[int(m.family)];
      out.push_back(std::move(m));
    }
  for (int f = 0; f < 4; ++f)
    if (kept[f] < counts[f])
      throw SpecError(std::string("/rotor/blade/modes/") + field_name(BeamField(f)),
                      "the beam has " + std::to_string(kept[f]) + " " + field_name(BeamField(f)) +
                          " modes, " + std::to_string(counts[f]) +
                          " requested (more elements give more)");
  return out;
}

}  // namespace rotorsweep::structure
