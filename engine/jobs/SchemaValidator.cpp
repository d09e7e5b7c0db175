/// \file SchemaValidator.cpp
/// valijson does the validation; this file turns its error list (a context like `<root>`,
/// `[rotor]`, `[blade]` and an English description) into JSON pointers and plain-word
/// messages. Messages quote the schema itself (bounds, enums, types) so they always agree with
/// it: for each error the subschemas that apply at the offending pointer are found by walking
/// the schema JSON (properties, additionalProperties, items, $ref, allOf/anyOf/oneOf,
/// then/else).

// GCC 12 reports a false -Wrestrict inside std::string::replace as inlined into valijson's
// json_pointer.hpp (GCC bug 105651); it is not in this code, so it is silenced for this file.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include "engine/jobs/SchemaValidator.hpp"

#include <algorithm>
#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include "engine/core/SpecError.hpp"
#include "rotorsweep/EmbeddedSchemas.hpp"

namespace rotorsweep::jobs {

using nlohmann::json;

std::string_view schema_text(SchemaKind kind) {
  switch (kind) {
    case SchemaKind::kJob:
      return generated::k_job_schema;
    case SchemaKind::kResult:
      return generated::k_result_schema;
  }
  throw std::logic_error("schema_text: unknown SchemaKind");
}

namespace {

/// Name of a schema kind for diagnostics of the schema itself.
const char* kind_name(SchemaKind kind) {
  return kind == SchemaKind::kJob ? "job.schema.json" : "result.schema.json";
}

/// Escapes one reference token of a JSON pointer (RFC 6901: '~' -> "~0", '/' -> "~1").
std::string escape_token(std::string_view token) {
  std::string out;
  out.reserve(token.size());
  for (const char c : token) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

/// Property names and array indices of a valijson context, without the `<root>` marker:
/// valijson writes each step as "[name]" or "[index]".
std::vector<std::string> context_tokens(const std::vector<std::string>& context) {
  std::vector<std::string> tokens;
  for (const std::string& step : context) {
    if (step == "<root>") {
      continue;
    }
    if (step.size() >= 2 && step.front() == '[' && step.back() == ']') {
      tokens.push_back(step.substr(1, step.size() - 2));
    } else {
      tokens.push_back(step);
    }
  }
  return tokens;
}

/// JSON pointer of a token list.
std::string to_pointer(const std::vector<std::string>& tokens) {
  std::string pointer;
  for (const std::string& t : tokens) {
    pointer += '/';
    pointer += escape_token(t);
  }
  return pointer;
}

/// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) {
    row[j] = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + cost});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// The closest of `names` to `word`, if it is close enough to be a plausible typo.
std::optional<std::string> closest(const std::string& word, const std::vector<std::string>& names) {
  std::optional<std::string> best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 4) + 1;
  for (const std::string& name : names) {
    const std::size_t d = edit_distance(word, name);
    if (d < best_distance) {
      best_distance = d;
      best = name;
    }
  }
  return best;
}

/// A JSON value in a message, shortened if long.
std::string show(const json& value) {
  std::string text = value.dump();
  constexpr std::size_t kMax = 60;
  if (text.size() > kMax) {
    text = text.substr(0, kMax - 3) + "...";
  }
  return text;
}

/// "a number", "an integer", ... for a JSON Schema type name.
std::string type_words(const std::string& type) {
  if (type == "integer" || type == "object" || type == "array") {
    return "an " + type;
  }
  if (type == "boolean") {
    return "a boolean (true or false)";
  }
  if (type == "null") {
    return "null";
  }
  return "a " + type;
}

/// "string \"abc\"", "number 2.5", "object", ... for a document value.
std::string value_words(const json& value) {
  const std::string type = value.type_name();
  if (value.is_object() || value.is_array()) {
    return type;
  }
  return type + " " + show(value);
}

/// Joins the items of a JSON array (strings unquoted) with ", ".
std::string join_values(const json& values) {
  std::string out;
  for (const json& v : values) {
    if (!out.empty()) {
      out += ", ";
    }
    out += v.is_string() ? v.get<std::string>() : v.dump();
  }
  return out;
}

