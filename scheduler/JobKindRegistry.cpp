/// \file JobKindRegistry.cpp
#include "scheduler/JobKindRegistry.hpp"

#include <stdexcept>

namespace rotorsweep::sched {

void JobKindRegistry::add(JobKind kind) {
  if (kind.name.empty()) throw std::invalid_argument("job kind without a name");
  if (!kind.validate || !kind.normalize || !kind.run) {
    throw std::invalid_argument("job kind " + kind.name + ": validate, normalize and run needed");
  }
  if (kinds_.count(kind.name) != 0) {
    throw std::invalid_argument("job kind " + kind.name + " registered twice");
  }
  std::string name = kind.name;
  kinds_.emplace(std::move(name), std::move(kind));
}

const JobKind* JobKindRegistry::find(const std::string& name) const {
  const auto it = kinds_.find(name);
  return it == kinds_.end() ? nullptr : &it->second;
}

const JobKind& JobKindRegistry::for_spec(const nlohmann::json& spec) const {
  if (!spec.is_object()) throw std::runtime_error("/: a job spec must be a JSON object");
  const auto it = spec.find("schema");
  if (it == spec.end() || !it->is_string()) {
    throw std::runtime_error("/schema: a string naming the job kind, e.g. \"rotorsweep.job/1\"");
  }
  const JobKind* kind = find(it->get<std::string>());
  if (kind == nullptr) {
    std::string known;
    for (const auto& [name, k] : kinds_) known += (known.empty() ? "" : ", ") + name;
    throw std::runtime_error("/schema: unknown job kind \"" + it->get<std::string>() +
                             "\" (known: " + known + ")");
  }
  return *kind;
}

std::vector<std::string> JobKindRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& [name, kind] : kinds_) out.push_back(name);
  return out;
}

}  // namespace rotorsweep::sched
