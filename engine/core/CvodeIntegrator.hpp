#pragma once
/// \file CvodeIntegrator.hpp
/// RAII integrator of an OdeSystem over azimuth with CVODE (from the CVODES library).

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/OdeSystem.hpp"

namespace rotorsweep {

/// Integration options. Tolerances follow CVODE's mixed error test: the weight of state i is
/// 1 / (rtol |x_i| + atol * states()[i].scale), so `atol` is relative to each state's typical
/// magnitude and the same options suit states of very different size.
struct IntegratorOptions {
  double rtol = 1e-10;           ///< relative tolerance (dimensionless)
  double atol = 1e-12;           ///< absolute tolerance, in units of each state's scale
  std::string method = "adams";  ///< "adams" (nonstiff, orders 1-12) or "bdf" (stiff, 1-5)
  /// Nonlinear solver of each implicit step: "newton" (dense direct linear solver, CVODE's
  /// difference-quotient Jacobian; robust, required for stiff systems) or "fixed_point"
  /// (functional iteration: no Jacobian, cheapest for nonstiff systems with "adams").
  std::string nonlinear_solver = "newton";
  long max_steps = 200000;  ///< maximum number of steps of one integrate call (all outputs)
  double max_step = 0.0;    ///< maximum step in psi (rad); 0 = no limit
};

/// Integrates x' = f(psi, x) of one OdeSystem with CVODE. Owns its SunContext, state and
/// tolerance N_Vectors, the dense SUNMatrix and dense SUNLinearSolver (or the fixed-point
/// nonlinear solver) and the CVODE memory; nothing is shared with other integrators, so one
/// integrator per thread is safe.
///
/// Every integrate call re-initialises CVODE (CVodeReInit, fresh tolerances and step budget), so
/// a result depends only on the call's arguments and the options, never on earlier calls: the
/// same call gives the same bytes on any thread and in any order.
///
/// The system is referenced, not owned: it must outlive the integrator. Its rhs is called from a
/// C callback that copies the N_Vector into preallocated Eigen vectors (no allocation per call),
/// catches every exception (reported as a fatal rhs failure), forwards the rhs return code
/// (> 0 recoverable: CVODE retries with a smaller step; < 0 fatal) and treats a non-finite
/// derivative returned with code 0 as recoverable.
///
/// On failure (CVODE flag < 0) the integrate calls throw PhysicsError naming CVODE's flag
/// (e.g. "CV_TOO_MUCH_WORK"), the azimuth reached and CVODE's and the rhs's messages.
class CvodeIntegrator {
 public:
  /// Throws std::invalid_argument for unknown `method` / `nonlinear_solver`, non-positive
  /// tolerances or max_steps, a negative max_step or a system without states.
  explicit CvodeIntegrator(OdeSystem& sys, IntegratorOptions opt = {});
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;
  CvodeIntegrator(CvodeIntegrator&&) noexcept;
  CvodeIntegrator& operator=(CvodeIntegrator&&) noexcept;

  /// State at psi1 (rad) from x0 at psi0 (rad); psi1 < psi0 integrates backward. The stop time
  /// is psi1, so the result is the end of a step landing on psi1 (no interpolation).
  Eigen::VectorXd integrate(double psi0, const Eigen::VectorXd& x0, double psi1);

  /// Same, writing into `x1` (resized if needed; no allocation when already sized). `x1` may be
  /// the same object as `x0`.
  void integrate(double psi0, const Eigen::VectorXd& x0, double psi1, Eigen::VectorXd& x1);

  /// States at each azimuth of `psi_out` (rad, monotone in the direction of integration from
  /// psi0; entries equal to psi0 return x0). Outputs are exact step ends, not interpolants:
  /// before each output CVODE's stop time is set to it (CV_NORMAL with tstop), so the step
  /// sequence depends on the output grid, deterministically. `x_out` is resized to
  /// psi_out.size(). One CVodeReInit per call; `max_steps` bounds the whole call.
  void integrate_sampled(double psi0, const Eigen::VectorXd& x0, const std::vector<double>& psi_out,
                         std::vector<Eigen::VectorXd>& x_out);

  /// Right-hand-side evaluations made by CVODE through this integrator since construction
  /// (including the difference-quotient Jacobian's), all calls together.
  long rhs_evaluations() const;

  /// Internal steps taken since construction, all calls together.
  long steps() const;

  const IntegratorOptions& options() const;
  OdeSystem& system() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rotorsweep