/// Joins strings with ", ".
std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) {
    out += (out.empty() ? "" : ", ") + s;
  }
  return out;
}

bool starts_with(std::string_view text, std::string_view prefix) {
  return text.substr(0, prefix.size()) == prefix;
}

/// Bookkeeping errors that valijson adds above a more specific error (e.g. "property rotor
/// failed" above the actual failure inside rotor).
bool is_wrapper(const std::string& description) {
  static constexpr std::string_view kWrappers[] = {
      "Failed to validate against schema associated with property name",
      "Failed to validate item #",
      "Failed to validate against a conditional schema",
      "Failed to validate against any schemas allowed by anyOf",
      "Failed to validate against any child schemas allowed by oneOf",
      "Failed to validate against additional properties schema",
      "Failed to validate against dependent schema",
      "Failed to validate against schema associated with pattern",
      "Failed to validate against child schema #",
  };
  return std::any_of(std::begin(kWrappers), std::end(kWrappers),
                     [&](std::string_view w) { return starts_with(description, w); });
}

/// The text between the first quote after `marker` and the last quote of `description`
/// (valijson quotes property names as '...').
std::string quoted_name(const std::string& description, const std::string& marker) {
  const std::size_t at = description.find(marker);
  if (at == std::string::npos) {
    return {};
  }
  const std::size_t begin = at + marker.size();
  const std::size_t end = description.rfind('\'');
  if (end == std::string::npos || end < begin) {
    return {};
  }
  return description.substr(begin, end - begin);
}

/// A subschema that applies at some instance location.
struct Candidate {
  const json* node = nullptr;
  /// The then/else branch through which the node was reached (nullptr if unconditional).
  const json* branch = nullptr;
};

}  // namespace

struct SchemaValidator::Impl {
  SchemaKind kind;
  json schema_json;         ///< the schema as JSON (for messages: bounds, enums, names)
  valijson::Schema schema;  ///< the parsed schema (for validation)

  /// An object schema of the property tree, taken apart: `shell` holds its keywords but
  /// `properties` and `additionalProperties` (type, required, if/then/else, ...), `closed`
  /// and `names` stand for `additionalProperties: false` (checked here: valijson's
  /// properties keyword costs about 700 instructions per property even where each subschema
  /// is `true`), `leaves` has the subschemas of the plain properties (those that are not such
  /// objects themselves), `children` the object properties. In draft 7 every keyword is a
  /// conjunct, so a value is valid if and only if it passes the shell, has no member outside
  /// `names` when closed, its plain members pass the leaves and each object member is valid
  /// by its child. $refs are inlined (the schema is not recursive; past a depth of 32 the
  /// tree is not built). Objects with patternProperties or a schema as additionalProperties
  /// are leaves whole.
  struct Node {
    valijson::Schema shell;
    valijson::Schema leaves;
    bool closed = false;
    std::set<std::string, std::less<>> names;
    std::map<std::string, std::unique_ptr<Node>, std::less<>> children;
  };
  /// Built on the first validation with a memo (std::call_once: immutable afterwards, like
  /// a function-local static), so that a process that validates one document never pays for
  /// it. Null if the root is not an object schema with properties.
  mutable std::unique_ptr<Node> tree;
  mutable std::once_flag tree_once;
  const Node* decomposed() const {
    std::call_once(tree_once, [this] {
      try {
        if (is_tree_node(schema_json)) {
          json root = schema_json;
          root.erase("definitions");
          tree = build(root, 0);
        }
      } catch (const std::exception&) {
        tree.reset();  // cannot be taken apart: every document takes the full validation
      }
    });
    return tree.get();
  }
  static bool valid_by(const Node& node, const json& value, SchemaMemberMemo& memo);

  static void parse_into(const json& doc, valijson::Schema& out) {
    valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
    valijson::adapters::NlohmannJsonAdapter adapter(doc);
    parser.populateSchema(adapter, out);
  }

