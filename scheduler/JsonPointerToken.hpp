#pragma once
/// \file JsonPointerToken.hpp
/// Escaping of one reference token of a JSON pointer (RFC 6901).

#include <string>

namespace rotorsweep::sched {

/// `token` with '~' written as "~0" and '/' as "~1", ready to follow a '/' in a pointer.
inline std::string escape_pointer_token(const std::string& token) {
  std::string out;
  out.reserve(token.size());
  for (char c : token) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace rotorsweep::sched
