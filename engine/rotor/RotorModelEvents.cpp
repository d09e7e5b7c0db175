// The section model's switching events gathered over every station of every simulated blade
// (RotorModel.hpp, "Switching events").
#include <cmath>

#include "engine/core/Units.hpp"
#include "engine/rotor/RotorModel.hpp"

namespace rotorsweep::rotor {

using structure::DofVec;

template <class F>
void RotorModel::for_each_station(double psi, int m, const Eigen::VectorXd& x,
                                  const RotorInputs& in, F&& f) const {
  std::visit(
      [&](const auto& blade, const auto& sec, const auto& inf) {
        const int d = layout_.dofs;
        const int off = layout_.blade_offset(m);
        const DofVec q = x.segment(off, d);
        const DofVec qd = x.segment(off + d, d);
        const double psi_m = psi + units::kTwoPi * m / config_.blades;
        const double cpsi = std::cos(psi_m), spsi = std::sin(psi_m);
        const auto pose = blade.pose(blade.angles(q, qd, pitch_input(in, psi_m)));
        const double mu = config_.advance_ratio;
        const double* inflow_states = x.data() + layout_.inflow_offset();
        structure::PointKinematics pk;
        for (std::size_t k = 0; k < stations_.size(); ++k) {
          const Station& st = stations_[k];
          blade.point(st.r, 0.0, pose, pk);
          const Eigen::Vector3d air(mu * cpsi, -mu * spsi,
                                    -inf.lambda(st.r, psi_m, in.lambda_i, inflow_states));
          const double* s = x.data() + layout_.aero_offset(m, static_cast<int>(k));
          f(sec, static_cast<int>(k), pk, air, st.lifting, s);
        }
      },
      blades_[m], sections_[m], inflow_);
}

int RotorModel::event_direction(int i) const {
  const int j = i % events_per_station_;
  return std::visit([&](const auto& sec) { return sec.event_direction(j); }, section_);
}

int RotorModel::events(double psi, const Eigen::VectorXd& x, const RotorInputs& in,
                       Eigen::VectorXd& g, RotorWorkspace& ws) const {
  const int e = events_per_station_, K = layout_.stations;
  if (e == 0) return 0;
  for (int m = 0; m < layout_.blades; ++m) {
    for_each_station(psi, m, x, in,
                     [&](const auto& sec, int k, const structure::PointKinematics& pk,
                         const Eigen::Vector3d& air, bool lifting, const double* s) {
                       const int st = m * K + k;
                       sec.events(pk, air, lifting, s, ws.modes[st], g.data() + st * e);
                     });
  }
  return g.allFinite() ? 0 : 1;
}

bool RotorModel::on_event(double psi, Eigen::VectorXd& x, const RotorInputs& in,
                          const std::vector<int>& triggered, RotorWorkspace& ws) const {
  const int e = events_per_station_, K = layout_.stations;
  if (e == 0) return false;
  const Eigen::VectorXd before = x;  // events are rare: the copy does not matter
  for (int m = 0; m < layout_.blades; ++m) {
    bool any = false;
    for (int i = m * K * e; i < (m + 1) * K * e && !any; ++i) any = triggered[i] != 0;
    if (!any) continue;  // no kinematics for blades without a triggered event
    for_each_station(psi, m, x, in,
                     [&](const auto& sec, int k, const structure::PointKinematics& pk,
                         const Eigen::Vector3d& air, bool lifting, const double* s) {
                       const int st = m * K + k;
                       const int* t = triggered.data() + st * e;
                       bool here = false;
                       for (int j = 0; j < e; ++j) here = here || t[j] != 0;
                       if (!here) return;
                       // The station's own states (x is not read again for this station).
                       double* sm = x.data() + (s - x.data());
                       const int next = sec.on_event(pk, air, lifting, sm, ws.modes[st], t);
                       ws.modes[st] = next;
                     });
  }
  return x != before;
}

void RotorModel::initial_modes(double psi, const Eigen::VectorXd& x, const RotorInputs& in,
                               RotorWorkspace& ws) const {
  const int K = layout_.stations;
  ws.modes.assign(static_cast<std::size_t>(layout_.blades) * K, 0);
  if (events_per_station_ == 0) return;
  for (int m = 0; m < layout_.blades; ++m) {
    for_each_station(psi, m, x, in,
                     [&](const auto& sec, int k, const structure::PointKinematics& pk,
                         const Eigen::Vector3d& air, bool lifting, const double* s) {
                       ws.modes[m * K + k] = sec.initial_mode(pk, air, lifting, s);
                     });
  }
}

}  // namespace rotorsweep::rotor
