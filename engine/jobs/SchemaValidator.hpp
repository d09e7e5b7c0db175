#pragma once
/// \file SchemaValidator.hpp
/// Validation of job and result documents against the JSON Schemas in schemas/ (embedded in
/// the library at build time), with errors named by JSON pointer and explained in plain words.

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "engine/jobs/SchemaMemberMemo.hpp"

namespace rotorsweep::jobs {

/// Which schema a document is checked against.
enum class SchemaKind {
  kJob,     ///< schemas/job.schema.json, "rotorsweep.job/1"
  kResult,  ///< schemas/result.schema.json, "rotorsweep.result/1"
};

/// One schema violation.
struct SchemaViolation {
  /// JSON pointer of the offending field (RFC 6901, "" for the document itself). For a
  /// missing required property or an unknown property it is the pointer of that property.
  std::string pointer;
  /// What was expected there, in plain words, e.g. "must be >= 0, got -1".
  std::string message;
};

/// The text of an embedded schema (as compiled into the library).
std::string_view schema_text(SchemaKind kind);

/// A parsed schema, ready to validate documents. Immutable after construction (but for the
/// decomposed schema of validate(doc, memo), built once under std::call_once), so one object
/// may be shared by any number of threads (each call builds its own valijson::Validator,
/// whose regex cache is the only mutable part of a validation).
class SchemaValidator {
 public:
  /// Parses the embedded schema of `kind`. Throws std::logic_error if the embedded schema
  /// itself is invalid (a build defect, never a user error).
  explicit SchemaValidator(SchemaKind kind);
  ~SchemaValidator();
  SchemaValidator(SchemaValidator&&) noexcept;
  SchemaValidator& operator=(SchemaValidator&&) noexcept;
  SchemaValidator(const SchemaValidator&) = delete;
  SchemaValidator& operator=(const SchemaValidator&) = delete;

  SchemaKind kind() const;

  /// Every violation of `doc`, most specific (deepest pointer) first; empty if `doc` is valid.
  /// Bookkeeping errors of composite keywords ("property x failed") are left out when a more
  /// specific error explains them.
  std::vector<SchemaViolation> violations(const nlohmann::json& doc) const;

  /// Throws rotorsweep::SpecError for the first (deepest) violation; its message also lists
  /// up to four further violations, one per line. Returns normally if `doc` is valid.
  void validate(const nlohmann::json& doc) const;

  /// validate(doc), faster for a stream of similar documents: an object is valid if and only
  /// if it passes the root's own keywords (required, additionalProperties, if/then/else: the
  /// schema with every property's subschema replaced by `true`) and each member passes its
  /// property's subschema, so a member equal to the one `memo` last saw valid is not
  /// validated again. Anything that fails takes validate(doc), so errors are the same.
  void validate(const nlohmann::json& doc, SchemaMemberMemo& memo) const;

 private:
  struct Impl;
  std::unique_ptr<const Impl> impl_;
};

/// Validates `doc` against the schema of `kind`; throws rotorsweep::SpecError(pointer,
/// message) for the deepest violation (see SchemaValidator::validate).
///
/// Uses one `static const SchemaValidator` per kind, built on first use (C++ guarantees that
/// the initialisation of a function-local static is thread-safe) and immutable afterwards, so
/// that the schema is parsed once per process. No mutable static state.
void validate_against_schema(const nlohmann::json& doc, SchemaKind kind);

/// The process's validator of `kind` (the one validate_against_schema uses).
const SchemaValidator& schema_validator(SchemaKind kind);

}  // namespace rotorsweep::jobs
