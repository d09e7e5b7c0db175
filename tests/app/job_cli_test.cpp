/// \file job_cli_test.cpp
/// The `rotorsweep job` and `rotorsweep validate` commands as a subprocess: invalid input gives
/// exit code 2 and an error naming the JSON pointer; every example job validates and runs to a
/// result that satisfies result.schema.json.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "engine/core/SpecError.hpp"
#include "engine/jobs/SchemaValidator.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// What a finished subprocess left behind.
struct Outcome {
  int exit_code = -1;  ///< exit status, or -1 if it did not exit normally
  std::string out;     ///< standard output
  std::string err;     ///< standard error
};

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

/// Single-quotes a word for /bin/sh.
std::string shell_quote(const std::string& word) {
  std::string quoted = "'";
  for (const char c : word) {
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return quoted + "'";
}

/// A scratch directory for one test, removed at the end.
class ScratchDir {
 public:
  ScratchDir() {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() /
            ("rotorsweep_cli_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

/// Runs `rotorsweep <args...>` (bounded by `timeout_s`), capturing both output streams.
Outcome run_rotorsweep(const std::vector<std::string>& args, const ScratchDir& scratch,
                       int timeout_s = 120) {
  const fs::path out = scratch.path() / "stdout.txt";
  const fs::path err = scratch.path() / "stderr.txt";
  // Built by appending only: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
  std::string command = "timeout ";
  command += std::to_string(timeout_s);
  command += ' ';
  command += shell_quote(ROTORSWEEP_EXE);
  for (const std::string& a : args) {
    command += ' ';
    command += shell_quote(a);
  }
  command += " >";
  command += shell_quote(out.string());
  command += " 2>";
  command += shell_quote(err.string());
  command += " </dev/null";
  const int status = std::system(command.c_str());
  Outcome outcome;
  if (status != -1 && WIFEXITED(status)) {
    outcome.exit_code = WEXITSTATUS(status);
  }
  outcome.out = read_text(out);
  outcome.err = read_text(err);
  return outcome;
}

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

/// A small valid job (the CLI cases below each break one thing in it).
json valid_job() {
  return json::parse(R"({
    "schema": "rotorsweep.job/1",
    "analysis": "trim",
    "rotor": {"blades": 4, "solidity": 0.07, "lock_number": 5.5,
              "blade": {"model": "rigid", "dofs": ["flap"], "flap_frequency_per_rev": 1.0}},
    "condition": {"advance_ratio": 0.0},
    "trim": {"type": "fixed_controls", "controls_deg": {"theta0": 8}}
  })");
}

/// The example jobs, sorted (the physics engineer adds them; new ones are picked up).
std::vector<fs::path> example_jobs() {
  std::vector<fs::path> found;
  const fs::path dir = fs::path(ROTORSWEEP_SOURCE_DIR) / "studies" / "examples";
  if (fs::is_directory(dir)) {
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      const std::string suffix = ".job.json";
      if (entry.is_regular_file() && name.size() > suffix.size() &&
          name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
        found.push_back(entry.path());
      }
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

// ---------------------------------------------------------------------------------------------
// Invalid input: exit code 2, error naming the pointer, for both `validate` and `job`.

/// One way of breaking the valid job, and the pointer the error must name.
struct BadJob {
  const char* name;
  void (*spoil)(json&);
  const char* pointer;
  const char* words;  ///< a fragment of the explanation the error must contain
};

const BadJob kBadJobs[] = {
    {"missing_required", [](json& j) { j["rotor"].erase("lock_number"); }, "/rotor/lock_number",
     "lock_number"},
    {"wrong_type", [](json& j) { j["rotor"]["blades"] = "four"; }, "/rotor/blades",
     "expected an integer"},
    {"out_of_range", [](json& j) { j["rotor"]["blade"]["flap_frequency_per_rev"] = -1.0; },
     "/rotor/blade/flap_frequency_per_rev", "must be > 0"},
    {"unknown_model",
     [](json& j) {
       j["aero"] = {{"model", "vortex_lattice"}};
     },
     "/aero/model", "quasi_steady"},
    {"unknown_property", [](json& j) { j["rotor"]["blade"]["flap_freq"] = 1.1; },
     "/rotor/blade/flap_freq", "flap_freq"},
    {"constant_inflow_without_lambda",
     [](json& j) {
       j["inflow"] = {{"model", "constant"}};
     },
     "/inflow/lambda", "lambda"},
};

/// Names the case in test output (instead of a byte dump).
void PrintTo(const BadJob& bad, std::ostream* os) { *os << bad.name; }

class BadJobTest : public ::testing::TestWithParam<std::tuple<std::string, BadJob>> {};

TEST_P(BadJobTest, ExitsWithCode2AndNamesThePointer) {
  const auto& [command, bad] = GetParam();
  ScratchDir scratch;
  json job = valid_job();
  bad.spoil(job);
  const fs::path file = scratch.path() / "bad.job.json";
  write_text(file, job.dump(2));

  const Outcome o = run_rotorsweep({command, file.string()}, scratch);
  EXPECT_EQ(o.exit_code, 2) << "stderr: " << o.err;
  EXPECT_NE(o.err.find(bad.pointer), std::string::npos)
      << "stderr does not name " << bad.pointer << ":\n"
      << o.err;
  EXPECT_NE(o.err.find(bad.words), std::string::npos)
      << "stderr does not say '" << bad.words << "':\n"
      << o.err;
}

INSTANTIATE_TEST_SUITE_P(Cli, BadJobTest,
                         ::testing::Combine(::testing::Values(std::string("validate"),
                                                              std::string("job")),
                                            ::testing::ValuesIn(kBadJobs)),
                         [](const ::testing::TestParamInfo<BadJobTest::ParamType>& info) {
                           return std::get<0>(info.param) + "_" + std::get<1>(info.param).name;
                         });

class CliInput : public ::testing::TestWithParam<std::string> {};

TEST_P(CliInput, MalformedJsonGivesLineAndColumn) {
  ScratchDir scratch;
  const fs::path file = scratch.path() / "malformed.job.json";
  // The stray second comma is on line 3.
  write_text(file,
             "{\n  \"schema\": \"rotorsweep.job/1\",\n  \"analysis\": \"trim\",,\n"
             "  \"rotor\": {}\n}\n");
  const Outcome o = run_rotorsweep({GetParam(), file.string()}, scratch);
  EXPECT_EQ(o.exit_code, 2) << "stderr: " << o.err;
  // Either words ("line 3, column 22") or the compiler style ("file:3:22").
  const bool words =
      o.err.find("line 3") != std::string::npos && lower(o.err).find("column") != std::string::npos;
  const bool compiler_style = std::regex_search(o.err, std::regex(":3:[0-9]+"));
  EXPECT_TRUE(words || compiler_style) << "no line/column in stderr: " << o.err;
}

TEST_P(CliInput, MissingFileGivesCode2AndNamesTheFile) {
  ScratchDir scratch;
  const fs::path file = scratch.path() / "no_such_file.job.json";
  const Outcome o = run_rotorsweep({GetParam(), file.string()}, scratch);
  EXPECT_EQ(o.exit_code, 2) << "stderr: " << o.err;
  EXPECT_NE(o.err.find("no_such_file.job.json"), std::string::npos) << "stderr: " << o.err;
}

TEST_P(CliInput, DocumentThatIsNotAnObject) {
  ScratchDir scratch;
  const fs::path file = scratch.path() / "array.job.json";
  write_text(file, "[1, 2, 3]\n");
  const Outcome o = run_rotorsweep({GetParam(), file.string()}, scratch);
  EXPECT_EQ(o.exit_code, 2) << "stderr: " << o.err;
  EXPECT_FALSE(o.err.empty());
}

INSTANTIATE_TEST_SUITE_P(Cli, CliInput, ::testing::Values("validate", "job"));

// ---------------------------------------------------------------------------------------------
// Valid input

TEST(CliValidate, ValidJobPrintsOk) {
  ScratchDir scratch;
  const fs::path file = scratch.path() / "good.job.json";
  write_text(file, valid_job().dump(2));
  const Outcome o = run_rotorsweep({"validate", file.string()}, scratch);
  EXPECT_EQ(o.exit_code, 0) << "stderr: " << o.err;
  EXPECT_NE(lower(o.out).find("ok"), std::string::npos) << "stdout: " << o.out;
}

TEST(CliValidate, EveryExampleJobIsValid) {
  const std::vector<fs::path> examples = example_jobs();
  // The examples are part of the repository: none found is a failure, not a skip.
  ASSERT_FALSE(examples.empty()) << "no studies/examples/*.job.json: nothing was validated";
  for (const fs::path& file : examples) {
    SCOPED_TRACE(file.filename().string());
    ScratchDir scratch;
    const Outcome o = run_rotorsweep({"validate", file.string()}, scratch);
    EXPECT_EQ(o.exit_code, 0) << "stderr: " << o.err;
    EXPECT_NE(lower(o.out).find("ok"), std::string::npos) << "stdout: " << o.out;
  }
}

TEST(CliJob, EveryExampleRunsToASchemaValidResult) {
  const std::vector<fs::path> examples = example_jobs();
  ASSERT_FALSE(examples.empty()) << "no studies/examples/*.job.json: nothing was run";
  for (const fs::path& file : examples) {
    SCOPED_TRACE(file.filename().string());
    ScratchDir scratch;
    const Outcome o = run_rotorsweep({"job", file.string()}, scratch, 300);
    EXPECT_EQ(o.exit_code, 0) << "stderr: " << o.err;
    json result;
    try {
      result = json::parse(o.out);
    } catch (const json::parse_error& e) {
      ADD_FAILURE() << "stdout is not JSON (" << e.what() << "):\n" << o.out.substr(0, 2000);
      continue;
    }
    try {
      rotorsweep::jobs::validate_against_schema(result, rotorsweep::jobs::SchemaKind::kResult);
    } catch (const rotorsweep::SpecError& e) {
      ADD_FAILURE() << "result violates result.schema.json: " << e.what();
    }
    EXPECT_EQ(result.value("status", ""), "ok") << result.value("error", "");
    EXPECT_EQ(result.value("analysis", ""), json::parse(read_text(file)).value("analysis", "?"));
  }
}

}  // namespace
