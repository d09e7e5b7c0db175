#pragma once
/// \file Statement.hpp
/// A prepared SQLite statement (RAII) with typed binds and columns.

#include <sqlite3.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace rotorsweep::sched {

/// Owns one sqlite3_stmt. Binds are 1-based, columns 0-based (as in SQLite). Errors throw
/// std::runtime_error with SQLite's message.
class Statement {
 public:
  Statement(sqlite3* db, std::string_view sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement(Statement&& other) noexcept;
  Statement& operator=(Statement&& other) noexcept;

  Statement& bind(int i, std::int64_t v);
  Statement& bind(int i, int v) { return bind(i, static_cast<std::int64_t>(v)); }
  Statement& bind(int i, double v);
  Statement& bind(int i, std::string_view v);  ///< copied (SQLITE_TRANSIENT)
  Statement& bind(int i, const char* v) { return bind(i, std::string_view(v)); }
  Statement& bind(int i, const std::string& v) { return bind(i, std::string_view(v)); }
  Statement& bind_null(int i);
  /// Binds the value or NULL.
  Statement& bind(int i, const std::optional<std::string>& v);

  /// Steps once: true if a row is available, false when done.
  bool step();
  /// Steps until done (for statements without rows).
  void run();
  /// Resets for re-execution and clears the bindings.
  void reset();

  int column_count() const;
  std::string column_name(int c) const;
  int column_type(
      int c) const;  ///< SQLITE_INTEGER, SQLITE_FLOAT, SQLITE_TEXT, SQLITE_BLOB, SQLITE_NULL
  bool is_null(int c) const { return column_type(c) == SQLITE_NULL; }
  std::int64_t column_int(int c) const;
  double column_double(int c) const;
  std::string column_text(int c) const;

  sqlite3_stmt* handle() const { return stmt_; }

 private:
  sqlite3* db_ = nullptr;
  sqlite3_stmt* stmt_ = nullptr;
};

}  // namespace rotorsweep::sched
