#pragma once
/// \file JobKindRegistry.hpp
/// The job kinds an application registered, looked up by a spec's "schema" member.

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scheduler/JobKind.hpp"

namespace rotorsweep::sched {

/// Name -> JobKind. Filled once at start-up, read-only while jobs run.
class JobKindRegistry {
 public:
  /// Adds a kind; throws std::invalid_argument if the name is empty or already registered or
  /// a function is missing.
  void add(JobKind kind);

  /// The kind named `name`, or nullptr.
  const JobKind* find(const std::string& name) const;

  /// The kind of a spec (by its "schema" member). Throws std::runtime_error
  /// "/schema: ..." if the member is missing or names no registered kind.
  const JobKind& for_spec(const nlohmann::json& spec) const;

  /// Registered names, sorted.
  std::vector<std::string> names() const;

 private:
  std::map<std::string, JobKind> kinds_;
};

}  // namespace rotorsweep::sched