  /// `node` with its local $ref followed (draft 7: keywords beside $ref are ignored).
  const json& resolve(const json& node, int depth) const {
    if (depth > 32) throw std::logic_error("schema $refs nest too deep to take apart");
    if (node.is_object()) {
      if (const auto ref = node.find("$ref"); ref != node.end() && ref->is_string()) {
        const std::string target = ref->get<std::string>();
        if (!starts_with(target, "#")) throw std::logic_error("non-local $ref " + target);
        return resolve(schema_json.at(json::json_pointer(target.substr(1))), depth + 1);
      }
    }
    return node;
  }
  /// `node` with every local $ref replaced by its target (so that it parses alone).
  json inlined(const json& node, int depth) const {
    const json& n = resolve(node, depth);
    if (n.is_object()) {
      json out = json::object();
      for (const auto& [key, value] : n.items()) out[key] = inlined(value, depth + 1);
      return out;
    }
    if (n.is_array()) {
      json out = json::array();
      for (const auto& value : n) out.push_back(inlined(value, depth + 1));
      return out;
    }
    return n;
  }
  static bool is_tree_node(const json& n) {
    if (!n.is_object() || n.contains("patternProperties")) return false;
    const auto props = n.find("properties");
    const auto extra = n.find("additionalProperties");
    return props != n.end() && props->is_object() && (extra == n.end() || extra->is_boolean());
  }
  std::unique_ptr<Node> build(const json& n, int depth) const {
    auto out = std::make_unique<Node>();
    json shell_json = json::object();
    for (const auto& [key, value] : n.items()) {
      if (key != "properties" && key != "additionalProperties") shell_json[key] = value;
    }
    out->closed = n.value("additionalProperties", true) == false;
    json leaves_json = {{"properties", json::object()}};
    for (const auto& [name, sub] : n.at("properties").items()) {
      out->names.insert(name);
      const json& target = resolve(sub, depth);
      if (depth < 8 && is_tree_node(target)) {
        out->children[name] = build(target, depth + 1);
      } else {
        leaves_json["properties"][name] = inlined(sub, depth);
      }
    }
    parse_into(inlined(shell_json, depth), out->shell);
    parse_into(leaves_json, out->leaves);
    return out;
  }

  explicit Impl(SchemaKind k) : kind(k) {
    try {
      schema_json = json::parse(schema_text(k));
      parse_into(schema_json, schema);
    } catch (const std::exception& e) {
      throw std::logic_error(std::string("embedded ") + kind_name(k) + " is invalid: " + e.what());
    }
  }

  /// Adds `node` (following $ref) and the subschemas that apply together with it.
  void collect(const json& node, const json* branch, std::vector<Candidate>& out, int depth) const {
    if (depth > 32 || !node.is_object()) {
      return;
    }
    if (const auto ref = node.find("$ref"); ref != node.end() && ref->is_string()) {
      const std::string target = ref->get<std::string>();
      if (starts_with(target, "#")) {
        try {
          collect(schema_json.at(json::json_pointer(target.substr(1))), branch, out, depth + 1);
        } catch (const json::exception&) {
          // Unresolvable reference: valijson would have rejected the schema already.
        }
      }
      return;  // draft-07: keywords beside $ref are ignored
    }
    out.push_back({&node, branch});
    for (const char* key : {"allOf", "anyOf", "oneOf"}) {
      if (const auto it = node.find(key); it != node.end() && it->is_array()) {
        for (const json& sub : *it) {
          collect(sub, branch, out, depth + 1);
        }
      }
    }
    for (const char* key : {"then", "else"}) {
      if (const auto it = node.find(key); it != node.end()) {
        collect(*it, &*it, out, depth + 1);
      }
    }
  }

