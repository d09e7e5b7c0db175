#pragma once
/// \file PeriodicResponse.hpp
/// Samples of a periodic orbit of an OdeSystem. The orbit itself (shooting, harmonic balance
/// or equilibrium, with or without parameters) is found by solve_periodic_orbit
/// (PeriodicSolver.hpp); BoundSystem (engine/core/BoundSystem.hpp) makes an OdeSystem of a
/// ParametricSystem with its parameters for sampling.

#include <Eigen/Dense>
#include <vector>

#include "engine/core/CvodeIntegrator.hpp"
#include "engine/core/OdeSystem.hpp"

namespace rotorsweep {

/// States at psi_k = T k / n_points, k = 0..n_points-1, along the orbit from x0 at psi = 0
/// (T = sys.period(), or 2 pi for constant coefficients): psi_k = 2 pi k / n for a rotor.
std::vector<Eigen::VectorXd> sample_periodic(OdeSystem& sys, const Eigen::VectorXd& x0,
                                             int n_points, const IntegratorOptions& integ = {});

}  // namespace rotorsweep
