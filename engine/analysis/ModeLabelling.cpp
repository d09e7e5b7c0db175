#include "engine/analysis/ModeLabelling.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "engine/analysis/Assignment.hpp"

namespace rotorsweep {

namespace {

std::string family_of(const StateInfo& s) { return s.dof.empty() ? "mode" : s.dof; }

/// Shares of |v_i / scale_i|^2 over all states (the fallback measure).
std::map<std::string, double> scaled_shares(const Eigen::VectorXcd& v,
                                            const std::vector<StateInfo>& states) {
  std::map<std::string, double> share;
  double total = 0.0;
  for (int i = 0; i < v.size() && i < static_cast<int>(states.size()); ++i) {
    const double w = std::norm(v[i] / states[i].scale);
    share[family_of(states[i])] += w;
    total += w;
  }
  if (total > 0.0)
    for (auto& [family, w] : share) w /= total;
  return share;
}

}  // namespace

std::map<std::string, double> participation(const Eigen::VectorXcd& v, const Eigen::VectorXcd& w,
                                            const std::vector<StateInfo>& states) {
  std::map<std::string, double> share;
  for (const auto& s : states) share[family_of(s)] = 0.0;
  double total = 0.0;
  const int n = std::min<int>(
      {static_cast<int>(v.size()), static_cast<int>(w.size()), static_cast<int>(states.size())});
  for (int i = 0; i < n; ++i) {
    const double p = std::abs(w[i] * v[i]);
    share[family_of(states[i])] += p;
    total += p;
  }
  if (!(total > 0.0) || !std::isfinite(total)) return scaled_shares(v, states);
  for (auto& [family, p] : share) p /= total;
  return share;
}

Eigen::MatrixXcd left_eigenvectors(const Eigen::MatrixXcd& V) {
  return V.partialPivLu().inverse().transpose();
}

StabilityMode make_mode(std::complex<double> exponent, std::complex<double> multiplier,
                        const Eigen::VectorXcd& eigenvector, const Eigen::VectorXcd& left,
                        const std::vector<StateInfo>& states, bool pair) {
  StabilityMode m;
  m.multiplier = multiplier;
  m.sigma = exponent.real();
  m.frequency_per_rev = exponent.imag();
  m.pair = pair;
  const double r = std::hypot(m.sigma, m.frequency_per_rev);
  m.damping_ratio = r > 0.0 ? -m.sigma / r : 0.0;
  Eigen::VectorXcd v = eigenvector;
  const double norm = v.norm();
  if (norm > 0.0) v /= norm;
  int big = 0;
  double big_w = -1.0;
  for (int i = 0; i < v.size(); ++i) {
    const double w = std::abs(v[i]) / states[i].scale;
    if (w > big_w) {
      big_w = w;
      big = i;
    }
  }
  if (v.size() > 0 && std::abs(v[big]) > 0.0) v *= std::conj(v[big]) / std::abs(v[big]);
  if (v.size() > 0) v[big] = std::abs(v[big]);  // exactly real
  m.eigenvector = v;
  m.participation = participation(eigenvector, left, states);
  return m;
}

void label_modes(std::vector<StabilityMode>& modes, const std::vector<StateInfo>& states) {
  auto key = [](const StabilityMode& m) {
    return std::make_tuple(m.frequency_per_rev, m.sigma, m.multiplier.real(), m.multiplier.imag());
  };
  std::stable_sort(modes.begin(), modes.end(),
                   [&](const StabilityMode& a, const StabilityMode& b) { return key(a) < key(b); });

  // Slots: one per state, named by family; units: one per eigenvalue (two per pair).
  std::vector<std::string> slot_family;
  for (const auto& s : states) slot_family.push_back(family_of(s));
  std::vector<int> unit_mode;
  for (int k = 0; k < static_cast<int>(modes.size()); ++k)
    for (int c = 0; c < (modes[k].pair ? 2 : 1); ++c) unit_mode.push_back(k);
  const int n = static_cast<int>(std::max(slot_family.size(), unit_mode.size()));
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(n, n);  // padding rows/columns weigh 0
  for (int u = 0; u < static_cast<int>(unit_mode.size()); ++u)
    for (int s = 0; s < static_cast<int>(slot_family.size()); ++s) {
      const auto& part = modes[unit_mode[u]].participation;
      const auto it = part.find(slot_family[s]);
      if (it != part.end() && std::isfinite(it->second)) W(u, s) = it->second;
    }
  const std::vector<int> slot = max_weight_assignment(W);

  std::vector<std::string> family(modes.size());
  std::vector<double> weight(modes.size(), -1.0);
  for (int u = 0; u < static_cast<int>(unit_mode.size()); ++u) {
    const int k = unit_mode[u];
    const bool real_slot = slot[u] < static_cast<int>(slot_family.size());
    const std::string f = real_slot ? slot_family[slot[u]] : "mode";
    const double w = real_slot ? W(u, slot[u]) : 0.0;
    if (w > weight[k] || (w == weight[k] && f < family[k])) {
      weight[k] = w;
      family[k] = f;
    }
  }
  std::map<std::string, int> count;
  for (std::size_t k = 0; k < modes.size(); ++k)
    modes[k].label = family[k] + std::to_string(++count[family[k]]);
}

}  // namespace rotorsweep
