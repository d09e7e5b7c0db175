/// \file SlurmScript.cpp
#include "scheduler/SlurmScript.hpp"

namespace rotorsweep::sched {
namespace {

/// The #SBATCH lines both scripts share.
std::string common_directives(const SlurmOptions& o) {
  std::string out;
  if (!o.partition.empty()) out += "#SBATCH --partition=" + o.partition + "\n";
  if (!o.time.empty()) out += "#SBATCH --time=" + o.time + "\n";
  if (!o.account.empty()) out += "#SBATCH --account=" + o.account + "\n";
  return out;
}

}  // namespace

std::string slurm_array_spec(const std::vector<std::uint32_t>& tasks) {
  std::string out;
  for (std::size_t i = 0; i < tasks.size();) {
    std::size_t j = i;
    while (j + 1 < tasks.size() && tasks[j + 1] == tasks[j] + 1) ++j;
    if (!out.empty()) out += ",";
    out += std::to_string(tasks[i]);
    if (j > i) {
      out += '-';
      out += std::to_string(tasks[j]);
    }
    i = j + 1;
  }
  return out;
}

std::string shell_quote(const std::string& word) {
  std::string out = "'";
  for (char c : word) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

SlurmScripts slurm_scripts(const SlurmOptions& o) {
  std::vector<std::uint32_t> tasks = o.tasks;
  if (tasks.empty()) {
    for (std::uint32_t k = 0; k < o.shards; ++k) tasks.push_back(k);
  }
  const std::string n = std::to_string(o.shards);
  const std::string rs = shell_quote(o.rotorsweep);
  const std::string dir = shell_quote(o.shard_dir);
  const std::string main = shell_quote(o.main_db);
  SlurmScripts s;
  s.array = "#!/bin/bash\n# rotorsweep: study " + o.study_name + " in " + n +
            " shards, one array task each (written by `rotorsweep slurm`).\n"
            "#SBATCH --job-name=rs-" +
            o.study_name + "\n#SBATCH --array=" + slurm_array_spec(tasks) +
            "\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=" + std::to_string(o.cpus) + "\n" +
            common_directives(o) + "#SBATCH --output=" + o.shard_dir + "/logs/shard-%a.out\n" +
            "set -u\n"
            "K=${SLURM_ARRAY_TASK_ID:?not a Slurm array task}\n"
            "SHARD=" +
            dir +
            "/shard-$K.sqlite\n"
            "# A new shard store starts from the main store when there is one, so jobs already\n"
            "# stored ok there (an earlier submission, a study since grown) are not run again.\n"
            "if [ ! -e \"$SHARD\" ] && [ -e " +
            main + " ]; then\n  " + rs + " merge --db \"$SHARD\" " + main +
            " || exit 2\nfi\n"
            "exec " +
            rs + " run " + shell_quote(o.study_path) + " --shard \"$K/" + n +
            "\" --db \"$SHARD\" -j \"${SLURM_CPUS_PER_TASK:-" + std::to_string(o.cpus) +
            "}\" --progress plain\n";
  s.merge = "#!/bin/bash\n# rotorsweep: merges the " + n + " shard stores of study " +
            o.study_name +
            " into the main store; submitted with --dependency=afterany on the array.\n"
            "#SBATCH --job-name=rs-" +
            o.study_name + "-merge\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n" +
            common_directives(o) + "#SBATCH --output=" + o.shard_dir + "/logs/merge.out\n" +
            "set -u\nshopt -s nullglob\n"
            "shards=(" +
            dir +
            "/shard-*.sqlite)\n"
            "if [ ${#shards[@]} -eq 0 ]; then\n  echo \"rotorsweep: no shard stores in \"" +
            dir + " >&2\n  exit 2\nfi\n" + rs + " merge --db " + main +
            " \"${shards[@]}\"\n"
            "rc=$?\n" +
            rs + " status --db " + main + "\nexit $rc\n";
  return s;
}

}  // namespace rotorsweep::sched
