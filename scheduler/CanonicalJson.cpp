/// \file CanonicalJson.cpp
/// Canonical JSON text (see CanonicalJson.hpp for the rules).

#include "scheduler/CanonicalJson.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace rotorsweep::sched {
namespace {

void append_double(double v, std::string& out) {
  if (!std::isfinite(v)) throw std::invalid_argument("canonical JSON: NaN or infinite number");
  char buf[64];
  // Integral values in range of the 64-bit integers print exactly, like integers do.
  if (v == std::trunc(v)) {
    if (v >= -9223372036854775808.0 && v < 9223372036854775808.0) {
      const auto r = std::to_chars(buf, buf + sizeof buf, static_cast<std::int64_t>(v));
      out.append(buf, r.ptr);
      return;
    }
    if (v >= 0 && v < 18446744073709551616.0) {
      const auto r = std::to_chars(buf, buf + sizeof buf, static_cast<std::uint64_t>(v));
      out.append(buf, r.ptr);
      return;
    }
  }
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  out.append(buf, r.ptr);
}

/// A JSON string literal as nlohmann::json::dump() writes it. Plain printable ASCII (the
/// common case: member names, enum values) is copied between quotes; anything else (escapes,
/// UTF-8, which dump() validates) goes through dump() itself, so the text is identical.
void append_string(const std::string& text, std::string& out) {
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte >= 0x80 || c == '"' || c == '\\') {
      out += nlohmann::json(text).dump();
      return;
    }
  }
  out.push_back('"');
  out += text;
  out.push_back('"');
}

}  // namespace

std::string canonical_number(const nlohmann::json& number) {
  std::string out;
  append_canonical_json(number, out);
  return out;
}

void append_canonical_json(const nlohmann::json& value, std::string& out) {
  using value_t = nlohmann::json::value_t;
  switch (value.type()) {
    case value_t::object: {
      out.push_back('{');
      bool first = true;
      // std::map: members sorted by bytes.
      for (const auto& [name, member] : value.get_ref<const nlohmann::json::object_t&>()) {
        if (!first) out.push_back(',');
        first = false;
        append_string(name, out);
        out.push_back(':');
        append_canonical_json(member, out);
      }
      out.push_back('}');
      return;
    }
    case value_t::array: {
      out.push_back('[');
      bool first = true;
      for (const auto& element : value) {
        if (!first) out.push_back(',');
        first = false;
        append_canonical_json(element, out);
      }
      out.push_back(']');
      return;
    }
    case value_t::number_integer: {
      char buf[32];
      const auto r = std::to_chars(buf, buf + sizeof buf, value.get<std::int64_t>());
      out.append(buf, r.ptr);
      return;
    }
    case value_t::number_unsigned: {
      char buf[32];
      const auto r = std::to_chars(buf, buf + sizeof buf, value.get<std::uint64_t>());
      out.append(buf, r.ptr);
      return;
    }
    case value_t::number_float:
      append_double(value.get<double>(), out);
      return;
    case value_t::discarded:
      throw std::invalid_argument("canonical JSON: discarded value");
    case value_t::string:
      append_string(value.get_ref<const std::string&>(), out);
      return;
    case value_t::boolean:
      out += value.get<bool>() ? "true" : "false";
      return;
    case value_t::null:
      out += "null";
      return;
    default:  // binary
      out += value.dump();
      return;
  }
}

std::string canonical_json(const nlohmann::json& value) {
  std::string out;
  out.reserve(2048);
  append_canonical_json(value, out);
  return out;
}

}  // namespace rotorsweep::sched
