#include "engine/structure/TargetFrequencies.hpp"

#include <cmath>
#include <string>

#include "engine/core/SpecError.hpp"
#include "engine/structure/BeamModes.hpp"

namespace rotorsweep::structure {

namespace {

constexpr int kFlap = 0, kLag = 1, kTorsion = 2;

double& stiffness_of(BeamSection& s, int field) {
  return field == kFlap ? s.EI_flap : field == kLag ? s.EI_lag : s.GJ;
}

BeamParams scaled(const BeamParams& beam, int field, double factor) {
  BeamParams p = beam;
  for (auto& s : p.properties.sections) stiffness_of(s, field) *= factor;
  return p;
}

}  // namespace

double uncoupled_frequency(const BeamParams& beam, int field) {
  BeamParams p = beam;
  p.pitch = 0.0;
  p.fields = {false, field == kLag, field == kFlap, field == kTorsion};
  const BeamFiniteElements fe(p);
  return beam_modes(fe, 1).front().frequency;
}

void meet_target_frequencies(BeamParams& beam, const TargetFrequencies& targets) {
  const double target[3] = {targets.flap, targets.lag, targets.torsion};
  const char* name[3] = {"flap", "lag", "torsion"};
  for (int f = 0; f < 3; ++f) {
    if (!(target[f] > 0.0)) continue;
    const std::string ptr = std::string("/rotor/blade/target_frequencies_per_rev/") + name[f];
    // omega^2 is nearly affine in the factor s (exactly for a fixed mode shape, whose
    // Rayleigh quotient is the centrifugal part plus s times the elastic part): start from
    // that line through s = 0 and s = 1, then secant steps.
    const double floor = uncoupled_frequency(scaled(beam, f, 1e-9), f);
    if (target[f] <= floor * (1.0 + 1e-9))
      throw SpecError(ptr, "must exceed the centrifugal frequency " + std::to_string(floor) +
                               " /rev of this blade (a stiffness cannot be negative)");
    double s0 = 1.0, w0 = std::pow(uncoupled_frequency(beam, f), 2);
    double s1 = s0 * (target[f] * target[f] - floor * floor) / std::max(w0 - floor * floor, 1e-300);
    double w1 = std::pow(uncoupled_frequency(scaled(beam, f, s1), f), 2);
    const double goal = target[f] * target[f];
    for (int it = 0; it < 60 && std::abs(w1 - goal) > 1e-12 * goal; ++it) {
      double s2 = s1 + (goal - w1) * (s1 - s0) / (w1 - w0);
      if (!(s2 > 0.0)) s2 = 0.5 * s1;
      s0 = s1;
      w0 = w1;
      s1 = s2;
      w1 = std::pow(uncoupled_frequency(scaled(beam, f, s1), f), 2);
    }
    if (std::abs(w1 - goal) > 1e-10 * goal)
      throw PhysicsError(ptr + ": the stiffness for this frequency did not converge");
    beam = scaled(beam, f, s1);
  }
}

}  // namespace rotorsweep::structure
