/// \file JobRecordCodec.cpp
#include "scheduler/JobRecordCodec.hpp"

#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace rotorsweep::sched {
namespace {

/// Appends values to a byte string.
class Writer {
 public:
  void text(std::string_view s) {
    number(static_cast<std::uint64_t>(s.size()));
    out_.append(s);
  }
  template <typename T>
  void number(T v) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &v, sizeof(T));
    out_.append(bytes, sizeof(T));
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

/// Reads values in the order they were written.
class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  std::string text() {
    const auto n = number<std::uint64_t>();
    need(n);
    std::string s(in_.substr(at_, n));
    at_ += n;
    return s;
  }
  template <typename T>
  T number() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, in_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  bool done() const { return at_ == in_.size(); }

 private:
  void need(std::uint64_t n) const {
    if (n > in_.size() - at_) throw std::runtime_error("job record: truncated message");
  }
  std::string_view in_;
  std::size_t at_ = 0;
};

constexpr std::uint32_t kMagic = 0x72734a31;  // "rsJ1"

}  // namespace

std::string encode_job_record(const JobRecord& r) {
  Writer w;
  w.number(kMagic);
  for (const std::string* s :
       {&r.key, &r.kind, &r.analysis, &r.model_version, &r.spec, &r.spec_hash, &r.status, &r.error,
        &r.result, &r.host, &r.started_at, &r.ended_at, &r.solver_summary}) {
    w.text(*s);
  }
  w.number<std::int64_t>(r.run_id);
  w.number<std::int32_t>(r.attempts);
  w.number<std::int32_t>(r.workers);
  w.number<std::int32_t>(r.omp_threads);
  w.number(r.wall_s);
  w.number(r.cpu_s);
  w.number(r.solver_wall_s);
  w.number<std::uint8_t>(r.engine ? 1 : 0);
  if (r.engine) {
    const EngineFacts& e = *r.engine;
    for (const std::string* s :
         {&e.version, &e.git_commit, &e.compiler, &e.cxx_flags, &e.build_type, &e.eigen_version,
          &e.sundials_version, &e.nlohmann_json_version, &e.info_json}) {
      w.text(*s);
    }
    w.number<std::int32_t>(e.git_dirty ? *e.git_dirty : -1);
  }
  return w.take();
}

JobRecord decode_job_record(std::string_view bytes) {
  Reader in(bytes);
  if (in.number<std::uint32_t>() != kMagic) throw std::runtime_error("job record: bad magic");
  JobRecord r;
  for (std::string* s :
       {&r.key, &r.kind, &r.analysis, &r.model_version, &r.spec, &r.spec_hash, &r.status, &r.error,
        &r.result, &r.host, &r.started_at, &r.ended_at, &r.solver_summary}) {
    *s = in.text();
  }
  r.run_id = in.number<std::int64_t>();
  r.attempts = in.number<std::int32_t>();
  r.workers = in.number<std::int32_t>();
  r.omp_threads = in.number<std::int32_t>();
  r.wall_s = in.number<double>();
  r.cpu_s = in.number<double>();
  r.solver_wall_s = in.number<double>();
  if (in.number<std::uint8_t>() != 0) {
    auto e = std::make_shared<EngineFacts>();
    for (std::string* s :
         {&e->version, &e->git_commit, &e->compiler, &e->cxx_flags, &e->build_type,
          &e->eigen_version, &e->sundials_version, &e->nlohmann_json_version, &e->info_json}) {
      *s = in.text();
    }
    const auto dirty = in.number<std::int32_t>();
    if (dirty >= 0) e->git_dirty = dirty;
    r.engine = std::move(e);
  }
  if (!in.done()) throw std::runtime_error("job record: trailing bytes");
  return r;
}

}  // namespace rotorsweep::sched
