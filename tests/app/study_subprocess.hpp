#pragma once
/// \file study_subprocess.hpp
/// Runs the real rotorsweep binary as a child process for the study command tests.

#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "scheduler/Database.hpp"

namespace rotorsweep::study_test {

/// A started child process with stdout and stderr redirected to files.
class Child {
 public:
  Child(const std::vector<std::string>& args, const std::string& out_path,
        const std::string& err_path, const std::string& cwd)
      : out_path_(out_path), err_path_(err_path) {
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(126);
      const int out = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int in = ::open("/dev/null", O_RDONLY);
      ::dup2(out, 1);
      ::dup2(err, 2);
      ::dup2(in, 0);
      std::vector<char*> argv;
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
  }
  ~Child() {
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  void signal(int sig) const { ::kill(pid_, sig); }

  /// Waits for the exit; returns the exit code, or 128 + signal number if killed.
  int wait(std::chrono::seconds limit = std::chrono::seconds(120)) {
    const auto deadline = std::chrono::steady_clock::now() + limit;
    int status = 0;
    while (true) {
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_) break;
      if (std::chrono::steady_clock::now() > deadline) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
        reaped_ = true;
        throw std::runtime_error("child did not finish in time");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    reaped_ = true;
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    return 128 + WTERMSIG(status);
  }

  std::string out() const { return slurp(out_path_); }
  std::string err() const { return slurp(err_path_); }

  static std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  std::string out_path_;
  std::string err_path_;
};

/// A temporary working directory and helpers to run the binary inside it.
class Workdir {
 public:
  Workdir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "rs_study_XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    dir_ = pattern;
  }
  ~Workdir() { std::filesystem::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  /// Writes a file in the directory; returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
    return path(name);
  }

  /// Copies the repository's example job `name` (studies/examples) into the directory and
  /// returns its name, for a study's base "$ref" (references stay inside the working
  /// directory, the default root).
  std::string example(const std::string& name) const {
    std::filesystem::copy_file(std::string(ROTORSWEEP_SOURCE_DIR) + "/studies/examples/" + name,
                               dir_ / name, std::filesystem::copy_options::overwrite_existing);
    return name;
  }

  /// Starts `rotorsweep args...` with the directory as working directory.
  std::unique_ptr<Child> start(const std::vector<std::string>& args) {
    std::vector<std::string> full{ROTORSWEEP_EXE};
    full.insert(full.end(), args.begin(), args.end());
    ++runs_;
    return std::make_unique<Child>(full, path("out" + std::to_string(runs_) + ".txt"),
                                   path("err" + std::to_string(runs_) + ".txt"), dir_.string());
  }

  /// Runs to completion: {exit code, stdout, stderr}.
  struct Result {
    int code;
    std::string out;
    std::string err;
  };
  Result run(const std::vector<std::string>& args) {
    auto child = start(args);
    const int code = child->wait();
    return {code, child->out(), child->err()};
  }

 private:
  std::filesystem::path dir_;
  int runs_ = 0;
};

/// First column of the first row of `sql` on a read-only connection ("" if no row or error).
inline std::string scalar(const std::string& db, const std::string& sql) {
  try {
    sched::Database d(db, sched::Database::Mode::read_only);
    sched::Statement st = d.prepare(sql);
    return st.step() ? st.column_text(0) : "";
  } catch (const std::exception&) {
    return "";
  }
}

/// Polls until `condition` holds or `limit` passes; returns whether it held.
inline bool eventually(const std::function<bool()>& condition,
                       std::chrono::milliseconds limit = std::chrono::seconds(60)) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

/// A study of the test-only job kind: `points` values of /x, each sleeping `sleep_ms`.
inline std::string sleep_study(const std::string& name, int points, int sleep_ms,
                               const std::string& extra = "") {
  std::string values;
  for (int i = 0; i < points; ++i) {
    if (i) values += ",";
    values += std::to_string(i);
  }
  return R"({"schema":"rotorsweep.study/1","name":")" + name +
         R"(","base":{"schema":"rotorsweep.testjob/1","sleep_ms":)" + std::to_string(sleep_ms) +
         R"(},"axes":[{"path":"/x","values":[)" + values + "]}]" + extra +
         R"(,"outputs":{"value":"/value","m1_sigma":"/modes/label=m1/sigma"}})";
}

}  // namespace rotorsweep::study_test
