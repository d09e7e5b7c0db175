#pragma once
/// \file PeriodicState.hpp
/// The periodic steady state of a rotor sampled over one revolution, and what follows from
/// it: hub loads, rotor coefficients, flapping.

#include <Eigen/Dense>
#include <vector>

#include "engine/core/CvodeIntegrator.hpp"
#include "engine/rotor/BladeLoads.hpp"
#include "engine/rotor/RotorModel.hpp"

namespace rotorsweep::rotor {

/// Samples psi_k = 2 pi k / K, k = 0..K-1, of a periodic solution (K a multiple of the
/// number of blades, so that every blade's azimuth is a sample).
struct PeriodicSamples {
  std::vector<double> psi;         ///< rad
  std::vector<Eigen::VectorXd> x;  ///< states
  std::vector<BladeLoads> loads;   ///< reference blade's (simulated blade 0) loads on the hub
  /// Every simulated blade's loads, [m][k], when all blades are simulated (else empty: the
  /// blades repeat the reference blade 2 pi / N apart).
  std::vector<std::vector<BladeLoads>> all_loads;
  Eigen::VectorXd end_state;  ///< x(2 pi) (equals x(0) when periodic)
};

/// Rotor coefficients and first harmonics (fixed-frame means over the revolution).
struct RotorPerformance {
  double CT = 0.0;   ///< thrust coefficient (along the shaft, up)
  double CH = 0.0;   ///< H force (in the hub plane, aft)
  double CY = 0.0;   ///< side force (toward the advancing side)
  double CMx = 0.0;  ///< rolling moment about x (aft), right-hand: advancing side up
  double CMy = 0.0;  ///< pitching moment about y (starboard), right-hand: positive nose up
  double CQ = 0.0;   ///< shaft torque required (= CP with Omega = 1)
  double beta0 = 0.0, beta1c = 0.0, beta1s = 0.0;  ///< flapping harmonics, rad
  double zeta0 = 0.0, zeta1c = 0.0, zeta1s = 0.0;  ///< lag harmonics, rad
};

/// Number of samples per rev: at least `min_points`, a multiple of the blade count.
int samples_per_rev(int min_points, int blades);

/// Integrates one revolution from x0 with outputs at the K sample azimuths and evaluates
/// the loads there. For a constant-coefficient model (period 0) x0 is an equilibrium and
/// the samples are x0 itself.
/// `integrator` integrates the model with these inputs (a RotorOde).
PeriodicSamples sample_revolution(const RotorModel& model, const RotorInputs& inputs,
                                  CvodeIntegrator& integrator, const Eigen::VectorXd& x0, int K);

/// The loads at every sample of states `x` at azimuths `psi` (fills loads and, with every
/// blade simulated, all_loads).
void sample_loads(const RotorModel& model, const RotorInputs& inputs, PeriodicSamples& samples);

/// Fixed-frame coefficients from the samples: hub loads of all N blades; flapping and lag
/// harmonics of the reference blade.
RotorPerformance performance(const RotorModel& model, const PeriodicSamples& samples);

/// Fixed-frame hub force and moment (coefficient form) at each sample azimuth: the sum over
/// blades m of the rotated loads of blade m, each blade's own loads when all are simulated,
/// else the reference blade's at psi_k + 2 pi m / N.
void hub_loads(const RotorModel& model, const PeriodicSamples& samples,
               std::vector<Eigen::Vector3d>& force, std::vector<Eigen::Vector3d>& moment);

}  // namespace rotorsweep::rotor
