#include "engine/core/CvodeIntegrator.hpp"

#include <cvodes/cvodes.h>
#include <cvodes/cvodes_ls.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "engine/core/BudgetExceeded.hpp"
#include "engine/core/SpecError.hpp"
#include "engine/core/SunContext.hpp"

namespace rotorsweep {

namespace {

/// CVODE's name of a return flag (CVodeGetReturnFlagName mallocs the string: freed here).
std::string flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string out = name != nullptr ? name : "CV_UNKNOWN";
  std::free(name);
  return out;
}

std::string format_psi(double psi) {
  std::ostringstream os;
  os.precision(12);
  os << psi;
  return os.str();
}

}  // namespace

struct CvodeIntegrator::Impl {
  SunContext ctx;  // declared first: destroyed after every object created with it
  OdeSystem* sys = nullptr;
  IntegratorOptions opt;
  int n = 0;
  N_Vector y = nullptr;
  N_Vector atol = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  SUNNonlinearSolver NLS = nullptr;
  void* mem = nullptr;

  Eigen::VectorXd x;     // rhs input, preallocated
  Eigen::VectorXd xdot;  // rhs output, preallocated
  long rhs_count = 0;
  long steps_done = 0;  // steps of calls before the current re-initialisation
  std::string cvode_message;
  std::string rhs_message;
  long recoverable_failures = 0;  // of the current call
  double last_recoverable_psi = 0.0;
  long call_steps = 0;  // steps of the current call before its last restart (events)

  // Events (root finding), sized at construction from sys.num_events().
  int n_events = 0;
  Eigen::VectorXd g;                    // event functions, preallocated
  std::vector<int> roots;               // CVodeGetRootInfo output
  std::vector<int> root_dir;            // CVodeSetRootDirection input
  std::vector<IntegratorEvent> events;  // of the current call
  std::string event_message;

  // Budget: set in the rhs callback when a limit is reached, reset at the start of each call.
  bool budget_hit = false;
  BudgetExceeded::Limit budget_limit = BudgetExceeded::Limit::rhs;
  long clock_countdown = 0;

  Impl(OdeSystem& s, IntegratorOptions o) : sys(&s), opt(std::move(o)), n(s.size()) {
    validate();
    try {
      create();
    } catch (...) {
      release();  // the destructor does not run for a partly constructed object
      throw;
    }
  }

  void create() {
    n_events = sys->num_events();
    if (n_events < 0) throw std::invalid_argument("CvodeIntegrator: num_events() < 0");
    g.setZero(n_events);
    roots.assign(n_events, 0);
    root_dir.assign(n_events, 0);
    for (int i = 0; i < n_events; ++i) {
      root_dir[i] = sys->event_direction(i);
      if (root_dir[i] < -1 || root_dir[i] > 1)
        throw std::invalid_argument("CvodeIntegrator: event_direction(" + std::to_string(i) +
                                    ") must be -1, 0 or +1");
    }
    x.setZero(n);
    xdot.setZero(n);
    y = N_VNew_Serial(n, ctx.get());
    atol = N_VNew_Serial(n, ctx.get());
    if (y == nullptr || atol == nullptr) throw std::runtime_error("CVODE: N_VNew_Serial failed");
    N_VConst(0.0, y);
    N_VConst(1.0, atol);
    mem = CVodeCreate(opt.method == "bdf" ? CV_BDF : CV_ADAMS, ctx.get());
    if (mem == nullptr) throw std::runtime_error("CVodeCreate failed");
    check(CVodeSetErrHandlerFn(mem, &Impl::error_handler, this), "CVodeSetErrHandlerFn");
    check(CVodeInit(mem, &Impl::rhs_callback, 0.0, y), "CVodeInit");
    check(CVodeSetUserData(mem, this), "CVodeSetUserData");
    check(CVodeSVtolerances(mem, opt.rtol, atol), "CVodeSVtolerances");
    if (opt.nonlinear_solver == "fixed_point") {
      NLS = SUNNonlinSol_FixedPoint(y, 0, ctx.get());
      if (NLS == nullptr) throw std::runtime_error("SUNNonlinSol_FixedPoint failed");
      check(CVodeSetNonlinearSolver(mem, NLS), "CVodeSetNonlinearSolver");
    } else {
      A = SUNDenseMatrix(n, n, ctx.get());
      if (A == nullptr) throw std::runtime_error("SUNDenseMatrix failed");
      LS = SUNLinSol_Dense(y, A, ctx.get());
      if (LS == nullptr) throw std::runtime_error("SUNLinSol_Dense failed");
      check(CVodeSetLinearSolver(mem, LS, A), "CVodeSetLinearSolver");
    }
    if (opt.max_step > 0.0) check(CVodeSetMaxStep(mem, opt.max_step), "CVodeSetMaxStep");
    if (n_events > 0) {
      check(CVodeRootInit(mem, n_events, &Impl::root_callback), "CVodeRootInit");
      check(CVodeSetRootDirection(mem, root_dir.data()), "CVodeSetRootDirection");
      check(CVodeSetNoInactiveRootWarn(mem), "CVodeSetNoInactiveRootWarn");
    }
  }

