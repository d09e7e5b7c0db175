#pragma once
/// \file StudyJobKinds.hpp
/// The job kinds the rotorsweep binary registers with the scheduler.

#include "scheduler/JobKindRegistry.hpp"

namespace rotorsweep::app {

/// Members of a rotorsweep.job/1 spec that the job schema documents as not physics: they are
/// checked like any field, then left out of the normalized spec, so they are not part of the
/// job key (relabelling a study, or giving a job another thread count, recomputes nothing).
inline constexpr const char* kNotPhysics[] = {"/label", "/notes", "/numerics/threads"};

/// normalize_job(spec) without the kNotPhysics members: what the store hashes and keeps.
/// Throws rotorsweep::SpecError like validate_job.
nlohmann::json normalized_engine_job(const nlohmann::json& spec);

/// The physics engine as job kind "rotorsweep.job/1" (validate_job, normalize_job, run_job,
/// engine_info, model_version from engine/jobs/RunJob.hpp; the job and result schemas).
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
