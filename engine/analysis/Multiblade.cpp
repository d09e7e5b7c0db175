#include "engine/analysis/Multiblade.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

namespace rotorsweep::analysis {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// "blade2.flap" -> "flap".
std::string local_name(const std::string& name) {
  const auto dot = name.find('.');
  return name.rfind("blade", 0) == 0 && dot != std::string::npos ? name.substr(dot + 1) : name;
}
}  // namespace

MultibladeCoordinates::MultibladeCoordinates(const std::vector<StateInfo>& states)
    : n_(static_cast<int>(states.size())) {
  int N = 0;
  for (const auto& s : states) N = std::max(N, s.blade + 1);
  if (N < 1) throw std::invalid_argument("multiblade coordinates: no blade states");
  N_ = N;
  index_.assign(N, {});
  for (int i = 0; i < n_; ++i) {
    if (states[i].blade >= 0)
      index_[states[i].blade].push_back(i);
    else
      rotor_level_.push_back(i);
  }
  local_ = static_cast<int>(index_[0].size());
  for (int k = 1; k < N; ++k)
    if (static_cast<int>(index_[k].size()) != local_)
      throw std::invalid_argument("multiblade coordinates: blades with different layouts");
  const int H = (N - 1) / 2;
  for (int j = 0; j < local_; ++j) {
    const StateInfo& s = states[index_[0][j]];
    const std::string base = local_name(s.name);
    std::vector<std::pair<int, std::string>> kinds = {{0, ".collective"}};
    for (int h = 1; h <= H; ++h) {
      kinds.push_back({h, ".cos" + std::to_string(h)});
      kinds.push_back({-h, ".sin" + std::to_string(h)});
    }
    if (N % 2 == 0 && N > 1) kinds.push_back({N, ".differential"});
    for (const auto& [kind, suffix] : kinds) {
      columns_.push_back({j, kind});
      names_.push_back(base + suffix);
      dof_.push_back(s.component == "aero" ? "" : s.dof);
      scale_.push_back(s.scale > 0.0 ? s.scale : 1.0);
    }
  }
  for (int i : rotor_level_) {
    columns_.push_back({i, kRotorLevel});
    names_.push_back(states[i].name);
    dof_.push_back(states[i].dof);
    scale_.push_back(states[i].scale > 0.0 ? states[i].scale : 1.0);
  }
}

double MultibladeCoordinates::coefficient(int kind, double psi_k) const {
  if (kind == 0) return 1.0;
  if (kind == N_) return 0.0;  // the differential is (-1)^k, set by the caller
  return kind > 0 ? std::cos(kind * psi_k) : std::sin(-kind * psi_k);
}

double MultibladeCoordinates::coefficient_rate(int kind, double psi_k) const {
  if (kind == 0 || kind == N_) return 0.0;
  return kind > 0 ? -kind * std::sin(kind * psi_k) : -kind * std::cos(-kind * psi_k);
}

Eigen::MatrixXd MultibladeCoordinates::transform(double psi) const {
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(n_, n_);
  for (int c = 0; c < n_; ++c) {
    const Column& col = columns_[c];
    if (col.kind == kRotorLevel) {
      T(col.local, c) = 1.0;
      continue;
    }
    for (int k = 0; k < N_; ++k) {
      const double psi_k = psi + kTwoPi * k / N_;
      T(index_[k][col.local], c) =
          col.kind == N_ ? (k % 2 == 0 ? 1.0 : -1.0) : coefficient(col.kind, psi_k);
    }
  }
  return T;
}

Eigen::MatrixXd MultibladeCoordinates::transform_rate(double psi) const {
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n_, n_);
  for (int c = 0; c < n_; ++c) {
    const Column& col = columns_[c];
    if (col.kind == kRotorLevel) continue;
    for (int k = 0; k < N_; ++k)
      D(index_[k][col.local], c) = coefficient_rate(col.kind, psi + kTwoPi * k / N_);
  }
  return D;
}

Eigen::MatrixXd MultibladeCoordinates::fixed_frame_matrix(const Eigen::MatrixXd& A,
                                                          double psi) const {
  const Eigen::MatrixXd T = transform(psi);
  return T.partialPivLu().solve(A * T - transform_rate(psi));
}

std::string MultibladeCoordinates::label(const Eigen::VectorXcd& z, const Eigen::VectorXd& share,
                                         double omega_F) const {
  // Dominant family: the (local dof, coordinate kind) with the largest participation, the
  // rate of a dof counted with its displacement.
  std::map<std::pair<std::string, int>, double> family;
  std::map<std::pair<std::string, int>, int> first;
  for (int c = 0; c < n_; ++c) {
    if (dof_[c].empty()) continue;
    const int kind = columns_[c].kind == kRotorLevel ? kRotorLevel + c : std::abs(columns_[c].kind);
    const auto key = std::make_pair(dof_[c], kind);
    family[key] += share(c);
    if (!first.count(key)) first[key] = c;
  }
  int best = -1;
  double best_share = -1.0;
  for (const auto& [key, v] : family)
    if (v > best_share) {
      best_share = v;
      best = first[key];
    }
  const Column& col = columns_[best];
  if (col.kind == kRotorLevel) {
    std::string name = names_[best];
    const auto dot = name.find('.');
    return "inflow_" + (dot == std::string::npos ? name : name.substr(dot + 1));
  }
  const std::string& dof = dof_[best];
  if (col.kind == 0) return dof + "_collective";
  if (col.kind == N_) return dof + "_differential";
  const int h = std::abs(col.kind);
  // The cosine and sine components of the same local state and harmonic.
  std::complex<double> cc, ss;
  for (int c = 0; c < n_; ++c) {
    if (columns_[c].local != col.local || columns_[c].kind == kRotorLevel) continue;
    if (columns_[c].kind == h) cc = z(c);
    if (columns_[c].kind == -h) ss = z(c);
  }
  const std::string harmonic = h >= 2 ? "_cyclic" + std::to_string(h) : "";
  const double whirl = (std::conj(cc) * ss).imag();
  if (omega_F <= 0.0 || std::abs(whirl) < 1e-12 * (std::norm(cc) + std::norm(ss)))
    return dof + (h >= 2 ? harmonic : std::string("_cyclic"));
  const bool forward = whirl < 0.0;
  return dof + harmonic + (forward && omega_F > h ? "_progressive" : "_regressive");
}

