#pragma once
/// \file SlurmScript.hpp
/// The sbatch scripts of `rotorsweep slurm`: a job array with one task per shard (each runs
/// `run STUDY --shard K/N` into its own store with -j = its CPUs) and a merge job meant to
/// depend on the array (afterany), which merges every shard store into the main one.

#include <cstdint>
#include <string>
#include <vector>

namespace rotorsweep::sched {

/// What the scripts run and ask Slurm for. Paths should be absolute: tasks start elsewhere.
struct SlurmOptions {
  std::string rotorsweep;  ///< the rotorsweep binary
  std::string study_path;  ///< the study file
  std::string study_name;
  std::string main_db;    ///< the store the merge job writes
  std::string shard_dir;  ///< shard-K.sqlite and logs/ go here
  std::uint32_t shards = 1;
  std::vector<std::uint32_t> tasks;  ///< shards to run (array indices), ascending; empty: all
  int cpus = 1;                      ///< --cpus-per-task, and -j of each shard
  std::string partition;             ///< "" : the cluster's default
  std::string time;                  ///< --time ("" : the partition's default)
  std::string account;               ///< "" : the user's default
};

/// The two scripts.
struct SlurmScripts {
  std::string array;  ///< sbatch script of the job array
  std::string merge;  ///< sbatch script of the merge job
};

/// A Slurm --array value for ascending indices: runs of consecutive ones as ranges ("0-3",
/// "1,3,5-7").
std::string slurm_array_spec(const std::vector<std::uint32_t>& tasks);

/// Single-quotes a word for bash ('it'\''s').
std::string shell_quote(const std::string& word);

/// Writes the scripts' text.
SlurmScripts slurm_scripts(const SlurmOptions& options);

}  // namespace rotorsweep::sched
