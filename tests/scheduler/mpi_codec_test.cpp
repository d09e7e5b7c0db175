/// \file mpi_codec_test.cpp
/// The job record codec of the MPI backend: every field survives the round trip, and damaged
/// bytes are refused rather than read as another record.

#include <gtest/gtest.h>

#include "scheduler/JobRecordCodec.hpp"

namespace rotorsweep::sched {
namespace {

JobRecord sample(bool with_engine) {
  JobRecord r;
  r.key = std::string(64, 'a');
  r.kind = "rotorsweep.job/1";
  r.analysis = "damping";
  r.model_version = "rs-model-3";
  r.spec = R"({"x":1})";
  r.spec_hash = std::string(64, 'b');
  r.status = "failed";
  r.error = std::string("trim did not converge\0 with a NUL", 33);
  r.result = R"({"status":"failed"})";
  r.host = "node17";
  r.started_at = "2026-12-15T09:00:00.000Z";
  r.ended_at = "2026-12-15T09:00:01.250Z";
  r.solver_summary = R"({"wall_s":1.2})";
  r.run_id = 42;
  r.attempts = 3;
  r.workers = 8;
  r.omp_threads = 2;
  r.wall_s = 1.25;
  r.cpu_s = 1.0 / 3.0;
  r.solver_wall_s = -1;
  if (with_engine) {
    auto e = std::make_shared<EngineFacts>();
    e->version = "0.1.0";
    e->git_commit = "abc";
    e->git_dirty = 0;
    e->compiler = "GNU 12.2.0";
    e->info_json = R"({"version":"0.1.0"})";
    r.engine = e;
  }
  return r;
}

void expect_same(const JobRecord& a, const JobRecord& b) {
  EXPECT_EQ(a.key, b.key);
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.analysis, b.analysis);
  EXPECT_EQ(a.model_version, b.model_version);
  EXPECT_EQ(a.spec, b.spec);
  EXPECT_EQ(a.spec_hash, b.spec_hash);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.error, b.error);
  EXPECT_EQ(a.result, b.result);
  EXPECT_EQ(a.host, b.host);
  EXPECT_EQ(a.started_at, b.started_at);
  EXPECT_EQ(a.ended_at, b.ended_at);
  EXPECT_EQ(a.solver_summary, b.solver_summary);
  EXPECT_EQ(a.run_id, b.run_id);
  EXPECT_EQ(a.attempts, b.attempts);
  EXPECT_EQ(a.workers, b.workers);
  EXPECT_EQ(a.omp_threads, b.omp_threads);
  EXPECT_EQ(a.wall_s, b.wall_s);  // bit for bit: bytes are copied
  EXPECT_EQ(a.cpu_s, b.cpu_s);
  EXPECT_EQ(a.solver_wall_s, b.solver_wall_s);
  ASSERT_EQ(a.engine == nullptr, b.engine == nullptr);
  if (a.engine) {
    EXPECT_EQ(*a.engine, *b.engine);
  }
}

TEST(MpiCodec, EveryFieldSurvivesTheRoundTrip) {
  for (bool engine : {true, false}) {
    const JobRecord r = sample(engine);
    expect_same(decode_job_record(encode_job_record(r)), r);
  }
  JobRecord unknown_dirty = sample(true);
  std::const_pointer_cast<EngineFacts>(unknown_dirty.engine)->git_dirty.reset();
  EXPECT_FALSE(decode_job_record(encode_job_record(unknown_dirty)).engine->git_dirty);
}

TEST(MpiCodec, DamagedBytesAreRefused) {
  const std::string bytes = encode_job_record(sample(true));
  EXPECT_THROW(decode_job_record(bytes.substr(0, bytes.size() - 1)), std::runtime_error);
  EXPECT_THROW(decode_job_record(bytes + "x"), std::runtime_error);
  EXPECT_THROW(decode_job_record("nope"), std::runtime_error);
  EXPECT_THROW(decode_job_record(""), std::runtime_error);
}

}  // namespace
}  // namespace rotorsweep::sched