  ~Impl() { release(); }

  void release() noexcept {
    if (mem != nullptr) CVodeFree(&mem);
    if (NLS != nullptr) SUNNonlinSolFree(NLS);
    if (LS != nullptr) SUNLinSolFree(LS);
    if (A != nullptr) SUNMatDestroy(A);
    if (atol != nullptr) N_VDestroy(atol);
    if (y != nullptr) N_VDestroy(y);
    mem = nullptr;
    NLS = nullptr;
    LS = nullptr;
    A = nullptr;
    atol = nullptr;
    y = nullptr;
  }

  void validate() const {
    if (n <= 0) throw std::invalid_argument("CvodeIntegrator: the system has no states");
    if (opt.method != "adams" && opt.method != "bdf")
      throw std::invalid_argument("CvodeIntegrator: method must be \"adams\" or \"bdf\", not \"" +
                                  opt.method + "\"");
    if (opt.nonlinear_solver != "newton" && opt.nonlinear_solver != "fixed_point")
      throw std::invalid_argument(
          "CvodeIntegrator: nonlinear_solver must be \"newton\" or \"fixed_point\", not \"" +
          opt.nonlinear_solver + "\"");
    if (!(opt.rtol > 0.0) || !(opt.atol > 0.0))
      throw std::invalid_argument("CvodeIntegrator: rtol and atol must be > 0");
    if (opt.max_steps <= 0) throw std::invalid_argument("CvodeIntegrator: max_steps must be > 0");
    if (!(opt.max_step >= 0.0))
      throw std::invalid_argument("CvodeIntegrator: max_step must be >= 0 (0 = no limit)");
    if (opt.budget_rhs_used < 0)
      throw std::invalid_argument("CvodeIntegrator: budget_rhs_used must be >= 0");
  }

  /// Whether the budget refuses the next evaluation (or the call); remembers which limit.
  /// Cheap enough for every rhs: a
  /// counter comparison and a relaxed atomic load, the clock only every 64 calls.
  bool budget_spent() noexcept {
    if (opt.budget == nullptr) return false;
    if (budget_hit) return true;
    const Budget& b = *opt.budget;
    if (b.cancelled()) {
      budget_limit = BudgetExceeded::Limit::stop_request;
    } else if (b.max_rhs > 0 && opt.budget_rhs_used + rhs_count >= b.max_rhs) {  // no room left
      budget_limit = BudgetExceeded::Limit::rhs;
    } else if (--clock_countdown <= 0) {
      clock_countdown = 64;
      if (!b.out_of_time()) return false;
      budget_limit = BudgetExceeded::Limit::wall_time;
    } else {
      return false;
    }
    budget_hit = true;
    return true;
  }