  /// The subschemas that apply at the instance location `tokens`.
  std::vector<Candidate> candidates_at(const std::vector<std::string>& tokens) const {
    std::vector<Candidate> current;
    collect(schema_json, nullptr, current, 0);
    for (const std::string& token : tokens) {
      std::vector<Candidate> next;
      for (const Candidate& c : current) {
        const json& node = *c.node;
        bool matched = false;
        if (const auto props = node.find("properties"); props != node.end()) {
          if (const auto p = props->find(token); p != props->end()) {
            collect(*p, nullptr, next, 0);
            matched = true;
          }
        }
        if (const auto extra = node.find("additionalProperties");
            !matched && extra != node.end() && extra->is_object()) {
          collect(*extra, nullptr, next, 0);
        }
        if (const auto items = node.find("items"); items != node.end()) {
          const bool is_index =
              !token.empty() && std::all_of(token.begin(), token.end(),
                                            [](char ch) { return ch >= '0' && ch <= '9'; });
          if (items->is_object()) {
            collect(*items, nullptr, next, 0);
          } else if (items->is_array() && is_index) {
            const std::size_t index = std::stoul(token);
            if (index < items->size()) {
              collect((*items)[index], nullptr, next, 0);
            }
          }
        }
      }
      current = std::move(next);
    }
    return current;
  }

  /// The first applicable subschema that has `keyword`.
  static const json* keyword(const std::vector<Candidate>& candidates, const char* key) {
    for (const Candidate& c : candidates) {
      if (const auto it = c.node->find(key); it != c.node->end()) {
        return &*it;
      }
    }
    return nullptr;
  }

  /// Names of the properties declared at a location, in schema order, without duplicates.
  static std::vector<std::string> declared_properties(const std::vector<Candidate>& candidates) {
    std::vector<std::string> names;
    for (const Candidate& c : candidates) {
      if (const auto props = c.node->find("properties");
          props != c.node->end() && props->is_object()) {
        for (const auto& [name, sub] : props->items()) {
          if (std::find(names.begin(), names.end(), name) == names.end()) {
            names.push_back(name);
          }
        }
      }
    }
    return names;
  }

  /// The allowed interval of a number, e.g. "(0, 30]", or "" if it is not bounded on both
  /// sides.
  static std::string range_words(const std::vector<Candidate>& candidates) {
    const json* lo = keyword(candidates, "minimum");
    const json* lo_open = keyword(candidates, "exclusiveMinimum");
    const json* hi = keyword(candidates, "maximum");
    const json* hi_open = keyword(candidates, "exclusiveMaximum");
    const json* lower = lo_open && lo_open->is_number() ? lo_open : lo;
    const json* upper = hi_open && hi_open->is_number() ? hi_open : hi;
    if (!lower || !upper) {
      return {};
    }
    return std::string(lower == lo_open ? "(" : "[") + lower->dump() + ", " + upper->dump() +
           (upper == hi_open ? ")" : "]");
  }

