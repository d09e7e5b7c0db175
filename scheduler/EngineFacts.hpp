#pragma once
/// \file EngineFacts.hpp
/// The build and library facts of a job kind, flattened once per sweep into the texts the
/// builds table stores (so the writer thread only binds strings, once per build).

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace rotorsweep::sched {

/// Columns of the builds table taken from a kind's info JSON.
struct EngineFacts {
  std::string version;
  std::string git_commit;
  std::optional<int> git_dirty;  ///< 1 modified tree, 0 clean, unset unknown
  std::string compiler;
  std::string cxx_flags;
  std::string build_type;
  std::string eigen_version;
  std::string sundials_version;
  std::string nlohmann_json_version;
  std::string info_json;  ///< the whole info JSON as text

  bool operator==(const EngineFacts&) const = default;

  /// Flattens an info JSON {version, git_commit, git_dirty, compiler, cxx_flags, build_type,
  /// libraries {eigen, sundials, nlohmann_json}}; missing members give "".
  static std::shared_ptr<const EngineFacts> from_info(const nlohmann::json& info);
};

}  // namespace rotorsweep::sched
