#include "engine/analysis/ModeLabelling.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace rotorsweep {

std::map<std::string, double> participation(const Eigen::VectorXcd& v,
                                            const std::vector<StateInfo>& states) {
  std::map<std::string, double> share;
  double total = 0.0;
  for (int pass = 0; pass < 2 && total == 0.0; ++pass) {
    share.clear();
    for (int i = 0; i < v.size() && i < static_cast<int>(states.size()); ++i) {
      if (pass == 0 && states[i].is_rate) continue;
      const double w = std::norm(v[i] / states[i].scale);
      const std::string family = states[i].dof.empty() ? "mode" : states[i].dof;
      share[family] += w;
      total += w;
    }
  }
  if (total > 0.0)
    for (auto& [family, w] : share) w /= total;
  return share;
}

StabilityMode make_mode(std::complex<double> exponent, std::complex<double> multiplier,
                        const Eigen::VectorXcd& eigenvector, const std::vector<StateInfo>& states) {
  StabilityMode m;
  m.multiplier = multiplier;
  m.sigma = exponent.real();
  m.frequency_per_rev = exponent.imag();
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
  m.participation = participation(v, states);
  return m;
}

void label_modes(std::vector<StabilityMode>& modes) {
  auto key = [](const StabilityMode& m) {
    return std::make_tuple(m.frequency_per_rev, m.sigma, m.multiplier.real(), m.multiplier.imag());
  };
  std::stable_sort(modes.begin(), modes.end(),
                   [&](const StabilityMode& a, const StabilityMode& b) { return key(a) < key(b); });
  std::map<std::string, int> count;
  for (auto& m : modes) {
    std::string best = "mode";
    double best_w = -1.0;
    for (const auto& [family, w] : m.participation)  // alphabetical: ties keep the first
      if (w > best_w) {
        best_w = w;
        best = family;
      }
    m.label = best + std::to_string(++count[best]);
  }
}

}  // namespace rotorsweep
