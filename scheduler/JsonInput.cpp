/// \file JsonInput.cpp
#include "scheduler/JsonInput.hpp"

#include <set>
#include <vector>

#include "scheduler/JsonPointerToken.hpp"

namespace rotorsweep::sched {
namespace {

/// Where the parser is: one frame per open array or object.
struct Frame {
  bool array = false;
  long index = 0;              ///< array: the element being read
  std::string key;             ///< object: the member being read
  std::set<std::string> keys;  ///< object: member names seen
};

std::string pointer_of(const std::vector<Frame>& frames, std::size_t depth) {
  std::string p;
  for (std::size_t i = 0; i < depth && i < frames.size(); ++i) {
    p += "/";
    p += frames[i].array ? std::to_string(frames[i].index) : escape_pointer_token(frames[i].key);
    if (p.size() > 200) return p + "/...";  // deep pointers are cut, the depth is in the message
  }
  return p;
}

std::string line_column(const std::string& text, std::size_t byte) {
  const std::size_t at = std::min<std::size_t>(byte > 0 ? byte - 1 : 0, text.size());
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return std::to_string(line) + ":" + std::to_string(col);
}

}  // namespace

nlohmann::json parse_json_input(const std::string& text, const std::string& source, int max_depth) {
  if (text.size() > kMaxJsonBytes) {
    throw JsonInputError("", source + ": " + std::to_string(text.size()) +
                                 " bytes, more than the limit of " + std::to_string(kMaxJsonBytes) +
                                 " for a JSON document");
  }
  using Event = nlohmann::json::parse_event_t;
  std::vector<Frame> frames;
  // An element or member has been read: the enclosing array moves to its next index.
  const auto finished_value = [&] {
    if (!frames.empty() && frames.back().array) ++frames.back().index;
  };
  const auto callback = [&](int /*depth*/, Event event, nlohmann::json& parsed) {
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        if (static_cast<int>(frames.size()) >= max_depth) {
          throw JsonInputError(
              pointer_of(frames, frames.size()),
              source + ": JSON nested deeper than " + std::to_string(max_depth) + " levels");
        }
        frames.push_back({event == Event::array_start, 0, {}, {}});
        break;
      case Event::key: {
        Frame& f = frames.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second) {
          throw JsonInputError(pointer_of(frames, frames.size()),
                               source + ": duplicate member \"" + f.key +
                                   "\" (JSON objects must not repeat a name)");
        }
        break;
      }
      case Event::object_end:
      case Event::array_end:
        frames.pop_back();
        finished_value();
        break;
      case Event::value:
        finished_value();
        break;
    }
    return true;
  };
  try {
    return nlohmann::json::parse(text, callback);
  } catch (const nlohmann::json::parse_error& e) {
    std::string what = e.what();
    // "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error ..."
    if (const auto colon = what.find(": "); colon != std::string::npos) what.erase(0, colon + 2);
    throw JsonInputError(
        pointer_of(frames, frames.size()),
        source + ":" + line_column(text, e.byte) + ": malformed JSON (" + what + ")");
  } catch (const nlohmann::json::exception& e) {  // e.g. out_of_range.406: number overflow
    std::string what = e.what();
    if (const auto bracket = what.find("] "); bracket != std::string::npos)
      what.erase(0, bracket + 2);
    throw JsonInputError(pointer_of(frames, frames.size()), source + ": " + what);
  }
}

}  // namespace rotorsweep::sched