  /// One valijson error as a violation; `wrapper` tells whether it is mere bookkeeping.
  std::vector<SchemaViolation> explain(const json& doc, const std::vector<std::string>& context,
                                       const std::string& description, bool& wrapper) const {
    const std::vector<std::string> tokens = context_tokens(context);
    const std::string here = to_pointer(tokens);
    wrapper = is_wrapper(description);
    if (wrapper) {
      return {{here, description}};
    }
    const std::vector<Candidate> candidates = candidates_at(tokens);
    const json* value = nullptr;
    try {
      value = &doc.at(json::json_pointer(here));
    } catch (const json::exception&) {
      value = nullptr;
    }
    const std::string got = value ? ", got " + show(*value) : std::string();

    // Missing required property: the pointer is that of the missing field.
    if (starts_with(description, "Missing required property '")) {
      const std::string name = quoted_name(description, "Missing required property '");
      std::string message = "required property '" + name + "' is missing";
      const json* because = nullptr;
      bool unconditional = false;
      for (const Candidate& c : candidates) {
        const auto req = c.node->find("required");
        if (req == c.node->end() || !req->is_array() ||
            std::find(req->begin(), req->end(), json(name)) == req->end()) {
          continue;
        }
        if (c.branch == nullptr) {
          unconditional = true;
        } else if (!because) {
          because = c.branch;
        }
      }
      if (!unconditional && because) {
        if (const auto d = because->find("description"); d != because->end() && d->is_string()) {
          message += " (" + d->get<std::string>() + ")";
        }
      }
      return {{here + "/" + escape_token(name), message}};
    }

    // Unknown property (additionalProperties: false). valijson names only the first one; all
    // unknown properties of the object are reported, each at its own pointer.
    if (starts_with(description, "Object contains a property that could not be validated")) {
      const std::vector<std::string> allowed = declared_properties(candidates);
      std::vector<std::string> unknown;
      if (value && value->is_object()) {
        for (const auto& [name, sub] : value->items()) {
          if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
            unknown.push_back(name);
          }
        }
      }
      if (unknown.empty()) {
        unknown.push_back(quoted_name(description, "constraints: '"));
      }
      std::vector<SchemaViolation> out;
      for (const std::string& name : unknown) {
        std::string message = "unknown property '" + name + "'";
        if (const auto guess = closest(name, allowed)) {
          message += " (did you mean '" + *guess + "'?)";
        } else if (!allowed.empty()) {
          message += "; allowed here: " + join(allowed);
        } else {
          message += "; no properties are allowed here";
        }
        out.push_back({here + "/" + escape_token(name), message});
      }
      return out;
    }

    if (description == "Value type not permitted by 'type' constraint.") {
      std::string expected = "another type";
      if (const json* type = keyword(candidates, "type")) {
        if (type->is_string()) {
          expected = type_words(type->get<std::string>());
        } else if (type->is_array()) {
          expected.clear();
          for (std::size_t i = 0; i < type->size(); ++i) {
            expected += (i == 0 ? "" : (i + 1 == type->size() ? " or " : ", ")) +
                        type_words((*type)[i].get<std::string>());
          }
        }
      }
      return {{here, "expected " + expected + (value ? ", got " + value_words(*value) : "")}};
    }

    // Bounds. valijson prints them with std::to_string (1e-8 becomes 0.000000), so they are
    // quoted from the schema instead.
    struct Bound {
      const char* prefix;
      const char* keyword;
      const char* relation;
    };
    static constexpr Bound kBounds[] = {
        {"Expected number greater than or equal to ", "minimum", ">="},
        {"Expected number greater than ", "exclusiveMinimum", ">"},
        {"Expected number less than or equal to ", "maximum", "<="},
        {"Expected number less than ", "exclusiveMaximum", "<"},
    };
    for (const Bound& b : kBounds) {
      if (starts_with(description, b.prefix)) {
        const json* bound = keyword(candidates, b.keyword);
        const std::string limit = bound && bound->is_number()
                                      ? bound->dump()
                                      : description.substr(std::string_view(b.prefix).size());
        std::string message = std::string("must be ") + b.relation + " " + limit + got;
        if (const std::string range = range_words(candidates); !range.empty()) {
          message += " (allowed range " + range + ")";
        }
        return {{here, message}};
      }
    }

    if (description == "Failed to match against any enum values.") {
      const json* values = keyword(candidates, "enum");
      if (!values || !values->is_array()) {
        return {{here, "must be one of the allowed values" + got}};
      }
      std::string message = "must be one of " + join_values(*values) + got;
      if (value && value->is_string()) {
        std::vector<std::string> names;
        for (const json& v : *values) {
          if (v.is_string()) {
            names.push_back(v.get<std::string>());
          }
        }
        if (const auto guess = closest(value->get<std::string>(), names)) {
          message += " (did you mean " + *guess + "?)";
        }
      }
      return {{here, message}};
    }

    if (description == "Failed to match expected value set by 'const' constraint.") {
      const json* expected = keyword(candidates, "const");
      return {
          {here, "must be " + (expected ? expected->dump() : std::string("a fixed value")) + got}};
    }

