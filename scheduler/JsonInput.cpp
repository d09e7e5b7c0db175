/// \file JsonInput.cpp
#include "scheduler/JsonInput.hpp"

#include <algorithm>
#include <iterator>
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

/// Empties `root` bottom-up, one leaf at a time, without allocating: nlohmann's destructor
/// flattens a container onto a heap stack as large as the container, so destroying the half
/// built document of a parse that ran out of memory would throw bad_alloc from a noexcept
/// destructor (std::terminate; issue 9 defect 10). A leaf (a scalar, an empty container) is
/// destroyed without allocation. `path` must have room for the document's depth + 1.
void release_without_allocating(nlohmann::json& root, std::vector<nlohmann::json*>& path) {
  path.clear();
  path.push_back(&root);
  while (!path.empty()) {
    nlohmann::json& c = *path.back();
    if (c.is_array() && !c.empty()) {
      auto& a = c.get_ref<nlohmann::json::array_t&>();
      if (a.back().is_structured() && !a.back().empty()) {
        path.push_back(&a.back());
      } else {
        a.pop_back();
      }
    } else if (c.is_object() && !c.empty()) {
      auto& o = c.get_ref<nlohmann::json::object_t&>();
      const auto last = std::prev(o.end());
      if (last->second.is_structured() && !last->second.empty()) {
        path.push_back(&last->second);
      } else {
        o.erase(last);
      }
    } else {
      path.pop_back();
    }
  }
}

/// The document as nlohmann's DOM parser builds it (nlohmann::json::sax_parse events), with
/// the checks of every input: the nesting depth, duplicate member names, and the JSON pointer
/// of the value being read for messages.
class CheckedDomBuilder {
 public:
  using json = nlohmann::json;

  CheckedDomBuilder(const std::string& source, int max_depth)
      : source_(source), max_depth_(max_depth) {
    const std::size_t depth = static_cast<std::size_t>(std::max(max_depth, 0)) + 2;
    open_.reserve(depth);
    frames_.reserve(depth);
    scratch_.reserve(depth);
  }
  ~CheckedDomBuilder() { release_without_allocating(root_, scratch_); }
  CheckedDomBuilder(const CheckedDomBuilder&) = delete;
  CheckedDomBuilder& operator=(const CheckedDomBuilder&) = delete;

  bool null() { return add(nullptr); }
  bool boolean(bool v) { return add(v); }
  bool number_integer(json::number_integer_t v) { return add(v); }
  bool number_unsigned(json::number_unsigned_t v) { return add(v); }
  bool number_float(json::number_float_t v, const json::string_t&) { return add(v); }
  bool string(json::string_t& v) { return add(std::move(v)); }
  bool binary(json::binary_t& v) { return add(json::binary(std::move(v))); }
  bool start_object(std::size_t) { return open(json::value_t::object); }
  bool start_array(std::size_t) { return open(json::value_t::array); }
  bool key(json::string_t& k) {
    Frame& f = frames_.back();
    f.key = k;
    if (!f.keys.insert(f.key).second) {
      throw JsonInputError(
          pointer_of(frames_, frames_.size()),
          source_ + ": duplicate member \"" + f.key + "\" (JSON objects must not repeat a name)");
    }
    member_ = &open_.back()->get_ref<json::object_t&>()[f.key];
    return true;
  }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  template <class Exception>
  bool parse_error(std::size_t, const std::string&, const Exception& e) {
    throw e;
  }

  /// Where the error happened: the member or element being read.
  std::string pointer() const { return pointer_of(frames_, frames_.size()); }
  /// The document, once sax_parse returned true.
  json take() { return std::move(root_); }

 private:
  /// Stores a value where the parser is (the root, the next element, the current member).
  template <class Value>
  json* add(Value&& v) {
    json* at = nullptr;
    if (open_.empty()) {
      root_ = json(std::forward<Value>(v));
      at = &root_;
    } else if (open_.back()->is_array()) {
      auto& a = open_.back()->get_ref<json::array_t&>();
      a.emplace_back(std::forward<Value>(v));
      at = &a.back();
      ++frames_.back().index;
    } else {
      *member_ = json(std::forward<Value>(v));
      at = member_;
    }
    return at;
  }
  bool open(json::value_t type) {
    if (static_cast<int>(frames_.size()) >= max_depth_) {
      throw JsonInputError(
          pointer_of(frames_, frames_.size()),
          source_ + ": JSON nested deeper than " + std::to_string(max_depth_) + " levels");
    }
    // The element's index moves on when it is complete (close), so that messages from
    // inside it name it: undo add()'s step.
    json* at = add(json(type));
    if (frames_.size() > 0 && frames_.back().array) --frames_.back().index;
    open_.push_back(at);
    frames_.push_back({type == json::value_t::array, 0, {}, {}});
    return true;
  }
  bool close() {
    open_.pop_back();
    frames_.pop_back();
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    return true;
  }

  const std::string& source_;
  int max_depth_;
  json root_;
  std::vector<json*> open_;  ///< the open containers, outermost first
  std::vector<Frame> frames_;
  json* member_ = nullptr;      ///< the object member whose value comes next
  std::vector<json*> scratch_;  ///< release_without_allocating's path, reserved up front
};

}  // namespace

nlohmann::json parse_json_input(const std::string& text, const std::string& source, int max_depth) {
  if (text.size() > kMaxJsonBytes) {
    throw JsonInputError("", source + ": " + std::to_string(text.size()) +
                                 " bytes, more than the limit of " + std::to_string(kMaxJsonBytes) +
                                 " for a JSON document");
  }
  CheckedDomBuilder builder(source, max_depth);
  try {
    nlohmann::json::sax_parse(text, &builder);
    return builder.take();
  } catch (const nlohmann::json::parse_error& e) {
    std::string what = e.what();
    // "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error ..."
    if (const auto colon = what.find(": "); colon != std::string::npos) what.erase(0, colon + 2);
    throw JsonInputError(builder.pointer(), source + ":" + line_column(text, e.byte) +
                                                ": malformed JSON (" + what + ")");
  } catch (const nlohmann::json::exception& e) {  // e.g. out_of_range.406: number overflow
    std::string what = e.what();
    if (const auto bracket = what.find("] "); bracket != std::string::npos)
      what.erase(0, bracket + 2);
    throw JsonInputError(builder.pointer(), source + ": " + what);
  }
}

}  // namespace rotorsweep::sched
