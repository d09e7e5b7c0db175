/// \file SchemaPath.cpp
#include "scheduler/SchemaPath.hpp"

#include <algorithm>
#include <regex>
#include <set>

#include "scheduler/JsonPointerToken.hpp"

namespace rotorsweep::sched {
namespace {

using Json = nlohmann::json;
using Step = OutputSelector::Step;

/// The schema a local "$ref" names, or nullptr.
const Json* resolve_ref(const Json& root, const std::string& ref) {
  if (ref == "#") return &root;
  if (ref.rfind("#/", 0) != 0) return nullptr;
  try {
    return &root.at(Json::json_pointer(ref.substr(1)));
  } catch (const Json::exception&) {
    return nullptr;
  }
}

/// `node` with its "$ref" followed and its allOf/anyOf/oneOf branches added, each once.
void expand(const Json& root, const Json* node, std::vector<const Json*>& out, int depth = 0) {
  if (node == nullptr || depth > 32) return;
  if (std::find(out.begin(), out.end(), node) != out.end()) return;
  if (node->is_object()) {
    if (const auto ref = node->find("$ref"); ref != node->end() && ref->is_string()) {
      expand(root, resolve_ref(root, ref->get<std::string>()), out, depth + 1);
      return;  // draft 7: siblings of $ref are ignored
    }
  }
  out.push_back(node);
  if (!node->is_object()) return;
  for (const char* key : {"allOf", "anyOf", "oneOf"}) {
    if (const auto list = node->find(key); list != node->end() && list->is_array()) {
      for (const Json& branch : *list) expand(root, &branch, out, depth + 1);
    }
  }
}

/// True when the node says nothing (true, or an object without constraints on structure).
bool allows_anything(const Json& node) {
  if (node.is_boolean()) return node.get<bool>();
  return node.is_object() && !node.contains("type") && !node.contains("properties") &&
         !node.contains("patternProperties") && !node.contains("additionalProperties") &&
         !node.contains("items") && !node.contains("allOf") && !node.contains("anyOf") &&
         !node.contains("oneOf") && !node.contains("enum") && !node.contains("const");
}

bool type_allows(const Json& node, const std::string& type) {
  const auto t = node.find("type");
  if (t == node.end()) return true;
  if (t->is_string()) return t->get<std::string>() == type;
  if (t->is_array()) {
    for (const Json& x : *t) {
      if (x.is_string() && x.get<std::string>() == type) return true;
    }
  }
  return false;
}

/// What one step from a set of nodes gives.
struct Next {
  std::vector<const Json*> nodes;
  bool open = false;
  std::set<std::string> members;  ///< names the schema does list (for messages)
  bool wrong_type = false;
};

/// True for a node whose only structure is allOf/anyOf/oneOf: its branches (expanded beside
/// it) decide, the node itself adds nothing.
bool only_branches(const Json& node) {
  return node.is_object() && !node.contains("type") && !node.contains("properties") &&
         !node.contains("patternProperties") && !node.contains("additionalProperties") &&
         !node.contains("items") &&
         (node.contains("allOf") || node.contains("anyOf") || node.contains("oneOf"));
}

void member_step(const Json& node, const std::string& name, Next& next) {
  if (node.is_boolean()) {
    next.open = next.open || node.get<bool>();
    return;
  }
  if (!node.is_object() || only_branches(node)) return;
  if (!type_allows(node, "object")) {
    next.wrong_type = true;
    return;
  }
  bool matched = false;
  if (const auto props = node.find("properties"); props != node.end() && props->is_object()) {
    for (const auto& [key, value] : props->items()) next.members.insert(key);
    if (const auto it = props->find(name); it != props->end()) {
      next.nodes.push_back(&*it);
      matched = true;
    }
  }
  if (const auto pats = node.find("patternProperties"); pats != node.end() && pats->is_object()) {
    for (const auto& [pattern, value] : pats->items()) {
      try {
        if (std::regex_search(name, std::regex(pattern, std::regex::ECMAScript))) {
          next.nodes.push_back(&value);
          matched = true;
        }
      } catch (const std::regex_error&) {
        next.open = true;  // a pattern we cannot read: do not reject
      }
    }
  }
  if (matched) return;
  const auto extra = node.find("additionalProperties");
  if (extra == node.end() || (extra->is_boolean() && extra->get<bool>())) {
    next.open = true;
  } else if (extra->is_object()) {
    next.nodes.push_back(&*extra);
  }
}

void item_step(const Json& root, const Json& node, const Step& step, Next& next) {
  if (node.is_boolean()) {
    next.open = next.open || node.get<bool>();
    return;
  }
  if (!node.is_object() || only_branches(node)) return;
  if (!type_allows(node, "array")) {
    next.wrong_type = true;
    return;
  }
  std::vector<const Json*> items;
  const auto it = node.find("items");
  if (it == node.end()) {
    next.open = true;
    return;
  }
  if (it->is_array()) {
    if (step.kind == Step::Kind::index) {
      if (step.index < it->size()) {
        items.push_back(&(*it)[step.index]);
      } else if (const auto more = node.find("additionalItems"); more == node.end()) {
        next.open = true;
      } else if (more->is_object()) {
        items.push_back(&*more);
      }
    } else {
      for (const Json& x : *it) items.push_back(&x);
    }
  } else {
    items.push_back(&*it);
  }
  if (step.kind == Step::Kind::index) {
    next.nodes.insert(next.nodes.end(), items.begin(), items.end());
    return;
  }
  // A filter name=value: the element must be an object that may have member `name`.
  for (const Json* item : items) {
    std::vector<const Json*> expanded;
    expand(root, item, expanded);
    Next probe;
    for (const Json* e : expanded) member_step(*e, step.name, probe);
    if (probe.open || !probe.nodes.empty()) {
      next.nodes.push_back(item);
    } else {
      next.members.insert(probe.members.begin(), probe.members.end());
    }
  }
}

std::string step_text(const Step& step) {
  switch (step.kind) {
    case Step::Kind::index:
      return std::to_string(step.index);
    case Step::Kind::filter:
      return escape_pointer_token(step.name) + "=" +
             (step.value.is_string() ? step.value.get<std::string>() : step.value.dump());
    case Step::Kind::member:
      break;
  }
  return escape_pointer_token(step.name);
}

std::string joined(const std::set<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

bool contains_word(const std::string& text, const std::string& word) {
  return text.find(word) != std::string::npos;
}

}  // namespace

std::string unit_of(const std::string& name, const std::string& description) {
  const auto ends_with = [&](const std::string& suffix) {
    return name.size() >= suffix.size() &&
           name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends_with("_deg") || contains_word(description, "degrees")) return "deg";
  if (contains_word(description, "1/rev") || contains_word(description, "per rev") ||
      ends_with("_per_rev"))
    return "1/rev";
  if (ends_with("_s") || contains_word(description, "seconds")) return "s";
  if (contains_word(description, ", rad") || contains_word(description, "radians")) return "rad";
  if (contains_word(description, "dimensionless") || contains_word(description, "count)") ||
      contains_word(description, "(count"))
    return "1";
  return "";
}

SchemaField schema_field(const nlohmann::json& schema, const OutputSelector& selector) {
  SchemaField out;
  std::vector<const Json*> nodes;
  expand(schema, &schema, nodes);
  std::string prefix;
  std::string last_name;
  for (const Step& step : selector.steps()) {
    prefix.push_back('/');
    prefix += step_text(step);
    Next next;
    for (const Json* node : nodes) {
      if (allows_anything(*node)) {
        next.open = true;
        continue;
      }
      if (step.kind == Step::Kind::member) {
        member_step(*node, step.name, next);
      } else {
        item_step(schema, *node, step, next);
      }
    }
    if (next.open) {
      out.possible = true;
      out.open = true;
      return out;
    }
    if (next.nodes.empty()) {
      if (step.kind == Step::Kind::member) {
        out.problem =
            next.wrong_type && next.members.empty()
                ? prefix + ": the result cannot have a member \"" + step.name +
                      "\" here (the value before it is not an object)"
                : prefix + ": the result schema has no member \"" + step.name + "\"" +
                      (next.members.empty() ? "" : " (members: " + joined(next.members) + ")");
      } else if (next.wrong_type) {
        out.problem = prefix + ": the value before \"" + step_text(step) +
                      "\" is not an array in the result schema";
      } else {
        out.problem = prefix + ": the elements of the array have no member \"" + step.name + "\"" +
                      (next.members.empty() ? "" : " (members: " + joined(next.members) + ")");
      }
      return out;
    }
    nodes.clear();
    for (const Json* n : next.nodes) expand(schema, n, nodes);
    if (step.kind == Step::Kind::member) last_name = step.name;
  }
  out.possible = true;
  std::set<std::string> types;
  for (const Json* n : nodes) {
    if (!n->is_object()) continue;
    if (out.description.empty()) {
      if (const auto d = n->find("description"); d != n->end() && d->is_string()) {
        out.description = d->get<std::string>();
      }
    }
    if (const auto t = n->find("type"); t != n->end()) {
      if (t->is_string()) types.insert(t->get<std::string>());
      if (t->is_array()) {
        for (const Json& x : *t) {
          if (x.is_string()) types.insert(x.get<std::string>());
        }
      }
    }
  }
  out.types.assign(types.begin(), types.end());
  out.unit = unit_of(last_name, out.description);
  return out;
}

}  // namespace rotorsweep::sched