    if (starts_with(description, "Elements at indexes #")) {
      // "Elements at indexes #i and #j violate uniqueness constraint."
      std::size_t first = 0;
      std::size_t second = 0;
      const std::size_t a = description.find('#');
      const std::size_t b = description.find('#', a + 1);
      if (a != std::string::npos && b != std::string::npos) {
        first = std::stoul(description.substr(a + 1));
        second = std::stoul(description.substr(b + 1));
        std::string message = "duplicate of item " + std::to_string(first);
        if (value && value->is_array() && second < value->size()) {
          message += " (" + show((*value)[second]) + ")";
        }
        return {{here + "/" + std::to_string(second), message + "; items must be unique"}};
      }
      return {{here, "items must be unique"}};
    }

    if (starts_with(description, "Array should contain no fewer than ")) {
      const json* n = keyword(candidates, "minItems");
      return {{here, "must have at least " + (n ? n->dump() : std::string("more")) + " item(s)" +
                         (value && value->is_array() ? ", got " + std::to_string(value->size())
                                                     : std::string())}};
    }
    if (starts_with(description, "Array should contain no more than ")) {
      const json* n = keyword(candidates, "maxItems");
      return {{here, "must have at most " + (n ? n->dump() : std::string("fewer")) + " item(s)" +
                         (value && value->is_array() ? ", got " + std::to_string(value->size())
                                                     : std::string())}};
    }
    if (starts_with(description, "String should be no fewer than ")) {
      const json* n = keyword(candidates, "minLength");
      if (n && n->is_number_integer() && n->get<long>() == 1) {
        return {{here, "must not be empty"}};
      }
      return {{here, "must have at least " + (n ? n->dump() : std::string("more")) +
                         " character(s)" + got}};
    }
    if (starts_with(description, "String should be no more than ")) {
      const json* n = keyword(candidates, "maxLength");
      return {{here, "must have at most " + (n ? n->dump() : std::string("fewer")) +
                         " character(s)" + got}};
    }

    // "not": {"required": [...]} expresses "not all of these together"; its description (if
    // any) says why in words.
    if (starts_with(description, "Target should not validate against schema specified in 'not'")) {
      for (const Candidate& c : candidates) {
        const auto nots = c.node->find("not");
        if (nots == c.node->end() || !nots->is_object()) {
          continue;
        }
        const auto req = nots->find("required");
        if (req == nots->end() || !req->is_array() || !value || !value->is_object()) {
          continue;
        }
        const bool all_present = std::all_of(req->begin(), req->end(), [&](const json& name) {
          return name.is_string() && value->contains(name.get<std::string>());
        });
        if (!all_present) {
          continue;
        }
        std::string pointer = here;
        if (req->size() == 1) {
          pointer += "/" + escape_token((*req)[0].get<std::string>());
        }
        if (const auto d = nots->find("description"); d != nots->end() && d->is_string()) {
          return {{pointer, d->get<std::string>()}};
        }
        if (req->size() == 1) {
          return {{pointer, "property '" + (*req)[0].get<std::string>() + "' is not allowed here"}};
        }
        return {{pointer, "must not give all of " + join_values(*req) + " together"}};
      }
      return {{here, "matches a combination the schema forbids"}};
    }

    // Anything else: valijson's own words.
    std::string message = description;
    if (!message.empty() && message.back() == '.') {
      message.pop_back();
    }
    return {{here, message}};
  }
};

SchemaValidator::SchemaValidator(SchemaKind kind) : impl_(std::make_unique<const Impl>(kind)) {}
SchemaValidator::~SchemaValidator() = default;
SchemaValidator::SchemaValidator(SchemaValidator&&) noexcept = default;
SchemaValidator& SchemaValidator::operator=(SchemaValidator&&) noexcept = default;

SchemaKind SchemaValidator::kind() const { return impl_->kind; }

