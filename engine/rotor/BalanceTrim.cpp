#include "engine/rotor/BalanceTrim.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "engine/analysis/FourierGrid.hpp"
#include "engine/analysis/TrigInterpolant.hpp"
#include "engine/core/SpecError.hpp"
#include "engine/core/Units.hpp"
#include "engine/rotor/TrimUnknowns.hpp"

namespace rotorsweep::rotor {

namespace {

constexpr int kFirstHarmonics = 16;
constexpr int kMaxHarmonics = 64;
constexpr int kMaxOversampling = 15;
/// Forward-difference step of the Newton Jacobian, times the state scale (or 1 for the
/// parameters): ~sqrt(machine epsilon), no integration noise to dominate.
constexpr double kNewtonStep = 1e-7;
/// The Jacobian is renewed when an iteration lowers the residual by less than this factor.
constexpr double kChordRate = 0.25;

/// One evaluation of the model at a set of azimuths.
struct Sweep {
  Eigen::MatrixXd f;  ///< n x K right-hand sides
  std::vector<RotorModel::Observed> obs;
};

/// The harmonic-balance equations of one grid (see BalanceTrim.hpp), alternating between
/// frequency and time (AFT): the orbit is the trigonometric polynomial of degree H through
/// its P = 2H + 1 coarse samples X (the unknowns); the model is evaluated on a fine grid of
/// M = q P azimuths, psi_m = 2 pi m / M, and its right-hand side projected back on the H
/// harmonics. Oversampling keeps the narrow features of the loads near the reverse-flow
/// boundary from aliasing into the low harmonics.
///   E  (M x P): samples of the interpolant on the fine grid, X~ = X E^T
///   Pi (P x M): least-squares projection on degree H, (P / M) E^T
///   R = X D^T - f(X~) Pi^T,  means over the fine grid.
class Balance {
 public:
  Balance(const RotorModel& model, const TrimProblem& problem, const TrimUnknowns& unknowns,
          const RotorInputs& base, const FourierGrid& grid, int oversampling, long& rhs_count)
      : model_(model),
        problem_(problem),
        u_(unknowns),
        base_(base),
        grid_(grid),
        ws_(model.workspace()),
        rhs_count_(rhs_count) {
    n_ = model.size();
    P_ = grid.points;
    m_ = u_.size();
    q_ = oversampling;
    M_ = q_ * P_;
    fine_psi_.resize(M_);
    for (int j = 0; j < M_; ++j) fine_psi_[j] = units::kTwoPi * j / M_;
    // E_mk = Dirichlet kernel of coarse point k at fine azimuth m (odd P).
    E_.resize(M_, P_);
    for (int m = 0; m < M_; ++m) {
      for (int k = 0; k < P_; ++k) {
        if ((m % q_) == 0) {
          E_(m, k) = (m / q_ == k) ? 1.0 : 0.0;
          continue;
        }
        const double d = 0.5 * (fine_psi_[m] - grid.psi[k]);
        E_(m, k) = std::sin(P_ * d) / (P_ * std::sin(d));
      }
    }
    Pi_ = (static_cast<double>(P_) / M_) * E_.transpose();
  }
  int size() const { return P_ * n_ + m_; }
  int parameters() const { return m_; }

  RotorInputs inputs(const Eigen::VectorXd& z) const {
    RotorInputs in = base_;
    apply_parameters(u_, z.tail(m_), in);
    return in;
  }
  Eigen::Map<const Eigen::MatrixXd> coarse(const Eigen::VectorXd& z) const {
    return Eigen::Map<const Eigen::MatrixXd>(z.data(), n_, P_);
  }
  /// The orbit on the fine grid (n x M).
  Eigen::MatrixXd fine(const Eigen::VectorXd& z) const { return coarse(z) * E_.transpose(); }

