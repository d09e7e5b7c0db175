#include "engine/core/CvodeIntegrator.hpp"

#include <cvodes/cvodes.h>
#include <cvodes/cvodes_ls.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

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
  }

  static void check(int flag, const char* what) {
    if (flag < 0) throw std::runtime_error(std::string(what) + " failed: " + flag_name(flag));
  }

  static int rhs_callback(realtype t, N_Vector yv, N_Vector ydot, void* user_data) {
    auto* self = static_cast<Impl*>(user_data);
    try {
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

  /// Fresh start at psi0 from x0: CVodeReInit, tolerances from the current state scales.
  void reinit(double psi0, const Eigen::VectorXd& x0) {
    if (x0.size() != n)
      throw std::invalid_argument("CvodeIntegrator: initial state has " +
                                  std::to_string(x0.size()) + " entries, the system " +
                                  std::to_string(n));
    const auto& info = sys->states();
    if (static_cast<int>(info.size()) != n)
      throw std::invalid_argument("CvodeIntegrator: states() does not match size()");
    double* a = N_VGetArrayPointer(atol);
    for (int i = 0; i < n; ++i) {
      const double s = info[i].scale;
      if (!(s > 0.0) || !std::isfinite(s))
        throw std::invalid_argument("CvodeIntegrator: state " + info[i].name +
                                    " has a scale that is not a positive number");
      a[i] = opt.atol * s;
    }
    steps_done += current_steps();
    cvode_message.clear();
    rhs_message.clear();
    recoverable_failures = 0;
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(y), n) = x0;
    check(CVodeReInit(mem, psi0, y), "CVodeReInit");
    check(CVodeSVtolerances(mem, opt.rtol, atol), "CVodeSVtolerances");
  }

  /// Integrates to psi (stop time psi) and leaves the state in y; throws PhysicsError.
  void advance(double psi) {
    const long budget = opt.max_steps - current_steps();
    int flag = CV_TOO_MUCH_WORK;
    if (budget > 0) {
      check(CVodeSetMaxNumSteps(mem, budget), "CVodeSetMaxNumSteps");
      check(CVodeSetStopTime(mem, psi), "CVodeSetStopTime");
      realtype reached = 0.0;
      flag = CVode(mem, psi, y, &reached, CV_NORMAL);
    }
    if (flag < 0) {
      realtype t = 0.0;
      CVodeGetCurrentTime(mem, &t);
      std::string what = "CVODE failed with " + flag_name(flag) + " at psi = " + format_psi(t) +
                         " rad (target psi = " + format_psi(psi) + " rad)";
      if (flag == CV_TOO_MUCH_WORK)
        what += ": more than max_steps = " + std::to_string(opt.max_steps) + " steps";
      if (!cvode_message.empty()) what += "; " + cvode_message;
      if (!rhs_message.empty()) what += "; " + rhs_message;
      if (recoverable_failures > 0)
        what += "; " + std::to_string(recoverable_failures) +
                " recoverable rhs failures (non-zero positive code or non-finite derivative), " +
                "the last at psi = " + format_psi(last_recoverable_psi);
      throw PhysicsError(what);
    }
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
  impl_->reinit(psi0, x0);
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
  impl_->reinit(psi0, x0);
  previous = psi0;
  for (std::size_t k = 0; k < psi_out.size(); ++k) {
    if (psi_out[k] != previous) impl_->advance(psi_out[k]);
    x_out[k] = impl_->state();
    previous = psi_out[k];
  }
}

long CvodeIntegrator::rhs_evaluations() const { return impl_->rhs_count; }
long CvodeIntegrator::steps() const { return impl_->steps_done + impl_->current_steps(); }
const IntegratorOptions& CvodeIntegrator::options() const { return impl_->opt; }
OdeSystem& CvodeIntegrator::system() const { return *impl_->sys; }

}  // namespace rotorsweep