std::vector<SchemaViolation> SchemaValidator::violations(const json& doc) const {
  // A fresh Validator per call: its regex cache is mutable, the schema is not.
  valijson::Validator validator(valijson::Validator::kStrongTypes);
  valijson::ValidationResults results;
  const valijson::adapters::NlohmannJsonAdapter target(doc);
  if (validator.validate(impl_->schema, target, &results)) {
    return {};
  }

  std::vector<SchemaViolation> specific;
  std::vector<SchemaViolation> wrappers;
  for (const valijson::ValidationResults::Error& error : results) {
    bool wrapper = false;
    std::vector<SchemaViolation> explained =
        impl_->explain(doc, error.context, error.description, wrapper);
    auto& sink = wrapper ? wrappers : specific;
    sink.insert(sink.end(), explained.begin(), explained.end());
  }
  std::vector<SchemaViolation> out = specific.empty() ? std::move(wrappers) : std::move(specific);

  // Deepest first; among equally deep ones, valijson's (schema) order.
  const auto depth = [](const SchemaViolation& v) {
    return std::count(v.pointer.begin(), v.pointer.end(), '/');
  };
  std::stable_sort(out.begin(), out.end(), [&](const SchemaViolation& a, const SchemaViolation& b) {
    return depth(a) > depth(b);
  });
  std::set<std::pair<std::string, std::string>> seen;
  std::vector<SchemaViolation> unique;
  for (SchemaViolation& v : out) {
    if (seen.insert({v.pointer, v.message}).second) {
      unique.push_back(std::move(v));
    }
  }
  return unique;
}

void SchemaValidator::validate(const json& doc) const {
  const std::vector<SchemaViolation> found = violations(doc);
  if (found.empty()) {
    return;
  }
  constexpr std::size_t kListed = 5;
  std::string message = found.front().message;
  for (std::size_t i = 1; i < found.size() && i < kListed; ++i) {
    message += "\n  also " + (found[i].pointer.empty() ? std::string("/") : found[i].pointer) +
               ": " + found[i].message;
  }
  if (found.size() > kListed) {
    message += "\n  (and " + std::to_string(found.size() - kListed) + " more)";
  }
  throw SpecError(found.front().pointer, message);
}

namespace {

bool passes(const valijson::Schema& schema, const json& value) {
  valijson::Validator validator(valijson::Validator::kStrongTypes);
  const valijson::adapters::NlohmannJsonAdapter target(value);
  return validator.validate(schema, target, nullptr);
}

}  // namespace

/// True if `value` is valid by `node` (false: invalid, or not an object, for the full
/// validation to explain). Plain members are checked all at once against the leaves, except
/// those the memo has seen valid; object members recursively.
bool SchemaValidator::Impl::valid_by(const Node& node, const json& value, SchemaMemberMemo& memo) {
  if (!value.is_object() || !passes(node.shell, value)) return false;
  json unseen = json::object();
  for (const auto& [name, member] : value.items()) {
    if (const auto child = node.children.find(name); child != node.children.end()) {
      if (!valid_by(*child->second, member, memo.child(name))) return false;
    } else if (node.closed && node.names.count(name) == 0) {
      return false;  // additionalProperties: false
    } else if (!memo.known_valid(name, member)) {
      unseen[name] = member;
    }
  }
  if (!unseen.empty() && !passes(node.leaves, unseen)) return false;
  for (auto& [name, member] : unseen.items()) memo.remember(name, std::move(member));
  return true;
}

void SchemaValidator::validate(const json& doc, SchemaMemberMemo& memo) const {
  const Impl::Node* tree = impl_->decomposed();
  if (tree && Impl::valid_by(*tree, doc, memo)) return;
  validate(doc);  // invalid: the full validation, for its messages
}

const SchemaValidator& schema_validator(SchemaKind kind) {
  // Immutable after thread-safe initialisation (see the header): parsed once per process.
  if (kind == SchemaKind::kJob) {
    static const SchemaValidator job_validator(SchemaKind::kJob);
    return job_validator;
  }
  static const SchemaValidator result_validator(SchemaKind::kResult);
  return result_validator;
}

void validate_against_schema(const json& doc, SchemaKind kind) {
  schema_validator(kind).validate(doc);
}

}  // namespace rotorsweep::jobs
