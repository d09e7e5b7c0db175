/// \file MpiRunner.cpp
#include "scheduler/MpiRunner.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "scheduler/Interrupt.hpp"
#include "scheduler/JobExecution.hpp"
#include "scheduler/JobRecordCodec.hpp"
#include "scheduler/SystemFacts.hpp"

namespace rotorsweep::sched {
namespace {

constexpr int kHelloTag = 1;
constexpr int kStudyTag = 2;
constexpr int kJobTag = 100;  ///< + slot

/// Every MPI call of this process, one at a time, polled: a blocking MPI call spins its core
/// (OpenMPI busy-waits), which on a node whose cores all compute would steal a job's core.
class Channel {
 public:
  /// Sends `bytes` to `dest` and returns once the buffer may be reused.
  void send(int dest, int tag, const std::string& bytes) {
    MPI_Request request;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      MPI_Isend(bytes.data(), static_cast<int>(bytes.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD,
                &request);
    }
    poll([&] {
      int done = 0;
      MPI_Test(&request, &done, MPI_STATUS_IGNORE);
      return done != 0;
    });
  }

  /// Waits for a message from `source` (or MPI_ANY_SOURCE) on `tag`; returns its bytes and
  /// sets `from` to the sender.
  std::string receive(int source, int tag, int* from = nullptr) {
    std::string bytes;
    poll([&] {
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &status);
      if (!flag) return false;
      int count = 0;
      MPI_Get_count(&status, MPI_CHAR, &count);
      bytes.resize(static_cast<std::size_t>(count));
      MPI_Recv(bytes.data(), count, MPI_CHAR, status.MPI_SOURCE, tag, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      if (from) *from = status.MPI_SOURCE;
      return true;
    });
    return bytes;
  }

 private:
  /// Calls `ready` under the lock until it returns true, sleeping 20 us doubling to 2 ms.
  template <typename F>
  void poll(F&& ready) {
    auto pause = std::chrono::microseconds(20);
    while (true) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (ready()) return;
      }
      std::this_thread::sleep_for(pause);
      pause = std::min(pause * 2, std::chrono::microseconds(2000));
    }
  }

  std::mutex mutex_;
};

/// A compute slot: a worker thread of a compute rank.
struct Slot {
  int rank = 0;
  int index = 0;
};

/// The free slots; a coordinator thread takes one per job and gives it back.
class SlotPool {
 public:
  void add(Slot s) { free_.push_back(s); }
  Slot take() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (free_.empty()) throw std::logic_error("MPI: more coordinator threads than slots");
    const Slot s = free_.back();
    free_.pop_back();
    return s;
  }
  void give_back(Slot s) {
    std::lock_guard<std::mutex> lock(mutex_);
    free_.push_back(s);
  }

 private:
  std::mutex mutex_;
  std::vector<Slot> free_;
};

std::string job_message(const PointKey& point, std::int64_t run_id) {
  return std::to_string(point.index) + "\n" + std::to_string(run_id) + "\n" + point.key;
}

}  // namespace

struct MpiRunner::Impl {
  Channel channel;
  int rank = 0;
  int size = 1;
  int compute_ranks_on_node = 1;
};

bool mpi_available() { return true; }

MpiRunner::MpiRunner() : impl_(std::make_unique<Impl>()) {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  if (provided < MPI_THREAD_SERIALIZED) {
    MPI_Finalize();
    throw std::runtime_error("--mpi: the MPI library does not support MPI_THREAD_SERIALIZED");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &impl_->rank);
  MPI_Comm_size(MPI_COMM_WORLD, &impl_->size);
  // Ranks sharing this node, less rank 0 if it is here (it deals and writes, computes nothing).
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  int node_size = 1;
  MPI_Comm_size(node, &node_size);
  const int here = impl_->rank == 0 ? 1 : 0;
  int coordinator_here = 0;
  MPI_Allreduce(&here, &coordinator_here, 1, MPI_INT, MPI_MAX, node);
  MPI_Comm_free(&node);
  impl_->compute_ranks_on_node = std::max(1, node_size - coordinator_here);
}

MpiRunner::~MpiRunner() { MPI_Finalize(); }

int MpiRunner::rank() const { return impl_->rank; }
int MpiRunner::size() const { return impl_->size; }

