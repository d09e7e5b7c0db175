#pragma once
/// \file JsonInput.hpp
/// Parsing JSON that comes from outside (files, the store) with the limits every reader of
/// rotorsweep applies: a nesting depth (deeper documents would overflow the stack of the
/// recursive code that walks them), no duplicate member names (nlohmann would keep the last
/// one silently), a size limit, and errors that name the JSON pointer where they occur.

#include <cstddef>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace rotorsweep::sched {

/// Deepest nesting of arrays and objects accepted (a job is 5 deep, a study 8).
inline constexpr int kMaxJsonDepth = 64;

/// Largest JSON text accepted, bytes (64 MiB: a study of a million listed values).
inline constexpr std::size_t kMaxJsonBytes = std::size_t{64} << 20;

/// Input that is not acceptable JSON. what() is "<pointer>: <message>" (pointer "/" for the
/// whole document), the convention of every rotorsweep input error.
class JsonInputError : public std::runtime_error {
 public:
  JsonInputError(std::string pointer, const std::string& message)
      : std::runtime_error((pointer.empty() ? std::string("/") : pointer) + ": " + message),
        pointer_(std::move(pointer)),
        message_(message) {}
  /// Where: the member or element being read when the error was found ("" = the document).
  const std::string& pointer() const { return pointer_; }
  /// The message without the pointer.
  const std::string& message() const { return message_; }

 private:
  std::string pointer_;
  std::string message_;
};

/// Parses `text`. `source` names it in messages (a file name, "jobs.spec of job 3").
/// Throws JsonInputError for malformed JSON (with line and column), nesting deeper than
/// `max_depth`, a duplicate member name, or a text longer than kMaxJsonBytes.
nlohmann::json parse_json_input(const std::string& text, const std::string& source,
                                int max_depth = kMaxJsonDepth);

}  // namespace rotorsweep::sched
