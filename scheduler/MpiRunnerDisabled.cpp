/// \file MpiRunnerDisabled.cpp
/// MpiRunner of a build without MPI (-DROTORSWEEP_MPI=OFF): `run --mpi` says so.

#include <stdexcept>

#include "scheduler/MpiRunner.hpp"

namespace rotorsweep::sched {

struct MpiRunner::Impl {};

bool mpi_available() { return false; }

MpiRunner::MpiRunner() {
  throw std::runtime_error(
      "--mpi: this rotorsweep was built without MPI (configure with -DROTORSWEEP_MPI=ON; needs "
      "libopenmpi-dev)");
}
MpiRunner::~MpiRunner() = default;
int MpiRunner::rank() const { return 0; }
int MpiRunner::size() const { return 1; }
SweepReport MpiRunner::coordinate(const JobKindRegistry&, SweepOptions, const Study&,
                                  const std::string&, const PlanCallback&) {
  throw std::logic_error("MpiRunner without MPI");
}
int MpiRunner::serve(const JobKindRegistry&, int) {
  throw std::logic_error("MpiRunner without MPI");
}

}  // namespace rotorsweep::sched