  /// Evaluates f and the observed quantities at azimuths psi (states the columns of Xs), with
  /// parameters p. Returns false when the right-hand side fails anywhere.
  bool sweep(const std::vector<double>& psi, const Eigen::MatrixXd& Xs, const Eigen::VectorXd& p,
             Sweep& s) {
    RotorInputs in = base_;
    apply_parameters(u_, p, in);
    const int K = static_cast<int>(psi.size());
    s.f.resize(n_, K);
    s.obs.resize(K);
    x_.resize(n_);
    xdot_.resize(n_);
    for (int j = 0; j < K; ++j) {
      x_ = Xs.col(j);
      ++rhs_count_;
      if (model_.rhs(psi[j], x_, in, xdot_, ws_, &s.obs[j]) != 0 || !xdot_.allFinite())
        return false;
      s.f.col(j) = xdot_;
    }
    return true;
  }
  /// The AFT sweep at z (fine grid).
  bool sweep(const Eigen::VectorXd& z, Sweep& s) {
    return sweep(fine_psi_, fine(z), z.tail(m_), s);
  }
  /// Means of the observed quantities of a sweep, with point j's replaced by `alt` when given
  /// (for the Jacobian's columns).
  TrimMeans means(const Sweep& s, int j = -1, const RotorModel::Observed* alt = nullptr) const {
    const int K = static_cast<int>(s.obs.size());
    RotorModel::Observed a;
    for (int k = 0; k < K; ++k) {
      const RotorModel::Observed& o = (k == j && alt) ? *alt : s.obs[k];
      a.Fz += o.Fz / K;
      a.Mz += o.Mz / K;
      a.beta += o.beta / K;
      a.beta_cos += o.beta_cos / K;
      a.beta_sin += o.beta_sin / K;
    }
    return trim_means(model_, a);
  }
  /// Residual F(z) from the fine sweep at z.
  void residual(const Eigen::VectorXd& z, const Sweep& s, Eigen::VectorXd& F) const {
    F.resize(size());
    Eigen::Map<Eigen::MatrixXd> R(F.data(), n_, P_);
    R.noalias() = coarse(z) * grid_.D.transpose();
    R.noalias() -= s.f * Pi_.transpose();
    trim_residuals(model_, problem_, u_, inputs(z), means(s), F.tail(m_));
  }
  /// Newton matrix at z: the collocation Jacobian on the coarse points (D - diag(A_k), means
  /// over the coarse points), which differs from the exact AFT Jacobian only by aliasing, so
  /// the chord iteration converges fast; the residual it drives to zero is the AFT one.
  /// Returns false when a sweep fails.
  bool jacobian(const Eigen::VectorXd& z, Eigen::MatrixXd& J) {
    J.setZero();
    for (int j = 0; j < P_; ++j)
      for (int k = 0; k < P_; ++k)
        if (j != k) J.block(j * n_, k * n_, n_, n_).diagonal().setConstant(grid_.D(j, k));
    const RotorInputs in = inputs(z);
    const Eigen::VectorXd p = z.tail(m_);
    const Eigen::MatrixXd X = coarse(z);
    Sweep base, s;
    if (!sweep(grid_.psi, X, p, base)) return false;
    Eigen::VectorXd G0(m_), G1(m_);
    trim_residuals(model_, problem_, u_, in, means(base), G0);
    const auto& info = model_.states();
    for (int c = 0; c < n_; ++c) {
      const double h = kNewtonStep * info[c].scale;
      Eigen::MatrixXd Xp = X;
      Xp.row(c).array() += h;
      if (!sweep(grid_.psi, Xp, p, s)) return false;
      for (int j = 0; j < P_; ++j) {
        J.block(j * n_, j * n_ + c, n_, 1) -= (s.f.col(j) - base.f.col(j)) / h;
        if (m_ > 0) {
          trim_residuals(model_, problem_, u_, in, means(base, j, &s.obs[j]), G1);
          J.block(P_ * n_, j * n_ + c, m_, 1) = (G1 - G0) / h;
        }
      }
    }
    for (int i = 0; i < m_; ++i) {
      const double h = kNewtonStep;
      Eigen::VectorXd pp = p;
      pp(i) += h;
      if (!sweep(grid_.psi, X, pp, s)) return false;
      for (int j = 0; j < P_; ++j)
        J.block(j * n_, P_ * n_ + i, n_, 1) = -(s.f.col(j) - base.f.col(j)) / h;
      Eigen::VectorXd zp = z;
      zp(P_ * n_ + i) += h;
      trim_residuals(model_, problem_, u_, inputs(zp), means(s), G1);
      J.block(P_ * n_, P_ * n_ + i, m_, 1) = (G1 - G0) / h;
    }
    return true;
  }
  std::vector<Eigen::VectorXd> fine_orbit(const Eigen::VectorXd& z) const {
    const Eigen::MatrixXd Xf = fine(z);
    std::vector<Eigen::VectorXd> X(M_);
    for (int j = 0; j < M_; ++j) X[j] = Xf.col(j);
    return X;
  }

