/// \file DistributedCommands.cpp
/// `merge` (stores of shards into one) and `slurm` (a job array of shards plus its merge).

#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/Commands.hpp"
#include "scheduler/Store.hpp"
#include "scheduler/StoreMerge.hpp"

namespace rotorsweep::app {
namespace {

/// Options of `merge`.
struct MergeArgs {
  std::string db;
  std::vector<std::string> sources;
};

std::string merge_line(const sched::MergeReport& r) {
  std::ostringstream out;
  out.precision(3);
  out << r.source << ": ";
  if (!r.changed) {
    out << "nothing new (" << r.source_jobs << " jobs, all here already)";
  } else {
    out << r.source_jobs << " jobs: " << r.jobs_added << " added, " << r.jobs_replaced
        << " replaced (failed here, ok there), " << r.jobs_kept << " already here; " << r.runs_added
        << " runs, " << r.builds_added << " builds, " << r.studies_changed
        << " studies added or updated; " << r.wall_s << " s";
  }
  return out.str();
}

int merge_command(const MergeArgs& args) {
  sched::Store main = sched::Store::open_for_writing(args.db);
  int exit_code = 0;
  std::uint64_t conflicts = 0;
  for (const std::string& source : args.sources) {
    try {
      const sched::MergeReport r = sched::merge_store(main, source);
      std::cout << merge_line(r) << "\n";
      if (r.conflicts > 0) {
        conflicts += r.conflicts;
        std::cout << "  DETERMINISM VIOLATION: " << r.conflicts
                  << " job(s) have two different ok results for one key (" << r.conflicts_new
                  << " newly recorded); this store keeps its own, both are in merge_conflicts\n";
      }
    } catch (const std::exception& e) {
      std::cerr << "rotorsweep: merge of " << source
                << " failed, nothing of it written: " << e.what() << "\n";
      exit_code = 2;
    }
    std::cout.flush();
  }
  if (conflicts > 0) {
    std::cerr << "rotorsweep: " << conflicts
              << " conflicting results: SELECT job_key, other_host FROM merge_conflicts\n";
    if (exit_code == 0) exit_code = 1;
  }
  return exit_code;
}

}  // namespace

void add_distributed_commands(CLI::App& cli, int& exit_code) {
  auto merge_args = std::make_shared<MergeArgs>();
  auto* merge = cli.add_subcommand(
      "merge", "merge stores (shards) into one, by job key, one transaction per store");
  merge->add_option("--db", merge_args->db, "the store merged into (created if missing)")
      ->required();
  merge->add_option("SHARD", merge_args->sources, "stores to merge in")->required();
  merge->callback([&exit_code, merge_args] {
    try {
      exit_code = merge_command(*merge_args);
    } catch (const std::exception& e) {
      std::cerr << "rotorsweep: error: " << e.what() << "\n";
      exit_code = 2;
    }
  });
}

}  // namespace rotorsweep::app
