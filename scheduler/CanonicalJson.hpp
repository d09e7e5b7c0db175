#pragma once
/// \file CanonicalJson.hpp
/// The canonical text of a JSON value: what job keys and study hashes are computed from.
///
/// Rules: no whitespace; object members sorted by the bytes of their (UTF-8) names; strings
/// escaped as nlohmann::json::dump does (only '"', '\\' and control characters); numbers by
/// VALUE, not by spelling: integers and floats with equal value are the same number. A number
/// whose value is an integer in [-2^63, 2^64) is written as that exact decimal integer
/// (1, 1.0, 1e0 and 1.000 all give "1"; -0.0 gives "0"); any other number is written in the
/// shortest decimal form that reads back to the same double (std::to_chars), e.g. 0.1 -> "0.1",
/// 1e-7 -> "1e-07", 1e300 -> "1e+300". NaN and infinities are not JSON and are rejected.

#include <nlohmann/json.hpp>
#include <string>

namespace rotorsweep::sched {

/// Canonical text of `value` (see the file comment). Throws std::invalid_argument for NaN or
/// infinite numbers.
std::string canonical_json(const nlohmann::json& value);

/// Appends the canonical text of `value` to `out`.
void append_canonical_json(const nlohmann::json& value, std::string& out);

/// Canonical text of one number (the number rule above).
std::string canonical_number(const nlohmann::json& number);

}  // namespace rotorsweep::sched
