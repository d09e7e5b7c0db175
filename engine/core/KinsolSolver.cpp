#include "engine/core/KinsolSolver.hpp"

#include <kinsol/kinsol.h>
#include <kinsol/kinsol_ls.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "engine/core/SunContext.hpp"

namespace rotorsweep {

namespace {

std::string kin_flag_name(int flag) {
  char* name = KINGetReturnFlagName(flag);  // malloc'd by KINSOL
  std::string out = name != nullptr ? name : "KIN_UNKNOWN";
  std::free(name);
  return out;
}

}  // namespace

struct KinsolSolver::Impl {
  SunContext ctx;  // declared first: destroyed after every object created with it
  int n = 0;
  Residual residual;
  Jacobian jacobian;
  KinsolOptions opt;
  N_Vector u = nullptr;
  N_Vector du = nullptr;  // KINSOL's D_u = 1 / uscale
  N_Vector df = nullptr;  // KINSOL's D_F = 1 / fscale
  SUNMatrix J = nullptr;
  SUNLinearSolver LS = nullptr;
  void* kmem = nullptr;

  // Scratch, preallocated: callbacks do not allocate.
  Eigen::VectorXd uu, FF, up, um, fp, fm, last_u, last_F, F_final;
  Eigen::MatrixXd Juser;
  bool have_last = false;
  long evaluations = 0;
  long jac_evaluations = 0;
  std::string kinsol_message;
  std::string residual_message;

