#pragma once
/// \file StoreMerge.hpp
/// Content-addressed merge of one store (a shard's) into another, in one transaction: every
/// job of the source is kept once by its key; an ok result is never replaced by a failed one;
/// a failed or timed-out job is replaced by the source's ok one; two ok results of one key
/// that differ are a determinism violation, recorded in merge_conflicts (both kept) and
/// counted. Runs (matched by their facts), builds (by their facts), studies (the newer
/// definition wins, the other goes to study_history) and provenance come along, mapped to
/// this store's ids. Merging the same source again changes nothing (the transaction is rolled
/// back when it would add nothing).

#include <cstdint>
#include <string>

#include "scheduler/Store.hpp"

namespace rotorsweep::sched {

/// What merging one store did.
struct MergeReport {
  std::string source;
  std::uint64_t source_jobs = 0;
  std::uint64_t runs_added = 0;
  std::uint64_t runs_updated = 0;  ///< runs here that had not ended and ended in the source
  std::uint64_t builds_added = 0;
  std::uint64_t studies_changed = 0;
  std::uint64_t jobs_added = 0;
  std::uint64_t jobs_replaced = 0;
  std::uint64_t jobs_kept = 0;
  std::uint64_t conflicts = 0;      ///< keys whose two ok results differ (new or known)
  std::uint64_t conflicts_new = 0;  ///< rows added to merge_conflicts
  bool changed = false;             ///< false: nothing new, nothing written
  double wall_s = 0;

  /// Whether anything was added or changed.
  bool anything() const;
};

/// Merges the store at `source` into `main` (opened for writing, no transaction open) in one
/// transaction that holds the write lock of `main` only (the source is read, never written).
/// Throws std::runtime_error (nothing written) if the source is missing, is not a store, has
/// a newer schema than this rotorsweep, or a statement fails.
MergeReport merge_store(Store& main, const std::string& source);

}  // namespace rotorsweep::sched