SweepReport MpiRunner::coordinate(const JobKindRegistry& kinds, SweepOptions options,
                                  const Study& study, const std::string& db_path,
                                  const PlanCallback& on_plan) {
  Channel& channel = impl_->channel;
  // Every compute rank says how many slots it has; each gets the study.
  SlotPool pool;
  std::vector<std::vector<int>> slots_of(static_cast<std::size_t>(impl_->size));
  std::string trouble;
  for (int n = 1; n < impl_->size; ++n) {
    int from = 0;
    const std::string hello = channel.receive(MPI_ANY_SOURCE, kHelloTag, &from);
    const std::size_t newline = hello.find('\n');
    const int slots = std::atoi(hello.substr(0, newline).c_str());
    if (slots <= 0) trouble = "rank " + std::to_string(from) + ": " + hello.substr(newline + 1);
    for (int s = 0; s < slots; ++s) {
      pool.add({from, s});
      slots_of[static_cast<std::size_t>(from)].push_back(s);
    }
  }
  nlohmann::json definition = study.definition();
  definition.erase("base_ref");  // the base is inline
  const std::string study_text = nlohmann::json{
      {"definition", definition},
      {"retries", options.retries},
      {"timeout_s",
       options.timeout_s}}.dump();
  for (int r = 1; r < impl_->size; ++r) channel.send(r, kStudyTag, study_text);
  const auto release = [&] {
    for (int r = 1; r < impl_->size; ++r) {
      for (int s : slots_of[static_cast<std::size_t>(r)]) channel.send(r, kJobTag + s, "");
    }
  };
  int total = 0;
  for (const auto& s : slots_of) total += static_cast<int>(s.size());
  if (!trouble.empty() || total == 0) {
    release();
    throw std::runtime_error("--mpi: " + (trouble.empty() ? "no compute slots" : trouble));
  }

  options.workers = total;
  options.executor = [&](const PointKey& point, std::int64_t run_id) {
    const Slot slot = pool.take();
    channel.send(slot.rank, kJobTag + slot.index, job_message(point, run_id));
    const std::string bytes = channel.receive(slot.rank, kJobTag + slot.index);
    pool.give_back(slot);
    JobRecord record = decode_job_record(bytes);
    record.run_id = run_id;
    return record;
  };
  Sweep sweep(kinds, options);
  SweepReport report;
  try {
    report = sweep.run(study, db_path, on_plan);
  } catch (...) {
    release();
    throw;
  }
  release();
  return report;
}

int MpiRunner::serve(const JobKindRegistry& kinds, int threads) {
  Channel& channel = impl_->channel;
  // The signal that stops a local run reaches every rank under mpirun or scancel: a compute
  // rank finishes and returns its jobs, and rank 0 decides what runs next.
  InterruptGuard guard;
  const int slots =
      threads > 0 ? threads : std::max(1, available_cores() / impl_->compute_ranks_on_node);
  const std::string host = host_name();
  channel.send(0, kHelloTag, std::to_string(slots) + "\n" + host);
  std::unique_ptr<Study> study;
  ExecutionSettings settings;
  settings.host = host;
  settings.workers = slots;
  try {
    const nlohmann::json setup = nlohmann::json::parse(channel.receive(0, kStudyTag));
    study = std::make_unique<Study>(Study::from_json(setup.at("definition"), ""));
    settings.retries = setup.at("retries").get<int>();
    settings.timeout_s = setup.at("timeout_s").get<double>();
  } catch (const std::exception&) {
    // Rank 0 checked this very definition; it cannot fail here unless the binaries differ.
    for (int s = 0; s < slots; ++s) channel.receive(0, kJobTag + s);
    return 2;
  }
  settings.omp_threads = std::max(1, available_cores() / (impl_->compute_ranks_on_node * slots));
  // The build facts of each kind, once (as a local sweep has them).
  std::map<std::string, std::shared_ptr<const EngineFacts>> facts;
  const Sweep sweep(kinds, SweepOptions{});
  for (const std::string& name : kinds.names()) {
    facts[name] = EngineFacts::from_info(sweep.engine_info(*kinds.find(name)));
  }
  const auto work = [&](int slot) {
    ExecutionSettings job = settings;
    while (true) {
      const std::string message = channel.receive(0, kJobTag + slot);
      if (message.empty()) return;  // released
      const std::size_t a = message.find('\n');
      const std::size_t b = message.find('\n', a + 1);
      PointKey point;
      point.index = std::stoull(message.substr(0, a));
      job.run_id = std::stoll(message.substr(a + 1, b - a - 1));
      point.key = message.substr(b + 1);
      JobRecord record;
      try {
        const nlohmann::json spec = study->spec(point.index);
        const JobKind& kind = kinds.for_spec(spec);
        job.engine = facts.at(kind.name);
        record = execute_job(kind, spec, point.key, job);
      } catch (const std::exception& e) {
        record.key = point.key;
        record.status = "failed";
        record.error = e.what();
      }
      channel.send(0, kJobTag + slot, encode_job_record(record));
    }
  };
  std::vector<std::thread> pool;
  for (int s = 0; s < slots; ++s) pool.emplace_back(work, s);
  for (auto& t : pool) t.join();
  return 0;
}

}  // namespace rotorsweep::sched