  Impl(int size, Residual r, KinsolOptions o) : n(size), residual(std::move(r)), opt(std::move(o)) {
    if (n < 1) throw std::invalid_argument("KinsolSolver: n must be >= 1");
    if (!residual) throw std::invalid_argument("KinsolSolver: no residual function");
    if (opt.uscale.size() == 0) opt.uscale = Eigen::VectorXd::Ones(n);
    if (opt.fscale.size() == 0) opt.fscale = Eigen::VectorXd::Ones(n);
    if (opt.uscale.size() != n || opt.fscale.size() != n)
      throw std::invalid_argument("KinsolSolver: uscale and fscale need n entries");
    if (!(opt.uscale.array() > 0.0).all() || !(opt.fscale.array() > 0.0).all() ||
        !opt.uscale.allFinite() || !opt.fscale.allFinite())
      throw std::invalid_argument("KinsolSolver: scales must be positive and finite");
    if (!(opt.ftol > 0.0) || !(opt.scsteptol >= 0.0) || !(opt.fd_eps > 0.0) ||
        opt.max_iterations < 1 || opt.max_setup_calls < 1)
      throw std::invalid_argument("KinsolSolver: invalid tolerance, step or iteration limit");
    for (Eigen::VectorXd* v : {&uu, &FF, &up, &um, &fp, &fm, &last_u, &last_F, &F_final})
      v->setZero(n);
    Juser.setZero(n, n);
    try {
      u = N_VNew_Serial(n, ctx.get());
      du = N_VNew_Serial(n, ctx.get());
      df = N_VNew_Serial(n, ctx.get());
      if (u == nullptr || du == nullptr || df == nullptr)
        throw std::runtime_error("KINSOL: N_VNew_Serial failed");
      J = SUNDenseMatrix(n, n, ctx.get());
      if (J == nullptr) throw std::runtime_error("SUNDenseMatrix failed");
      LS = SUNLinSol_Dense(u, J, ctx.get());
      if (LS == nullptr) throw std::runtime_error("SUNLinSol_Dense failed");
      Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(du), n) = opt.uscale.cwiseInverse();
      Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(df), n) = opt.fscale.cwiseInverse();
    } catch (...) {
      release();
      throw;
    }
  }

  ~Impl() { release(); }

  void free_kinsol() noexcept {
    if (kmem != nullptr) KINFree(&kmem);
    kmem = nullptr;
  }

  void release() noexcept {
    free_kinsol();
    if (LS != nullptr) SUNLinSolFree(LS);
    if (J != nullptr) SUNMatDestroy(J);
    for (N_Vector* v : {&u, &du, &df}) {
      if (*v != nullptr) N_VDestroy(*v);
      *v = nullptr;
    }
    LS = nullptr;
    J = nullptr;
  }

  static void check(int flag, const char* what) {
    if (flag < 0) throw std::runtime_error(std::string(what) + " failed: " + kin_flag_name(flag));
  }

  /// One guarded evaluation of the user residual into `F`: 0, > 0 recoverable, < 0 fatal.
  int evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& F) {
    ++evaluations;
    try {
      const int rc = residual(x, F);
      if (rc != 0) {
        residual_message = "residual returned " + std::to_string(rc);
        return rc > 0 ? 1 : -1;
      }
      if (F.size() != n) {
        residual_message = "residual resized its output";
        return -1;
      }
      if (!F.allFinite()) {
        residual_message = "residual is not finite";
        return 1;
      }
      return 0;
    } catch (const std::exception& e) {
      try {
        residual_message = std::string("residual threw: ") + e.what();
      } catch (...) {
      }
    } catch (...) {
      try {
        residual_message = "residual threw a non-standard exception";
      } catch (...) {
      }
    }
    return -1;
  }

  static int func_callback(N_Vector uv, N_Vector fv, void* data) {
    auto* self = static_cast<Impl*>(data);
    self->uu = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(uv), self->n);
    const int rc = self->evaluate(self->uu, self->FF);
    if (rc != 0) return rc;
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(fv), self->n) = self->FF;
    self->last_u = self->uu;
    self->last_F = self->FF;
    self->have_last = true;
    return 0;
  }

  static int jac_callback(N_Vector uv, N_Vector fv, SUNMatrix Jm, void* data, N_Vector, N_Vector) {
    auto* self = static_cast<Impl*>(data);
    const int n = self->n;
    ++self->jac_evaluations;
    Eigen::Map<Eigen::MatrixXd> Jmap(SUNDenseMatrix_Data(Jm), n, n);  // column-major, ld = n
    self->uu = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(uv), n);
    if (self->jacobian) {
      self->FF = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(fv), n);
      try {
        const int rc = self->jacobian(self->uu, self->FF, self->Juser);
        if (rc != 0) {
          self->residual_message = "Jacobian returned " + std::to_string(rc);
          return rc > 0 ? 1 : -1;
        }
      } catch (const std::exception& e) {
        try {
          self->residual_message = std::string("Jacobian threw: ") + e.what();
        } catch (...) {
        }
        return -1;
      } catch (...) {
        return -1;
      }
      if (self->Juser.rows() != n || self->Juser.cols() != n || !self->Juser.allFinite()) return 1;
      Jmap = self->Juser;
      return 0;
    }
    const Eigen::Map<const Eigen::VectorXd> F0(N_VGetArrayPointer(fv), n);
    self->up = self->uu;
    self->um = self->uu;
    for (int j = 0; j < n; ++j) {
      const double h = self->opt.fd_eps * self->opt.uscale[j];
      self->up[j] = self->uu[j] + h;
      int rc = self->evaluate(self->up, self->fp);
      if (rc != 0) return rc;
      if (self->opt.central_differences) {
        self->um[j] = self->uu[j] - h;
        rc = self->evaluate(self->um, self->fm);
        if (rc != 0) return rc;
        Jmap.col(j) = (self->fp - self->fm) / (self->up[j] - self->um[j]);
      } else {
        Jmap.col(j) = (self->fp - F0) / (self->up[j] - self->uu[j]);
      }
      self->up[j] = self->uu[j];
      self->um[j] = self->uu[j];
    }
    return 0;
  }

  static void error_handler(int code, const char*, const char* function, char* msg, void* data) {
    if (code == KIN_WARNING) return;
    auto* self = static_cast<Impl*>(data);
    try {
      self->kinsol_message = std::string(function != nullptr ? function : "KINSOL") + ": " +
                             (msg != nullptr ? msg : "");
    } catch (...) {
    }
  }

  double scaled_norm(const Eigen::VectorXd& F) const {
    return (F.array().abs() / opt.fscale.array()).maxCoeff();
  }

  Summary solve(Eigen::VectorXd& x) {
    const auto start = std::chrono::steady_clock::now();
    if (x.size() != n) throw std::invalid_argument("KinsolSolver::solve: u has the wrong size");
    evaluations = 0;
    jac_evaluations = 0;
    have_last = false;
    kinsol_message.clear();
    residual_message.clear();
    free_kinsol();
    kmem = KINCreate(ctx.get());
    if (kmem == nullptr) throw std::runtime_error("KINCreate failed");
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(u), n) = x;
    check(KINSetErrHandlerFn(kmem, &Impl::error_handler, this), "KINSetErrHandlerFn");
    check(KINInit(kmem, &Impl::func_callback, u), "KINInit");
    check(KINSetUserData(kmem, this), "KINSetUserData");
    check(KINSetLinearSolver(kmem, LS, J), "KINSetLinearSolver");
    check(KINSetJacFn(kmem, &Impl::jac_callback), "KINSetJacFn");
    check(KINSetFuncNormTol(kmem, opt.ftol), "KINSetFuncNormTol");
    check(KINSetScaledStepTol(kmem, opt.scsteptol), "KINSetScaledStepTol");
    check(KINSetNumMaxIters(kmem, opt.max_iterations), "KINSetNumMaxIters");
    check(KINSetMaxSetupCalls(kmem, opt.max_setup_calls), "KINSetMaxSetupCalls");
    check(KINSetPrintLevel(kmem, 0), "KINSetPrintLevel");

    const int flag = KINSol(kmem, u, opt.line_search ? KIN_LINESEARCH : KIN_NONE, du, df);
    x = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(u), n);

    Summary s;
    long nni = 0;
    KINGetNumNonlinSolvIters(kmem, &nni);
    s.iterations = static_cast<int>(nni);
    // F at the returned iterate: the last accepted evaluation when it is that iterate (it is on
    // success), else one more evaluation.
    bool have_F = have_last && std::memcmp(last_u.data(), x.data(), sizeof(double) * n) == 0;
    if (have_F) {
      F_final = last_F;
    } else {
      have_F = evaluate(x, F_final) == 0;
    }
    const double scaled = have_F ? scaled_norm(F_final) : std::numeric_limits<double>::infinity();
    if (!have_F) F_final.setConstant(std::numeric_limits<double>::quiet_NaN());
    s.residual_norm =
        have_F ? F_final.cwiseAbs().maxCoeff() : std::numeric_limits<double>::infinity();
    s.rhs_evaluations = evaluations;
    const std::string name = kin_flag_name(flag);
    if (flag == KIN_SUCCESS || flag == KIN_INITIAL_GUESS_OK) {
      s.termination = Termination::kOk;
      s.message = name;
    } else if (scaled <= opt.ftol) {
      s.termination = Termination::kOk;
      s.message = name + " with the scaled residual within ftol";
    } else {
      s.termination =
          flag == KIN_MAXITER_REACHED ? Termination::kMaxIterations : Termination::kSolverError;
      s.message = name;
      if (!kinsol_message.empty()) s.message += "; " + kinsol_message;
      if (!residual_message.empty()) s.message += "; " + residual_message;
    }
    s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return s;
  }
};

KinsolSolver::KinsolSolver(int n, Residual residual, KinsolOptions opt)
    : impl_(std::make_unique<Impl>(n, std::move(residual), std::move(opt))) {}
KinsolSolver::~KinsolSolver() = default;
KinsolSolver::KinsolSolver(KinsolSolver&&) noexcept = default;
KinsolSolver& KinsolSolver::operator=(KinsolSolver&&) noexcept = default;

void KinsolSolver::set_jacobian(Jacobian jac) { impl_->jacobian = std::move(jac); }
Summary KinsolSolver::solve(Eigen::VectorXd& u) { return impl_->solve(u); }
const Eigen::VectorXd& KinsolSolver::residual() const { return impl_->F_final; }
long KinsolSolver::jacobian_evaluations() const { return impl_->jac_evaluations; }
const KinsolOptions& KinsolSolver::options() const { return impl_->opt; }

}  // namespace rotorsweep