 private:
  const RotorModel& model_;
  const TrimProblem& problem_;
  const TrimUnknowns& u_;
  RotorInputs base_;
  const FourierGrid& grid_;
  int n_ = 0, P_ = 0, m_ = 0, q_ = 1, M_ = 0;
  std::vector<double> fine_psi_;
  Eigen::MatrixXd E_, Pi_;
  Eigen::VectorXd x_, xdot_;
  RotorWorkspace ws_;
  long& rhs_count_;
};

struct NewtonResult {
  bool converged = false;
  int iterations = 0;
  int jacobians = 0;
  double residual = 0.0;
  TrimMeans means;  ///< of the converged solution (its last sweep)
  std::string message;
};

/// The Newton matrix of one grid, factorised in place (only its LU is used). Not movable once
/// factorised: the LU refers to J.
struct NewtonMatrix {
  Eigen::MatrixXd J;
  std::optional<Eigen::PartialPivLU<Eigen::Ref<Eigen::MatrixXd>>> lu;
};

/// Damped Newton / chord iteration on one grid (see BalanceTrim.hpp). z is updated in place;
/// a factorisation already in `nm` (same size) is used first, as a stale one.
NewtonResult newton(Balance& b, Eigen::VectorXd& z, double tol, int max_iterations,
                    NewtonMatrix& nm) {
  NewtonResult r;
  Sweep s;
  Eigen::VectorXd F, Ft, zt;
  if (!b.sweep(z, s)) {
    r.message = "the right-hand side failed at the starting point";
    return r;
  }
  b.residual(z, s, F);
  double norm = F.cwiseAbs().maxCoeff();
  if (nm.J.rows() != b.size()) {
    nm.lu.reset();
    nm.J.resize(b.size(), b.size());
  }
  bool fresh = false, have = nm.lu.has_value();
  for (r.iterations = 0; r.iterations < max_iterations; ++r.iterations) {
    if (!have) {
      if (!b.jacobian(z, nm.J)) {
        r.message = "the right-hand side failed in a Jacobian sweep";
        break;
      }
      nm.lu.emplace(nm.J);
      ++r.jacobians;
      have = fresh = true;
    }
    const Eigen::VectorXd dz = nm.lu->solve(-F);
    if (!dz.allFinite()) {
      r.message = "singular Newton matrix";
      break;
    }
    double t = 1.0;
    bool accepted = false;
    for (int half = 0; half <= 10; ++half, t *= 0.5) {
      zt = z + t * dz;
      if (b.sweep(zt, s)) {
        b.residual(zt, s, Ft);
        const double nt = Ft.cwiseAbs().maxCoeff();
        if (nt < norm || (nt <= tol && norm <= tol)) {
          accepted = true;
          const double rate = nt / norm;
          const double step = t * dz.cwiseAbs().maxCoeff();
          z = zt;
          F = Ft;
          norm = nt;
          if (norm <= tol && step <= tol) {
            r.converged = true;
            r.residual = norm;
            r.means = b.means(s);
            ++r.iterations;
            r.message = "converged";
            return r;
          }
          if (rate > kChordRate) have = false;  // slow: renew the Jacobian next time
          fresh = false;
          break;
        }
      }
      if (!fresh) break;  // a stale Jacobian: renew it before shortening the step
    }
    if (!accepted) {
      if (fresh) {
        r.message = "the line search could not lower the residual";
        break;
      }
      have = false;  // retry from the same point with a fresh Jacobian
    }
  }
  r.residual = norm;
  if (r.message.empty()) r.message = "maximum iterations reached";
  return r;
}

/// Aliasing error estimate of the solution z of `b`: the Newton step that the same equations
/// with the finer oversampling of `finer` would take from z (rad, over the coordinates and
/// the trim parameters). Returns +inf when the sweep fails.
double aliasing_estimate(Balance& finer, const Eigen::VectorXd& z, NewtonMatrix& nm,
                         const std::vector<StateInfo>& info) {
  Sweep s;
  if (!finer.sweep(z, s)) return std::numeric_limits<double>::infinity();
  Eigen::VectorXd F;
  finer.residual(z, s, F);
  const Eigen::VectorXd dz = nm.lu->solve(-F);
  const int n = static_cast<int>(info.size());
  double e = 0.0;
  for (int i = 0; i < dz.size(); ++i) {
    const bool state = i < dz.size() - finer.parameters();
    if (state && info[i % n].is_rate) continue;
    e = std::max(e, std::abs(dz(i)) / (state ? info[i % n].scale : 1.0));
  }
  return e;
}

std::vector<Eigen::VectorXd> fourier_orbit(const Eigen::VectorXd& z, int P, int n) {
  std::vector<Eigen::VectorXd> X(P);
  for (int j = 0; j < P; ++j) X[j] = z.segment(j * n, n);
  return X;
}

double truncation_estimate(const std::vector<Eigen::VectorXd>& X,
                           const std::vector<StateInfo>& info) {
  const TrigInterpolant f(X);
  const int H = f.harmonics();
  const Eigen::VectorXd top = f.amplitude(H) + f.amplitude(H - 1);
  double t = 0.0;
  for (int i = 0; i < top.size(); ++i)
    if (!info[i].is_rate) t = std::max(t, top(i) / info[i].scale);
  return t;
}

}  // namespace

bool trim_rotor_balance(const RotorModel& model, const TrimProblem& problem,
                        const RotorInputs& guess, const TrimOptions& opt, TrimSolution& sol) {
  const auto t_start = std::chrono::steady_clock::now();
  long rhs_count = 0;
  const TrimUnknowns u = trim_unknowns(model, problem);
  double induced = 0.0;
  RotorInputs in = initial_inputs(model, problem, u, guess, &induced);
  const int n = model.size();
  const bool adaptive = opt.balance_harmonics <= 0;
  int H = adaptive ? kFirstHarmonics : opt.balance_harmonics;

  // Current orbit: the model's starting state at every point, then the previous grid's.
  std::vector<Eigen::VectorXd> X;
  const Eigen::VectorXd x_start = model.initial_state(in, induced);
  Eigen::VectorXd p = pack_parameters(u, in);
  NewtonResult nr;
  NewtonMatrix nm;
  double trunc = 0.0, alias = 0.0;
  int q = opt.balance_oversampling;
  int total_iterations = 0;
  const int max_iterations =
      opt.balance_max_iterations > 0 ? opt.balance_max_iterations : opt.max_iterations;
  std::ostringstream log;
  for (;;) {
    const FourierGrid grid = fourier_grid(H);
    Eigen::VectorXd z = Eigen::VectorXd::Zero(grid.points * n + u.size());
    if (!X.empty()) {
      const auto Xr = resample(X, grid.points);
      for (int j = 0; j < grid.points; ++j) z.segment(j * n, n) = Xr[j];
    } else {
      for (int j = 0; j < grid.points; ++j) z.segment(j * n, n) = x_start;
    }
    z.tail(u.size()) = p;
    for (;;) {  // oversampling until the aliasing estimate meets the tolerance
      Balance b(model, problem, u, in, grid, q, rhs_count);
      nr = newton(b, z, opt.tolerance, max_iterations, nm);
      total_iterations += nr.iterations;
      log << "H=" << H << " q=" << q << ": " << nr.message << " in " << nr.iterations
          << " iterations (" << nr.jacobians << " Jacobians), residual " << nr.residual;
      if (!nr.converged) break;
      Balance finer(model, problem, u, in, grid, 2 * q + 1, rhs_count);
      alias = aliasing_estimate(finer, z, nm, model.states());
      log << ", aliasing " << alias << " rad";
      sol.balance_states = b.fine_orbit(z);
      if (alias <= opt.aliasing_tolerance || 2 * q + 1 > kMaxOversampling) break;
      q = 2 * q + 1;
      log << "; ";
    }
    if (!nr.converged) break;
    X = fourier_orbit(z, grid.points, n);
    p = z.tail(u.size());
    apply_parameters(u, p, in);
    trunc = truncation_estimate(X, model.states());
    log << ", truncation " << trunc << " rad";
    if (!adaptive || trunc <= opt.truncation_tolerance || 2 * H > kMaxHarmonics) break;
    H *= 2;
    nm.lu.reset();
    log << "; ";
  }

  sol.method = "harmonic_balance";
  sol.converged = nr.converged;
  sol.summary.iterations = total_iterations;
  sol.summary.residual_norm = nr.residual;
  sol.summary.termination = nr.converged ? "ok" : "failed";
  sol.summary.message = "harmonic balance: " + log.str();
  if (nr.converged) {
    sol.inputs = in;
    sol.balance_harmonics = H;
    sol.balance_oversampling = q;
    sol.truncation = trunc;
    sol.aliasing = alias;
    sol.x0 = X.front();
    // Loads at the output azimuths from the interpolated orbit.
    const int K = samples_per_rev(opt.samples, model.config().blades);
    const TrigInterpolant orbit(X);
    PeriodicSamples& S = sol.samples;
    S.psi.resize(K);
    S.x.resize(K);
    for (int k = 0; k < K; ++k) {
      S.psi[k] = units::kTwoPi * k / K;
      orbit.evaluate(S.psi[k], S.x[k]);
    }
    sample_loads(model, in, S);
    S.end_state = X.front();
    sol.performance = performance(model, S);
    // The collocation means replace the sampled ones (they are what the residuals met).
    sol.performance.CT = nr.means.CT;
    sol.performance.CQ = nr.means.CQ;
    sol.performance.beta0 = nr.means.beta0;
    sol.performance.beta1c = nr.means.beta1c;
    sol.performance.beta1s = nr.means.beta1s;
  }
  sol.summary.rhs_evaluations = rhs_count;
  sol.summary.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return sol.converged;
}

std::vector<Eigen::MatrixXd> orbit_jacobians(const RotorModel& model, const RotorInputs& inputs,
                                             const std::vector<Eigen::VectorXd>& orbit,
                                             double fd_eps, long& evaluations) {
  const int P = static_cast<int>(orbit.size());
  std::vector<Eigen::MatrixXd> A(P);
  RotorWorkspace ws = model.workspace();
  for (int j = 0; j < P; ++j) {
    const double psi = units::kTwoPi * j / P;
    if (!model.jacobian(psi, orbit[j], inputs, fd_eps, A[j], ws, evaluations))
      throw PhysicsError("the right-hand side failed at a collocation point of the orbit");
  }
  return A;
}

}  // namespace rotorsweep::rotor
