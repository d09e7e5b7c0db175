/// \file Explain.cpp
#include "scheduler/Explain.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>

#include "scheduler/CanonicalJson.hpp"
#include "scheduler/JsonInput.hpp"
#include "scheduler/JsonPointerToken.hpp"
#include "scheduler/Sha256.hpp"

namespace rotorsweep::sched {
StudyExplanation explain_study(const Sweep& sweep, const JobKindRegistry& kinds, const Study& study,
                               const std::string& db_path, std::size_t max_points,
                               std::size_t max_candidates) {
  StudyExplanation out;
  out.plan = sweep.plan(study, db_path);
  std::unique_ptr<Store> store;
  if (std::filesystem::exists(db_path)) {
    try {
      store = std::make_unique<Store>(Store::open_read_only(db_path));
    } catch (const std::exception&) {
      store.reset();  // empty file: everything is new
    }
  }
  struct Candidate {
    std::string key;
    std::string model_version;
    nlohmann::json spec;
  };
  std::map<std::string, std::vector<Candidate>> candidates;  // per kind, loaded on demand
  const auto candidates_of = [&](const std::string& kind) -> const std::vector<Candidate>& {
    auto it = candidates.find(kind);
    if (it != candidates.end()) return it->second;
    std::vector<Candidate>& list = candidates[kind];
    if (!store) return list;
    Statement st = store->db().prepare(
        "SELECT job_key, model_version, spec FROM jobs WHERE kind = ? AND status = 'ok' "
        "ORDER BY updated_at DESC LIMIT ?");
    st.bind(1, kind).bind(2, static_cast<std::int64_t>(max_candidates));
    while (st.step()) {
      list.push_back({st.column_text(0), st.column_text(1),
                      parse_json_input(st.column_text(2), "jobs.spec of " + st.column_text(0))});
    }
    return list;
  };

  std::map<std::string, bool> seen;
  for (const PointKey& p : out.plan.points) {
    if (out.points.size() >= max_points) break;
    const auto stored = out.plan.stored.find(p.key);
    if (stored != out.plan.stored.end() && stored->second.status == "ok") continue;
    if (!seen.emplace(p.key, true).second) continue;
    PointExplanation e;
    e.point = p.index;
    e.description = study.describe(p.index);
    e.key = p.key;
    if (stored == out.plan.stored.end()) {
      e.state = "new";
    } else {
      e.state = stored->second.status;
      e.error = stored->second.error;
    }
    const nlohmann::json spec = study.spec(p.index);
    const JobKind& kind = kinds.for_spec(spec);
    const nlohmann::json normalized = kind.normalize(spec);
    if (e.state == "new" && store) {
      Statement same = store->db().prepare(
          "SELECT job_key, model_version FROM jobs WHERE spec_hash = ? AND model_version <> ? "
          "ORDER BY updated_at DESC LIMIT 1");
      same.bind(1, Sha256::hex(canonical_json(normalized))).bind(2, kind.model_version);
      if (same.step()) {
        e.same_spec_key = same.column_text(0);
        e.same_spec_model_version = same.column_text(1);
      }
      // Nearest: fewest differing paths, then the smallest relative numeric distance.
      std::pair<std::size_t, double> best{std::numeric_limits<std::size_t>::max(), 0.0};
      for (const Candidate& c : candidates_of(kind.name)) {
        std::vector<SpecDifference> d = spec_differences(c.spec, normalized);
        if (c.model_version != kind.model_version) {
          d.push_back({"(model version)", c.model_version, kind.model_version});
        }
        double distance = 0;
        for (const SpecDifference& x : d) {
          if (x.from && x.to && x.from->is_number() && x.to->is_number()) {
            const double a = x.from->get<double>();
            const double b = x.to->get<double>();
            distance += std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-300});
          } else {
            distance += 1;
          }
        }
        const std::pair<std::size_t, double> score{d.size(), distance};
        if (score < best) {
          best = score;
          e.nearest_key = c.key;
          e.nearest_model_version = c.model_version;
          e.differences = std::move(d);
        }
      }
    }
    out.points.push_back(std::move(e));
  }
  return out;
}

}  // namespace rotorsweep::sched
