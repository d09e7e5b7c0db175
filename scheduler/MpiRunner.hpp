#pragma once
/// \file MpiRunner.hpp
/// The MPI backend of `mpirun -n P rotorsweep run STUDY --mpi`. Rank 0 plans, records and is
/// the only writer of the store: it runs the sweep (Sweep::run) with one worker thread per
/// compute slot, each handing its next job to a free slot and waiting for the record, so jobs
/// are dealt out one at a time as slots free up (dynamic: long and short jobs balance).
/// Ranks 1..P-1 compute, each with its own worker threads (one slot each), on the study
/// definition rank 0 sends them (no study file needed on the compute nodes), with the same
/// execute_job as a local run. SIGINT / SIGTERM: rank 0 stops dealing, the jobs running on
/// the compute ranks finish and are committed (the compute ranks ignore the signal), exit 130.
///
/// Messages (all MPI calls of a process serialized by one mutex and polled with a short
/// sleep, so an idle rank does not spin a core): hello (rank -> 0: slots and host, or 0 and
/// an error), study (0 -> rank: the resolved definition), job (0 -> rank on tag kJobTag +
/// slot: point index, run id, key; empty = stop), record (rank -> 0 on the same tag).

#include <memory>

#include "scheduler/JobKindRegistry.hpp"
#include "scheduler/Study.hpp"
#include "scheduler/Sweep.hpp"

namespace rotorsweep::sched {

/// Whether this build has the MPI backend (-DROTORSWEEP_MPI=ON).
bool mpi_available();

/// One MPI session: MPI_Init_thread at construction, MPI_Finalize at destruction.
class MpiRunner {
 public:
  /// Initializes MPI (MPI_THREAD_SERIALIZED at least). Throws std::runtime_error if this build
  /// has no MPI or the library cannot give the thread level.
  MpiRunner();
  ~MpiRunner();
  MpiRunner(const MpiRunner&) = delete;
  MpiRunner& operator=(const MpiRunner&) = delete;

  int rank() const;
  int size() const;

  /// Rank 0: runs the sweep with its jobs computed on ranks 1..P-1 and returns its report;
  /// always releases the compute ranks (also when planning throws, which it rethrows).
  SweepReport coordinate(const JobKindRegistry& kinds, SweepOptions options, const Study& study,
                         const std::string& db_path, const PlanCallback& on_plan);

  /// Ranks > 0: computes jobs until rank 0 releases this rank. `threads` worker threads
  /// (0: the cores of this node shared among its compute ranks). Returns the exit code.
  int serve(const JobKindRegistry& kinds, int threads);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rotorsweep::sched
