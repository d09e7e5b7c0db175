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

}  // namespace rotorsweep::structure
