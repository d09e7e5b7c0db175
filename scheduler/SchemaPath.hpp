#pragma once
/// \file SchemaPath.hpp
/// What a JSON Schema (draft 7, local "$ref"s) says about the value an output selector picks:
/// whether a document valid against the schema can have anything there, and if so the
/// schema's description, type and unit of it. Used to check a study's selectors against the
/// result schema before anything runs, and to label exported columns.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scheduler/OutputSelector.hpp"

namespace rotorsweep::sched {

/// What the schema allows at the end of a selector.
struct SchemaField {
  /// False when no document valid against the schema has a value there.
  bool possible = false;
  /// Why not (when !possible): the selector prefix that cannot match and what the schema
  /// allows there, e.g. "/damping/modez: the schema has no member \"modez\" (members: ...)".
  std::string problem;
  /// True when the path runs through a part of the schema that allows anything (a value is
  /// possible but the schema says nothing about it).
  bool open = false;
  /// The schema's description of the value ("" if none).
  std::string description;
  /// JSON types the value may have ("number", "boolean", ...; empty: any).
  std::vector<std::string> types;
  /// Unit read from the description and the name ("deg", "1/rev", "1", ...; "" unknown).
  std::string unit;
};

/// Follows `selector` through `schema`. Member steps go through "properties",
/// "patternProperties" and "additionalProperties", index and filter steps through "items";
/// "allOf", "anyOf" and "oneOf" branches are all tried; "$ref" must be local ("#/...").
SchemaField schema_field(const nlohmann::json& schema, const OutputSelector& selector);

/// The unit a description and a field name state: "deg" (degrees, a name ending in _deg),
/// "rad", "1/rev", "s", "1" (dimensionless, count); "" when neither says.
std::string unit_of(const std::string& name, const std::string& description);

}  // namespace rotorsweep::sched
