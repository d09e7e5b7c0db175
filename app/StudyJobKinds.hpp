#pragma once
/// \file StudyJobKinds.hpp
/// The job kinds the rotorsweep binary registers with the scheduler.

#include "scheduler/JobKindRegistry.hpp"

namespace rotorsweep::app {

/// The physics engine as job kind "rotorsweep.job/1" (validate_job, normalize_job, run_job,
/// engine_info, model_version from engine/jobs/RunJob.hpp).
sched::JobKind engine_job_kind();

/// Test-only kind "rotorsweep.testjob/1", used by the subprocess tests and the whole-process
/// benchmarks (it is not part of the physics contract and never appears in user studies):
/// spec {"schema": "rotorsweep.testjob/1", "x": number (0), "sleep_ms": int (0),
/// "burn_ms": int (0, CPU-bound busy loop), "fail": bool (false: returns status "failed"),
/// "throw": bool (false: run() throws), any other members echoed}. The result echoes the
/// normalized spec and gives "value" = x^2 and one mode {"label": "m1", "sigma": -x}.
sched::JobKind test_job_kind();

/// Both kinds.
sched::JobKindRegistry study_job_kinds();

}  // namespace rotorsweep::app