  [[noreturn]] void throw_budget(double psi) const {
    const Budget& b = *opt.budget;
    std::string what;
    switch (budget_limit) {
      case BudgetExceeded::Limit::rhs:
        what = "more than max_rhs = " + std::to_string(b.max_rhs) + " right-hand sides (" +
               std::to_string(opt.budget_rhs_used) + " before this integrator)";
        break;
      case BudgetExceeded::Limit::wall_time:
        what = "wall time over max_wall_s = " + format_psi(b.max_wall_s) + " s";
        break;
      case BudgetExceeded::Limit::stop_request:
        what = "the stop flag was set";
        break;
    }
    throw BudgetExceeded(budget_limit,
                         what + ", integration stopped at psi = " + format_psi(psi) + " rad");
  }

  static void check(int flag, const char* what) {
    if (flag < 0) throw std::runtime_error(std::string(what) + " failed: " + flag_name(flag));
  }

  static int rhs_callback(realtype t, N_Vector yv, N_Vector ydot, void* user_data) {
    auto* self = static_cast<Impl*>(user_data);
    try {
      if (self->budget_spent()) return -1;  // refused, not counted: integrate throws
      ++self->rhs_count;
      self->x = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(yv), self->n);
      const int rc = self->sys->rhs(t, self->x, self->xdot);
      if (rc > 0) {
        ++self->recoverable_failures;
        self->last_recoverable_psi = t;
        return rc;
      }
      if (rc < 0) {
        self->rhs_message =
            "OdeSystem::rhs returned " + std::to_string(rc) + " at psi = " + format_psi(t);
        return rc;
      }
      if (self->xdot.size() != self->n) {
        self->rhs_message =
            "OdeSystem::rhs resized its output to " + std::to_string(self->xdot.size()) + " states";
        return -1;
      }
      if (!self->xdot.allFinite()) {  // recoverable: CVODE retries with a smaller step
        ++self->recoverable_failures;
        self->last_recoverable_psi = t;
        return 1;
      }
      Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(ydot), self->n) = self->xdot;
      return 0;
    } catch (const std::exception& e) {
      try {
        self->rhs_message = std::string("OdeSystem::rhs threw: ") + e.what();
      } catch (...) {
      }
      return -1;
    } catch (...) {
      try {
        self->rhs_message = "OdeSystem::rhs threw a non-standard exception";
      } catch (...) {
      }
      return -1;
    }
  }

  static int root_callback(realtype t, N_Vector yv, realtype* gout, void* user_data) {
    auto* self = static_cast<Impl*>(user_data);
    try {
      self->x = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(yv), self->n);
      const int rc = self->sys->events(t, self->x, self->g);
      if (rc != 0) {
        self->event_message =
            "OdeSystem::events returned " + std::to_string(rc) + " at psi = " + format_psi(t);
        return -1;
      }
      if (self->g.size() != self->n_events) {
        self->event_message = "OdeSystem::events resized its output to " +
                              std::to_string(self->g.size()) + " entries";
        return -1;
      }
      if (!self->g.allFinite()) {
        self->event_message = "OdeSystem::events gave a non-finite value at psi = " + format_psi(t);
        return -1;
      }
      Eigen::Map<Eigen::VectorXd>(gout, self->n_events) = self->g;
      return 0;
    } catch (const std::exception& e) {
      try {
        self->event_message = std::string("OdeSystem::events threw: ") + e.what();
      } catch (...) {
      }
      return -1;
    } catch (...) {
      try {
        self->event_message = "OdeSystem::events threw a non-standard exception";
      } catch (...) {
      }
      return -1;
    }
  }

  static void error_handler(int code, const char* /*module*/, const char* function, char* msg,
                            void* data) {
    if (code == CV_WARNING) return;  // e.g. "t + h = t": not an error, kept off stderr
    auto* self = static_cast<Impl*>(data);
    try {
      self->cvode_message = std::string(function != nullptr ? function : "CVODE") + ": " +
                            (msg != nullptr ? msg : "");
    } catch (...) {
    }
  }

  long current_steps() const {
    long nst = 0;
    if (mem != nullptr) CVodeGetNumSteps(mem, &nst);
    return nst;
  }

  /// Fresh start of a call at psi0 from x0: tolerances from the current state scales, cleared
  /// messages, events and budget flag, then a restart.
  void start_call(double psi0, const Eigen::VectorXd& x0) {
    if (x0.size() != n)
      throw std::invalid_argument("CvodeIntegrator: initial state has " +
                                  std::to_string(x0.size()) + " entries, the system " +
                                  std::to_string(n));
    const auto& info = sys->states();
    if (static_cast<int>(info.size()) != n)
      throw std::invalid_argument("CvodeIntegrator: states() does not match size()");
    if (sys->num_events() != n_events)
      throw std::invalid_argument("CvodeIntegrator: num_events() changed since construction");
    double* a = N_VGetArrayPointer(atol);
    for (int i = 0; i < n; ++i) {
      const double s = info[i].scale;
      if (!(s > 0.0) || !std::isfinite(s))
        throw std::invalid_argument("CvodeIntegrator: state " + info[i].name +
                                    " has a scale that is not a positive number");
      a[i] = opt.atol * s;
    }
    cvode_message.clear();
    rhs_message.clear();
    event_message.clear();
    recoverable_failures = 0;
    events.clear();
    budget_hit = false;
    clock_countdown = 0;  // the clock is read at the first check of the call
    if (opt.budget != nullptr && budget_spent()) throw_budget(psi0);
    restart(psi0, x0.data());
    call_steps = 0;
  }

  /// CVodeReInit at psi from x (n values): a fresh first step, no multistep history.
  void restart(double psi, const double* xs) {
    const long nst = current_steps();
    steps_done += nst;
    call_steps += nst;
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(y), n) =
        Eigen::Map<const Eigen::VectorXd>(xs, n);
    check(CVodeReInit(mem, psi, y), "CVodeReInit");
    check(CVodeSVtolerances(mem, opt.rtol, atol), "CVodeSVtolerances");
  }

  /// Integrates to psi (stop time psi), handling every event on the way, and leaves the state
  /// in y; throws PhysicsError (BudgetExceeded when the budget ended it).
  void advance(double psi) {
    for (;;) {
      const long budget = opt.max_steps - call_steps - current_steps();
      int flag = CV_TOO_MUCH_WORK;
      realtype reached = 0.0;
      if (budget > 0) {
        check(CVodeSetMaxNumSteps(mem, budget), "CVodeSetMaxNumSteps");
        check(CVodeSetStopTime(mem, psi), "CVodeSetStopTime");
        flag = CVode(mem, psi, y, &reached, CV_NORMAL);
      }
      if (flag < 0) fail(flag, psi);
      if (flag != CV_ROOT_RETURN) return;
      handle_event(reached);
      // An event at the target (to a few ulps, closer than CVODE can start a step: CV_TOO_CLOSE)
      // ends the advance: the state after the event is the result.
      if (std::abs(psi - reached) <=
          4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(psi), std::abs(reached)))
        return;
    }
  }

  /// Records the roots found at psi and lets the system switch; restarts CVODE there when the
  /// state or the mode changed (else CVODE goes on with its step history: a monitoring event
  /// leaves the integration as it would be without it).
  void handle_event(double psi) {
    check(CVodeGetRootInfo(mem, roots.data()), "CVodeGetRootInfo");
    for (int i = 0; i < n_events; ++i)
      if (roots[i] != 0) events.push_back(IntegratorEvent{psi, i, roots[i]});
    x = state();
    const std::vector<int> mode_before = sys->mode();
    const bool x_changed = sys->on_event(psi, x, roots);
    if (x_changed || sys->mode() != mode_before) restart(psi, x.data());
  }

  [[noreturn]] void fail(int flag, double psi) const {
    realtype t = 0.0;
    CVodeGetCurrentTime(mem, &t);
    if (budget_hit) throw_budget(t);
    std::string what = "CVODE failed with " + flag_name(flag) + " at psi = " + format_psi(t) +
                       " rad (target psi = " + format_psi(psi) + " rad)";
    if (flag == CV_TOO_MUCH_WORK)
      what += ": more than max_steps = " + std::to_string(opt.max_steps) + " steps";
    if (!cvode_message.empty()) what += "; " + cvode_message;
    if (!rhs_message.empty()) what += "; " + rhs_message;
    if (!event_message.empty()) what += "; " + event_message;
    if (recoverable_failures > 0)
      what += "; " + std::to_string(recoverable_failures) +
              " recoverable rhs failures (non-zero positive code or non-finite derivative), " +
              "the last at psi = " + format_psi(last_recoverable_psi);
    if (!events.empty())
      what += "; " + std::to_string(events.size()) +
              " events located, the last at psi = " + format_psi(events.back().psi);
    throw PhysicsError(what);
  }

  Eigen::Map<const Eigen::VectorXd> state() const {
    return Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y), n);
  }
};

