/// \file SpecDifference.cpp
#include "scheduler/SpecDifference.hpp"

#include "scheduler/CanonicalJson.hpp"
#include "scheduler/JsonPointerToken.hpp"

namespace rotorsweep::sched {
namespace {

void diff(const nlohmann::json& a, const nlohmann::json& b, const std::string& at,
          std::vector<SpecDifference>& out) {
  if (a.is_object() && b.is_object()) {
    for (const auto& [name, value] : a.items()) {
      const auto it = b.find(name);
      if (it == b.end()) {
        out.push_back({at + "/" + escape_pointer_token(name), value, std::nullopt});
      } else {
        diff(value, *it, at + "/" + escape_pointer_token(name), out);
      }
    }
    for (const auto& [name, value] : b.items()) {
      if (!a.contains(name))
        out.push_back({at + "/" + escape_pointer_token(name), std::nullopt, value});
    }
    return;
  }
  if (a.is_array() && b.is_array() && a.size() == b.size()) {
    for (std::size_t i = 0; i < a.size(); ++i) diff(a[i], b[i], at + "/" + std::to_string(i), out);
    return;
  }
  if (canonical_json(a) != canonical_json(b)) out.push_back({at.empty() ? "/" : at, a, b});
}

std::string value_text(const std::optional<nlohmann::json>& v) {
  return v ? v->dump() : "(absent)";
}

}  // namespace

std::vector<SpecDifference> spec_differences(const nlohmann::json& from, const nlohmann::json& to) {
  std::vector<SpecDifference> out;
  diff(from, to, "", out);
  return out;
}

std::string difference_text(const SpecDifference& d) {
  return d.pointer + ": " + value_text(d.from) + " -> " + value_text(d.to);
}

}  // namespace rotorsweep::sched
