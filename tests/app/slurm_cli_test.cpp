/// \file slurm_cli_test.cpp
/// `rotorsweep slurm` on its output (no Slurm here: the scripts are run with bash as Slurm
/// would run them, SLURM_ARRAY_TASK_ID set per task): the directives asked for; four tasks
/// plus the merge give the local run's store job by job; after a task that never ran, a
/// second `slurm` asks for that shard alone, and running it completes the study.

#include <gtest/gtest.h>

#include "study_subprocess.hpp"

namespace rotorsweep::study_test {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string physics(const std::string& db) {
  return scalar(db,
                "SELECT group_concat(job_key || ' ' || status || ' ' || result, char(10)) FROM "
                "(SELECT * FROM jobs JOIN results USING(job_key) ORDER BY job_key)");
}

/// Runs an sbatch script with bash as array task `task` (or as a plain job, task < 0); its
/// output goes to TAG.out / TAG.err.
Workdir::Result run_script(Workdir& w, const std::string& script, int task,
                           const std::string& tag) {
  std::vector<std::string> args{"/usr/bin/env"};
  if (task >= 0) args.push_back("SLURM_ARRAY_TASK_ID=" + std::to_string(task));
  args.push_back("SLURM_CPUS_PER_TASK=1");
  args.push_back("/bin/bash");
  args.push_back(script);
  Child c(args, w.path(tag + ".out"), w.path(tag + ".err"), w.path(""));
  const int code = c.wait();
  return {code, c.out(), c.err()};
}

TEST(SlurmCli, ScriptsCarryTheDirectivesAndTheShardsOfTheStudy) {
  Workdir w;
  const std::string study = w.write("s.json", sleep_study("sl", 12, 0));
  const auto r =
      w.run({"slurm", study, "--shards", "4", "--partition", "short", "--time", "0:30:00", "--cpus",
             "3", "--account", "rotor", "--dir", w.path("d"), "--db", w.path("main.sqlite")});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "in 4 of 4 shards")) << r.out;
  EXPECT_TRUE(contains(r.out, "sbatch --dependency=afterany:$id")) << r.out;
  const std::string array = Child::slurp(w.path("d/sl.array.sbatch"));
  const std::string merge = Child::slurp(w.path("d/sl.merge.sbatch"));
  for (const char* line :
       {"#SBATCH --array=0-3\n", "#SBATCH --cpus-per-task=3\n", "#SBATCH --partition=short\n",
        "#SBATCH --time=0:30:00\n", "#SBATCH --account=rotor\n", "--shard \"$K/4\"",
        "-j \"${SLURM_CPUS_PER_TASK:-3}\""}) {
    EXPECT_TRUE(contains(array, line)) << line << " missing in\n" << array;
  }
  EXPECT_TRUE(contains(array, w.path("d/logs/shard-%a.out"))) << array;
  EXPECT_TRUE(contains(merge, "merge --db '" + w.path("main.sqlite") + "'")) << merge;
  EXPECT_TRUE(contains(merge, "#SBATCH --partition=short\n")) << merge;
  // Without a task id the array script refuses to run.
  EXPECT_NE(run_script(w, w.path("d/sl.array.sbatch"), -1, "notask").code, 0);
}

TEST(SlurmCli, TasksPlusMergeEqualTheLocalRunAndAResubmissionRunsOnlyTheMissingShard) {
  Workdir w;
  const std::string study = w.write("s.json", sleep_study("sl", 24, 0));
  ASSERT_EQ(w.run({"run", study, "--db", w.path("local.sqlite"), "--progress", "none"}).code, 0);
  const std::vector<std::string> slurm{"slurm", study,       "--shards", "4",
                                       "--dir", w.path("d"), "--db",     w.path("main.sqlite")};
  ASSERT_EQ(w.run(slurm).code, 0);
  const std::string array = w.path("d/sl.array.sbatch");
  const std::string merge = w.path("d/sl.merge.sbatch");
  for (int task : {0, 1, 2}) {  // task 3 never ran (killed, or its node failed)
    const auto t = run_script(w, array, task, "task" + std::to_string(task));
    ASSERT_EQ(t.code, 0) << t.out << t.err;
  }
  const auto m = run_script(w, merge, -1, "merge1");
  ASSERT_EQ(m.code, 0) << m.out << m.err;
  EXPECT_TRUE(contains(m.out, "merged stores (3)")) << m.out;

  const auto again = w.run(slurm);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_TRUE(contains(again.out, "in 1 of 4 shards")) << again.out;
  EXPECT_TRUE(contains(Child::slurp(array), "#SBATCH --array=3\n"));
  const auto t3 = run_script(w, array, 3, "task3");
  ASSERT_EQ(t3.code, 0) << t3.out << t3.err;
  EXPECT_TRUE(contains(t3.out, "0 cached ok")) << "shard 3 had nothing stored: " << t3.out;
  const auto m2 = run_script(w, merge, -1, "merge2");
  ASSERT_EQ(m2.code, 0) << m2.out << m2.err;
  EXPECT_EQ(physics(w.path("main.sqlite")), physics(w.path("local.sqlite")));
  EXPECT_EQ(scalar(w.path("main.sqlite"), "SELECT count(*) FROM study_sl WHERE status = 'ok'"),
            "24");
  const auto done = w.run(slurm);
  EXPECT_TRUE(contains(done.out, "nothing to run")) << done.out;
}

}  // namespace
}  // namespace rotorsweep::study_test
