#pragma once
/// \file Commands.hpp
/// Registration of the command-line subcommands. Each group adds its subcommands to the CLI11
/// app; a subcommand's callback stores its exit code in `exit_code` (0 ok, 1 some jobs failed,
/// 2 invalid input or usage, 130 interrupted).

#include <CLI/CLI.hpp>

namespace rotorsweep::app {

/// `job`, `validate`, `info`: single jobs and schema checks (app/JobCommands.cpp).
void add_job_commands(CLI::App& cli, int& exit_code);

/// `run`, `status`, `query`, `export`, `explain`: studies and the store (app/StudyCommands.cpp).
void add_study_commands(CLI::App& cli, int& exit_code);

/// `merge`, `slurm`: stores of shards and cluster job arrays (app/DistributedCommands.cpp).
void add_distributed_commands(CLI::App& cli, int& exit_code);

}  // namespace rotorsweep::app
