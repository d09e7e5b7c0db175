#pragma once
/// \file CvodeIntegrator.hpp
/// RAII integrator of an OdeSystem over azimuth with CVODE (from the CVODES library).

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/Budget.hpp"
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
  /// Work limit checked in the right-hand-side callback, or null for none (not owned: it must
  /// outlive the integrate calls). The right-hand-side count and the stop request are checked
  /// at every evaluation, the clock every 64 evaluations and at the start of each call. When a
  /// limit is reached the callback returns a fatal code and the integrate call throws
  /// BudgetExceeded naming the limit. The count compared with Budget::max_rhs is
  /// `budget_rhs_used` plus this integrator's evaluations since construction (rhs_evaluations()).
  /// Integrators on several threads may share one Budget: they only read it (the stop flag is
  /// atomic), each counting its own evaluations.
  const Budget* budget = nullptr;
  /// Right-hand sides already spent on `budget` elsewhere (by other integrators or solvers of
  /// the same analysis) before this integrator's first evaluation.
  long budget_rhs_used = 0;
};

/// One located event of a switching system (OdeSystem::num_events() > 0).
struct IntegratorEvent {
  double psi = 0.0;   ///< azimuth of the event (rad), where CVODE located g_index = 0
  int index = 0;      ///< which event function, 0 .. num_events() - 1
  int direction = 0;  ///< +1 g rose through zero, -1 it fell (in the direction of integration)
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
/// (e.g. "CV_TOO_MUCH_WORK"), the azimuth reached and CVODE's and the rhs's messages; when the
/// options' Budget ended the call, BudgetExceeded (a PhysicsError) naming the limit.
///
/// **Events.** For a system with num_events() > 0 the integrator enables CVODE's root finding
/// (CVodeRootInit, with the system's event_direction() filters). At each located root it stops
/// at the root's azimuth (CVODE's end of the bracketing interval, where g has its new sign, to
/// within CVODE's root tolerance of about 100 unit roundoffs of |psi| + |h|), records one
/// IntegratorEvent per triggered function, calls OdeSystem::on_event() (which may switch the
/// mode and modify x), then, if x or the system's mode() changed, restarts CVODE there
/// (CVodeReInit: a fresh first-order step, so no multistep history crosses the switch), and
/// continues to the requested end or outputs. A monitoring event (nothing changed) does not
/// restart: the steps, hence the bytes of the result, are those without the event. A restart
/// costs accuracy (the order builds up again from 1: with rtol 1e-10 a few restarts add
/// errors of order 1e-9 to the state) as well as right-hand sides. An event function already
/// zero at the start of a call or restart is inactive until it moves away from zero (CVODE's
/// rule), so a restart on the switching surface does not stop again. An event at an output
/// azimuth (to a few ulps) is handled before the output is taken: the output is the state
/// after the event. `max_steps` bounds the steps of the whole call over all restarts.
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

  /// Events located by the last integrate call, in the order met (several at one azimuth are
  /// in order of index); empty for a system without events. Cleared at the start of each call.
  const std::vector<IntegratorEvent>& events_of_last_call() const;

  /// Right-hand-side evaluations made by CVODE through this integrator since construction
  /// (including the difference-quotient Jacobian's), all calls together; a call refused by
  /// the budget is not counted.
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