CvodeIntegrator::CvodeIntegrator(OdeSystem& sys, IntegratorOptions opt)
    : impl_(std::make_unique<Impl>(sys, std::move(opt))) {}

CvodeIntegrator::~CvodeIntegrator() = default;
CvodeIntegrator::CvodeIntegrator(CvodeIntegrator&&) noexcept = default;
CvodeIntegrator& CvodeIntegrator::operator=(CvodeIntegrator&&) noexcept = default;

Eigen::VectorXd CvodeIntegrator::integrate(double psi0, const Eigen::VectorXd& x0, double psi1) {
  Eigen::VectorXd x1(impl_->n);
  integrate(psi0, x0, psi1, x1);
  return x1;
}

void CvodeIntegrator::integrate(double psi0, const Eigen::VectorXd& x0, double psi1,
                                Eigen::VectorXd& x1) {
  impl_->start_call(psi0, x0);
  if (psi1 != psi0) impl_->advance(psi1);
  x1 = impl_->state();
}

void CvodeIntegrator::integrate_sampled(double psi0, const Eigen::VectorXd& x0,
                                        const std::vector<double>& psi_out,
                                        std::vector<Eigen::VectorXd>& x_out) {
  double direction = 0.0;
  double previous = psi0;
  for (double p : psi_out) {
    if (!std::isfinite(p)) throw std::invalid_argument("integrate_sampled: non-finite azimuth");
    const double d = p - previous;
    if (d != 0.0) {
      if (direction == 0.0) direction = d > 0.0 ? 1.0 : -1.0;
      if (d * direction < 0.0)
        throw std::invalid_argument("integrate_sampled: output azimuths are not monotone");
    }
    previous = p;
  }
  x_out.resize(psi_out.size());
  impl_->start_call(psi0, x0);
  previous = psi0;
  for (std::size_t k = 0; k < psi_out.size(); ++k) {
    if (psi_out[k] != previous) impl_->advance(psi_out[k]);
    x_out[k] = impl_->state();
    previous = psi_out[k];
  }
}

const std::vector<IntegratorEvent>& CvodeIntegrator::events_of_last_call() const {
  return impl_->events;
}
long CvodeIntegrator::rhs_evaluations() const { return impl_->rhs_count; }
long CvodeIntegrator::steps() const { return impl_->steps_done + impl_->current_steps(); }
const IntegratorOptions& CvodeIntegrator::options() const { return impl_->opt; }
OdeSystem& CvodeIntegrator::system() const { return *impl_->sys; }

}  // namespace rotorsweep
