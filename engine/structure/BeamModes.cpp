#include "engine/structure/BeamModes.hpp"

#include <algorithm>
#include <cmath>

#include "engine/core/SpecError.hpp"

namespace rotorsweep::structure {

std::vector<BeamMode> beam_modes(const BeamFiniteElements& beam, int count) {
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(beam.stiffness(), beam.mass());
  if (es.info() != Eigen::Success) throw PhysicsError("beam modes: eigensolver failed");
  const int n = beam.num_dofs();
  const int m = count <= 0 || count > n ? n : count;
  std::vector<BeamMode> out(m);
  std::array<int, 4> numbered{0, 0, 0, 0};
  for (int k = 0; k < m; ++k) {
    BeamMode& mode = out[k];
    const double lam = es.eigenvalues()(k);
    mode.frequency = lam >= 0.0 ? std::sqrt(lam) : -std::sqrt(-lam);
    mode.shape = es.eigenvectors().col(k);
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
