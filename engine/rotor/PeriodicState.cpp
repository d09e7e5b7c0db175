#include "engine/rotor/PeriodicState.hpp"

#include <cmath>

#include "engine/core/Units.hpp"

namespace rotorsweep::rotor {

int samples_per_rev(int min_points, int blades) {
  const int k = (min_points + blades - 1) / blades;
  return std::max(1, k) * blades;
}

PeriodicSamples sample_revolution(const RotorModel& model, const RotorInputs& inputs,
                                  CvodeIntegrator& integrator, const Eigen::VectorXd& x0, int K) {
  PeriodicSamples s;
  s.psi.resize(K);
  for (int k = 0; k < K; ++k) s.psi[k] = units::kTwoPi * k / K;
  if (model.period(inputs) == 0.0) {
    s.x.assign(K, x0);
    s.end_state = x0;
  } else {
    std::vector<double> out(s.psi.begin() + 1, s.psi.end());
    out.push_back(units::kTwoPi);
    std::vector<Eigen::VectorXd> xs;
    integrator.integrate_sampled(0.0, x0, out, xs);
    s.x.reserve(K);
    s.x.push_back(x0);
    for (int k = 0; k + 1 < K; ++k) s.x.push_back(xs[k]);
    s.end_state = xs.back();
  }
  sample_loads(model, inputs, s);
  return s;
}

void sample_loads(const RotorModel& model, const RotorInputs& inputs, PeriodicSamples& s) {
  const int K = static_cast<int>(s.psi.size());
  const int S = model.layout().blades;
  const bool constant = model.period(inputs) == 0.0;
  RotorWorkspace ws = model.workspace();
  s.loads.clear();
  s.all_loads.assign(S > 1 ? S : 0, {});
  for (int m = 0; m < S; ++m) {
    std::vector<BladeLoads> L;
    L.reserve(K);
    for (int k = 0; k < K; ++k) {
      // Constant coefficients: the blade loads are the same at every azimuth.
      if (constant && k > 0)
        L.push_back(L.front());
      else
        L.push_back(model.blade_loads(s.psi[k], s.x[k], inputs, m, ws));
    }
    if (m == 0) s.loads = L;
    if (S > 1) s.all_loads[m] = std::move(L);
  }
}

void hub_loads(const RotorModel& model, const PeriodicSamples& samples,
               std::vector<Eigen::Vector3d>& force, std::vector<Eigen::Vector3d>& moment) {
  const int K = static_cast<int>(samples.psi.size());
  const int N = model.config().blades;
  const int step = K / N;
  const double factor = model.coefficient_factor() / N;
  force.assign(K, Eigen::Vector3d::Zero());
  moment.assign(K, Eigen::Vector3d::Zero());
  const bool every_blade = !samples.all_loads.empty();
  for (int k = 0; k < K; ++k) {
    for (int m = 0; m < N; ++m) {
      // Blade m at psi_k sits at azimuth psi_k + 2 pi m / N = psi_j.
      const int j = (k + m * step) % K;
      const BladeLoads& L = every_blade ? samples.all_loads[m][k] : samples.loads[j];
      const double psi = samples.psi[j];
      const double c = std::cos(psi), s = std::sin(psi);
      Eigen::Matrix3d R;
      R << c, -s, 0, s, c, 0, 0, 0, 1;  // rotating (radial, lead, up) -> fixed (aft, stbd, up)
      force[k] += factor * (R * L.force);
      moment[k] += factor * (R * L.moment);
    }
  }
}

RotorPerformance performance(const RotorModel& model, const PeriodicSamples& samples) {
  RotorPerformance p;
  std::vector<Eigen::Vector3d> F, M;
  hub_loads(model, samples, F, M);
  const int K = static_cast<int>(F.size());
  Eigen::Vector3d Fm = Eigen::Vector3d::Zero(), Mm = Eigen::Vector3d::Zero();
  for (int k = 0; k < K; ++k) {
    Fm += F[k] / K;
    Mm += M[k] / K;
  }
  p.CT = Fm.z();
  p.CH = Fm.x();
  p.CY = Fm.y();
  p.CMx = Mm.x();
  p.CMy = Mm.y();
  p.CQ = -Mm.z();
  for (int k = 0; k < K; ++k) {
    const double c = std::cos(samples.psi[k]), s = std::sin(samples.psi[k]);
    const auto& L = samples.loads[k];
    p.beta0 += L.beta / K;
    p.beta1c += 2.0 * L.beta * c / K;
    p.beta1s += 2.0 * L.beta * s / K;
    p.zeta0 += L.zeta / K;
    p.zeta1c += 2.0 * L.zeta * c / K;
    p.zeta1s += 2.0 * L.zeta * s / K;
  }
  return p;
}

}  // namespace rotorsweep::rotor
