#pragma once
/// \file Database.hpp
/// One SQLite connection (RAII), opened read-write (WAL, creating the file) or read-only.

#include <sqlite3.h>

#include <string>
#include <string_view>

#include "scheduler/Statement.hpp"

namespace rotorsweep::sched {

/// An open connection. Not shared between threads: each thread opens its own.
class Database {
 public:
  /// How to open.
  enum class Mode {
    read_write,  ///< create if missing (16 KiB pages); WAL, synchronous=NORMAL, foreign keys on
    read_only,   ///< SQLITE_OPEN_READONLY: any write fails
  };

  /// Opens `path`. `busy_timeout_ms` is how long a statement waits for a lock held by
  /// another connection before failing with SQLITE_BUSY. Throws std::runtime_error.
  Database(const std::string& path, Mode mode, int busy_timeout_ms = 30000);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  /// Runs one or more statements without results.
  void exec(std::string_view sql);
  /// Prepares a statement.
  Statement prepare(std::string_view sql) { return Statement(db_, sql); }
  /// Rows changed by the last INSERT/UPDATE/DELETE.
  int changes() const;

  sqlite3* handle() const { return db_; }
  const std::string& path() const { return path_; }
  Mode mode() const { return mode_; }

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
  Mode mode_;
  int busy_timeout_ms_ = 30000;  ///< read by the busy handler (its address is registered)
};

}  // namespace rotorsweep::sched
