/// \file DistributedCommands.cpp
/// `merge` (stores of shards into one) and `slurm` (a job array of shards plus its merge).

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "app/Commands.hpp"
#include "app/StudyJobKinds.hpp"
#include "scheduler/Shard.hpp"
#include "scheduler/SlurmScript.hpp"
#include "scheduler/Store.hpp"
#include "scheduler/StoreMerge.hpp"
#include "scheduler/Sweep.hpp"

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

/// Options of `slurm`.
struct SlurmArgs {
  std::string study;
  std::string db;
  std::string dir;
  std::uint32_t shards = 1;
  int cpus = 1;
  std::string partition;
  std::string time;
  std::string account;
  bool submit = false;
};

/// The absolute path of the running binary (the tasks run the same one).
std::string this_binary() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("rotorsweep") : p.string();
}

bool write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  return static_cast<bool>(out);
}

/// Runs `sbatch --parsable ARGS` and returns the job id it prints ("" after printing why not).
std::string sbatch(const std::string& args) {
  const std::string command = "sbatch --parsable " + args + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return "";
  std::string out;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
  const int rc = ::pclose(pipe);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  if (rc != 0 || out.empty()) {
    std::cerr << "rotorsweep: " << command << " failed: " << out << "\n";
    return "";
  }
  return out.substr(0, out.find(';'));  // "id;cluster" on multi-cluster sites
}

int slurm_command(const SlurmArgs& args) {
  std::unique_ptr<sched::Study> study;
  try {
    study = std::make_unique<sched::Study>(sched::Study::load(args.study));
  } catch (const std::exception& e) {
    std::cerr << "rotorsweep: invalid study " << args.study << ": " << e.what() << "\n";
    return 2;
  }
  const std::string db =
      std::filesystem::absolute(args.db.empty() ? "results/" + study->name() + ".sqlite" : args.db)
          .string();
  const std::string dir =
      std::filesystem::absolute(args.dir.empty() ? "results/" + study->name() + ".slurm" : args.dir)
          .lexically_normal()
          .string();
  // The shards with work left: the keys the main store lacks (a re-submission after a
  // partial failure runs only those shards).
  const sched::JobKindRegistry kinds = study_job_kinds();
  sched::SweepOptions options;
  options.progress = sched::ProgressMode::none;
  sched::SweepPlan plan;
  try {
    plan = sched::Sweep(kinds, options).plan(*study, db);
  } catch (const std::exception& e) {
    std::cerr << "rotorsweep: invalid input: " << e.what() << "\n";
    return 2;
  }
  std::set<std::uint32_t> pending;
  for (const sched::PointKey& p : plan.to_run) pending.insert(sched::shard_of(p.key, args.shards));
  std::cout << "study " << study->name() << ": " << plan.distinct_jobs << " distinct jobs, "
            << plan.to_run.size() << " not in " << db << ", in " << pending.size() << " of "
            << args.shards << " shards\n";
  if (pending.empty()) {
    std::cout << "nothing to run: every job is stored in the main store\n";
    return 0;
  }
  sched::SlurmOptions o;
  o.rotorsweep = this_binary();
  o.study_path = std::filesystem::absolute(args.study).string();
  o.study_name = study->name();
  o.main_db = db;
  o.shard_dir = dir;
  o.shards = args.shards;
  o.tasks.assign(pending.begin(), pending.end());
  o.cpus = args.cpus;
  o.partition = args.partition;
  o.time = args.time;
  o.account = args.account;
  const sched::SlurmScripts scripts = sched::slurm_scripts(o);
  std::filesystem::create_directories(dir + "/logs");
  std::filesystem::create_directories(std::filesystem::path(db).parent_path());
  const std::string array_path = dir + "/" + study->name() + ".array.sbatch";
  const std::string merge_path = dir + "/" + study->name() + ".merge.sbatch";
  if (!write_text(array_path, scripts.array) || !write_text(merge_path, scripts.merge)) {
    std::cerr << "rotorsweep: cannot write the scripts in " << dir << "\n";
    return 2;
  }
  std::cout << "array: " << array_path << " (tasks " << sched::slurm_array_spec(o.tasks)
            << ")\nmerge: " << merge_path << "\n";
  if (!args.submit) {
    std::cout << "submit with:\n  id=$(sbatch --parsable " << sched::shell_quote(array_path)
              << ")\n  sbatch --dependency=afterany:$id " << sched::shell_quote(merge_path) << "\n";
    return 0;
  }
  const std::string array_id = sbatch(sched::shell_quote(array_path));
  if (array_id.empty()) return 2;
  const std::string merge_id =
      sbatch("--dependency=afterany:" + array_id + " " + sched::shell_quote(merge_path));
  if (merge_id.empty()) return 2;
  std::cout << "submitted: array job " << array_id << ", merge job " << merge_id
            << " (after the array)\n";
  return 0;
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

  auto slurm_args = std::make_shared<SlurmArgs>();
  auto* slurm = cli.add_subcommand(
      "slurm", "write (and --submit) a Slurm job array of shards and its dependent merge job");
  slurm->add_option("STUDY", slurm_args->study, "study file")->required();
  slurm->add_option("--shards", slurm_args->shards, "number of shards (array tasks)")
      ->required()
      ->check(CLI::Range(1, 1000000));
  slurm->add_option("--db", slurm_args->db,
                    "main store the merge job writes (default: results/<study name>.sqlite)");
  slurm->add_option("--dir", slurm_args->dir,
                    "scripts, shard stores and logs (default: results/<study name>.slurm)");
  slurm->add_option("--cpus", slurm_args->cpus, "CPUs per task, and -j of each shard (default 1)")
      ->check(CLI::Range(1, 1024));
  slurm->add_option("--partition", slurm_args->partition, "Slurm partition");
  slurm->add_option("--time", slurm_args->time, "time limit per task (Slurm syntax, e.g. 2:00:00)");
  slurm->add_option("--account", slurm_args->account, "Slurm account");
  slurm->add_flag(
      "--submit", slurm_args->submit,
      "submit both with sbatch (the merge after the array: afterany) and print the ids");
  slurm->callback([&exit_code, slurm_args] {
    try {
      exit_code = slurm_command(*slurm_args);
    } catch (const std::exception& e) {
      std::cerr << "rotorsweep: error: " << e.what() << "\n";
      exit_code = 2;
    }
  });
}

}  // namespace rotorsweep::app
