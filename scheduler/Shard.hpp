#pragma once
/// \file Shard.hpp
/// One of N disjoint parts of a study's jobs, chosen by job key: a job's part depends only on
/// its key and N, so a grown study keeps every old job in its old shard, and N processes with
/// parts 0..N-1 run each job of the plan exactly once.

#include <cstdint>
#include <string>
#include <string_view>

namespace rotorsweep::sched {

/// Part `index` of `count` (0 <= index < count).
struct Shard {
  std::uint32_t index = 0;
  std::uint32_t count = 1;
};

/// Parses "K/N" (decimal, 0 <= K < N <= 1,000,000). Throws std::invalid_argument
/// "--shard K/N: ..." naming what is wrong.
Shard parse_shard(std::string_view text);

/// The part of a job key: its key range. The key's first 8 hex digits as an unsigned 32-bit
/// integer v give part floor(v * count / 2^32), so part k holds the keys from k/count to
/// (k+1)/count of the key space (SHA-256 digits are uniform, so parts are even to within
/// sampling noise), and a part's keys are contiguous in the stores' job_key indexes: a merge
/// of shards inserts each shard into one stretch of the index instead of all over it. Throws
/// std::invalid_argument for a key that does not start with 16 hex digits, or count 0.
std::uint32_t shard_of(std::string_view key, std::uint32_t count);

/// Whether the job of `key` belongs to `shard`.
inline bool in_shard(std::string_view key, const Shard& shard) {
  return shard_of(key, shard.count) == shard.index;
}

/// "K/N".
std::string to_string(const Shard& shard);

}  // namespace rotorsweep::sched
