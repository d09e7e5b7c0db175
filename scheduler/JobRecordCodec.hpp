#pragma once
/// \file JobRecordCodec.hpp
/// A finished job as bytes and back, for sending it from an MPI compute rank to the writer
/// rank: every field of the record and of its build facts, lengths first, no escaping.

#include <string>
#include <string_view>

#include "scheduler/JobRecord.hpp"

namespace rotorsweep::sched {

/// The record as bytes (native byte order: both ends run the same binary).
std::string encode_job_record(const JobRecord& record);

/// The record back. Throws std::runtime_error for truncated or malformed bytes.
JobRecord decode_job_record(std::string_view bytes);

}  // namespace rotorsweep::sched
