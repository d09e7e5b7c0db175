#include "engine/analysis/Monodromy.hpp"

#include <chrono>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/analysis/VariationalSystem.hpp"
#include "engine/core/SpecError.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace rotorsweep {

Monodromy compute_monodromy(const OdeSystem& sys, const Eigen::VectorXd& x0, double period,
                            const IntegratorOptions& integ, double fd_eps, int threads) {
  const auto start = std::chrono::steady_clock::now();
  const int n = sys.size();
  if (x0.size() != n) throw std::invalid_argument("compute_monodromy: x0 has the wrong size");
  if (!(period > 0.0)) throw std::invalid_argument("compute_monodromy: period must be > 0");
  int nt = threads < 1 ? 1 : threads;
  if (nt > n) nt = n;

  // Per-thread objects are built serially: clone() is then never called concurrently.
  std::vector<std::unique_ptr<VariationalSystem>> systems;
  std::vector<std::unique_ptr<CvodeIntegrator>> integrators;
  for (int t = 0; t < nt; ++t) {
    systems.push_back(std::make_unique<VariationalSystem>(sys, fd_eps));
    integrators.push_back(std::make_unique<CvodeIntegrator>(*systems.back(), integ));
  }

  // Every column starts from the mode of sys at x0 (a switching system): an integration leaves
  // its system in the mode reached at its end.
  const std::vector<int> mode0 = sys.mode();

  Monodromy out;
  out.matrix.setZero(n, n);
  std::vector<std::string> errors(n);
  std::vector<char> failed(n, 0);

  auto column = [&](int t, int i) {
    try {
      VariationalSystem& vs = *systems[t];
      vs.set_seed_column(i);
      vs.set_mode(mode0);
      const Eigen::VectorXd z = integrators[t]->integrate(0.0, vs.seed(x0, i), period);
      out.matrix.col(i) = z.tail(n);  // distinct columns: no race
    } catch (...) {                   // nothing may leave an OpenMP region
      failed[i] = 1;
      try {
        throw;
      } catch (const std::exception& e) {
        try {
          errors[i] = e.what();
        } catch (...) {
        }
      } catch (...) {
      }
    }
  };

  if (nt == 1) {
    for (int i = 0; i < n; ++i) column(0, i);
  } else {
#pragma omp parallel for num_threads(nt) schedule(static)
    for (int i = 0; i < n; ++i) {
#ifdef _OPENMP
      const int t = omp_get_thread_num();
#else
      const int t = 0;
#endif
      column(t, i);
    }
  }

  for (int i = 0; i < n; ++i)
    if (failed[i])
      throw PhysicsError("monodromy column " + std::to_string(i) + ": " +
                         (errors[i].empty() ? std::string("unknown error") : errors[i]));

  for (const auto& s : systems) out.summary.rhs_evaluations += s->base_evaluations();
  out.summary.termination = Termination::kOk;
  out.summary.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace rotorsweep