std::vector<FixedFrameMode> MultibladeCoordinates::modes(const Eigen::MatrixXd& A_F) const {
  const Eigen::EigenSolver<Eigen::MatrixXd> es(A_F);
  const Eigen::MatrixXcd W = es.eigenvectors().inverse();  // left eigenvectors (rows)
  std::vector<FixedFrameMode> out;
  for (int i = 0; i < A_F.rows(); ++i) {
    const std::complex<double> l = es.eigenvalues()(i);
    if (l.imag() < 0.0) continue;
    const Eigen::VectorXcd v = es.eigenvectors().col(i);
    // Participation factors |w_c v_c|: independent of the coordinates' scaling.
    Eigen::VectorXd share(A_F.rows());
    for (int c = 0; c < A_F.rows(); ++c) share(c) = std::abs(W(i, c) * v(c));
    out.push_back({l, label(v, share, l.imag()), v});
  }
  return out;
}

FixedFrameLabel MultibladeCoordinates::fixed_frame_label(const StabilityMode& m) const {
  if (m.eigenvector.size() != n_)
    throw std::invalid_argument("fixed_frame_label: eigenvector of the wrong size");
  const double omega_R = m.frequency_per_rev;
  std::string family;
  double best_part = -1.0;
  for (const auto& [k, v] : m.participation)
    if (v > best_part) {
      best_part = v;
      family = k;
    }
  const Eigen::VectorXcd z = transform(0.0).partialPivLu().solve(m.eigenvector);
  // Rotor-level (inflow) mode: the largest rotor-level coordinate names it.
  int best = -1;
  double best_amp = -1.0;
  for (int c = 0; c < n_; ++c) {
    if (columns_[c].kind != kRotorLevel || dof_[c] != family) continue;
    const double a = std::norm(z(c) / scale_[c]);
    if (a > best_amp) {
      best_amp = a;
      best = c;
    }
  }
  if (best >= 0) {
    const std::string& name = names_[best];
    const auto dot = name.find('.');
    return {"inflow_" + (dot == std::string::npos ? name : name.substr(dot + 1)), omega_R};
  }
  // Blade mode: the coordinate kind (|kind|) of the family with the largest amplitude.
  std::map<int, double> amplitude;
  for (int c = 0; c < n_; ++c)
    if (columns_[c].kind != kRotorLevel && dof_[c] == family)
      amplitude[std::abs(columns_[c].kind)] += std::norm(z(c) / scale_[c]);
  int kind = 0;
  best_amp = -1.0;
  for (const auto& [k, a] : amplitude)
    if (a > best_amp) {
      best_amp = a;
      kind = k;
    }
  if (family.empty() || amplitude.empty()) return {"mode", omega_R};
  if (kind == 0) return {family + "_collective", omega_R};
  if (kind == N_) return {family + "_differential", omega_R};
  // Blade waves e^{+i h psi_k} (plus) and e^{-i h psi_k} (minus), summed over the family's
  // local states.
  double plus = 0.0, minus = 0.0;
  for (int c = 0; c < n_; ++c) {
    if (columns_[c].kind != kind || dof_[c] != family) continue;
    for (int d = 0; d < n_; ++d) {
      if (columns_[d].kind != -kind || columns_[d].local != columns_[c].local) continue;
      const std::complex<double> cc = z(c) / scale_[c], ss = z(d) / scale_[d];
      const std::complex<double> i(0.0, 1.0);
      plus += std::norm(0.5 * (cc - i * ss));
      minus += std::norm(0.5 * (cc + i * ss));
    }
  }
  const std::string harmonic = kind >= 2 ? "_cyclic" + std::to_string(kind) : "";
  if (std::abs(plus - minus) <= 1e-9 * (plus + minus))
    return {family + (kind >= 2 ? harmonic : std::string("_cyclic")), std::abs(omega_R - kind)};
  if (minus > plus) return {family + harmonic + "_progressive", omega_R + kind};
  return {family + harmonic + "_regressive", std::abs(omega_R - kind)};
}

std::vector<FixedFrameLabel> fixed_frame_labels(const std::vector<StabilityMode>& modes,
                                                const std::vector<StateInfo>& states) {
  int N = 0;
  for (const auto& s : states) N = std::max(N, s.blade + 1);
  if (N < 2) return {};
  const MultibladeCoordinates mbc(states);
  std::vector<FixedFrameLabel> out;
  out.reserve(modes.size());
  for (const auto& m : modes) out.push_back(mbc.fixed_frame_label(m));
  return out;
}

}  // namespace rotorsweep::analysis
