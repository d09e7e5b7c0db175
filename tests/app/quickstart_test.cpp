/// \file quickstart_test.cpp
/// `make run` (scripts/quickstart.sh) works end to end: the study runs, the table and the CSV
/// export are written and, with gnuplot installed (a dependency of the project), the plot is
/// drawn from the exported CSV. An export format change once broke the plot step silently
/// for everything but `make run`.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

TEST(Quickstart, MakeRunScriptWritesTableCsvAndPlot) {
  namespace fs = std::filesystem;
  const fs::path out = fs::temp_directory_path() / ("rs_quickstart_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const fs::path build = fs::path(ROTORSWEEP_EXE).parent_path().parent_path();
  const std::string cmd = "RS_RESULTS='" + out.string() + "' bash '" +
                          std::string(ROTORSWEEP_SOURCE_DIR) + "/scripts/quickstart.sh' '" +
                          build.string() + "' > '" + (out.string() + ".log") + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream log(out.string() + ".log");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  ASSERT_EQ(rc, 0) << text;
  EXPECT_NE(text.find("(22 points)"), std::string::npos) << text;
  ASSERT_TRUE(fs::exists(out / "quickstart.csv"));
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
    ASSERT_TRUE(fs::exists(out / "quickstart.png")) << text;
    EXPECT_GT(fs::file_size(out / "quickstart.png"), 10000u);
  }
  fs::remove_all(out);
  fs::remove(out.string() + ".log");
}

}  // namespace
