#include "engine/analysis/Harmonics.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rotorsweep {

double Harmonics::evaluate(double psi) const {
  double y = steady;
  for (std::size_t i = 0; i < cosine.size(); ++i) {
    const double n = static_cast<double>(i + 1);
    y += cosine[i] * std::cos(n * psi) + sine[i] * std::sin(n * psi);
  }
  return y;
}

Harmonics harmonics(const std::vector<double>& samples, int n_harmonics) {
  const long M = static_cast<long>(samples.size());
  if (M < 1 || n_harmonics < 0 || 2L * n_harmonics > M)
    throw std::invalid_argument("harmonics: need 0 <= n_harmonics <= samples / 2");
  Harmonics h;
  for (long k = 0; k < M; ++k) h.steady += samples[k];
  h.steady /= static_cast<double>(M);
  h.cosine.assign(n_harmonics, 0.0);
  h.sine.assign(n_harmonics, 0.0);
  const double dpsi = 2.0 * std::numbers::pi / static_cast<double>(M);
  for (int n = 1; n <= n_harmonics; ++n) {
    double a = 0.0, b = 0.0;
    for (long k = 0; k < M; ++k) {
      const double angle = dpsi * static_cast<double>((n * k) % M);
      a += samples[k] * std::cos(angle);
      b += samples[k] * std::sin(angle);
    }
    const bool nyquist = 2L * n == M;
    h.cosine[n - 1] = (nyquist ? 1.0 : 2.0) * a / static_cast<double>(M);
    h.sine[n - 1] = nyquist ? 0.0 : 2.0 * b / static_cast<double>(M);
  }
  return h;
}

std::vector<Harmonics> harmonics(const std::vector<Eigen::VectorXd>& samples, int n_harmonics) {
  std::vector<Harmonics> out;
  if (samples.empty()) return out;
  const int n = static_cast<int>(samples.front().size());
  std::vector<double> y(samples.size());
  for (int i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < samples.size(); ++k) {
      if (samples[k].size() != n) throw std::invalid_argument("harmonics: ragged samples");
      y[k] = samples[k][i];
    }
    out.push_back(harmonics(y, n_harmonics));
  }
  return out;
}

}  // namespace rotorsweep
