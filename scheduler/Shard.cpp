/// \file Shard.cpp
#include "scheduler/Shard.hpp"

#include <charconv>
#include <stdexcept>

namespace rotorsweep::sched {
namespace {

constexpr std::uint32_t kMaxShards = 1000000;

/// A non-negative decimal integer filling all of `text`, or throws.
std::uint32_t parse_count(std::string_view text, std::string_view whole, const char* what) {
  std::uint32_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
    throw std::invalid_argument("--shard " + std::string(whole) + ": " + what +
                                " is not a non-negative integer (write K/N, e.g. 0/4)");
  }
  return value;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

Shard parse_shard(std::string_view text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string_view::npos) {
    throw std::invalid_argument("--shard " + std::string(text) +
                                ": write K/N (part K of N, K from 0 to N-1), e.g. 0/4");
  }
  Shard s;
  s.index = parse_count(text.substr(0, slash), text, "K");
  s.count = parse_count(text.substr(slash + 1), text, "N");
  if (s.count == 0 || s.count > kMaxShards) {
    throw std::invalid_argument("--shard " + std::string(text) + ": N must be 1 to " +
                                std::to_string(kMaxShards));
  }
  if (s.index >= s.count) {
    throw std::invalid_argument("--shard " + std::string(text) + ": K must be 0 to N-1 (" +
                                std::to_string(s.count - 1) + ")");
  }
  return s;
}

std::uint32_t shard_of(std::string_view key, std::uint32_t count) {
  if (count == 0) throw std::invalid_argument("shard_of: zero shards");
  if (key.size() < 16) throw std::invalid_argument("shard_of: not a job key: " + std::string(key));
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < 16; ++i) {
    const int d = hex_digit(key[i]);
    if (d < 0) throw std::invalid_argument("shard_of: not a job key: " + std::string(key));
    v = (v << 4) | static_cast<std::uint64_t>(d);
  }
  // Part = floor(v32 * count / 2^32) for the leading 32 bits v32: parts are contiguous key
  // ranges (a shard's keys are neighbours in every key index, so merging it touches few
  // index pages); count <= 10^6 < 2^20 keeps the product below 2^52.
  return static_cast<std::uint32_t>(((v >> 32) * count) >> 32);
}

std::string to_string(const Shard& shard) {
  return std::to_string(shard.index) + "/" + std::to_string(shard.count);
}

}  // namespace rotorsweep::sched
