/// \file ReadOnlyQuery.cpp
#include "scheduler/ReadOnlyQuery.hpp"

#include <sqlite3.h>

#include <cstring>
#include <stdexcept>

namespace rotorsweep::sched {
namespace {

bool read_only_pragma(const char* name, const char* value) {
  static constexpr const char* kWithArgument[] = {
      "table_info",       "table_xinfo",     "index_list",  "index_info",       "index_xinfo",
      "foreign_key_list", "integrity_check", "quick_check", "foreign_key_check"};
  static constexpr const char* kBare[] = {"user_version", "page_size",      "page_count",
                                          "journal_mode", "schema_version", "freelist_count"};
  if (name == nullptr) return false;
  for (const char* p : kWithArgument) {
    if (sqlite3_stricmp(name, p) == 0) return true;
  }
  if (value != nullptr) return false;
  for (const char* p : kBare) {
    if (sqlite3_stricmp(name, p) == 0) return true;
  }
  return false;
}

extern "C" int authorize_reads(void*, int action, const char* a, const char* b, const char*,
                               const char*) {
  switch (action) {
    case SQLITE_SELECT:
    case SQLITE_READ:
    case SQLITE_FUNCTION:
    case SQLITE_RECURSIVE:
      return SQLITE_OK;
    case SQLITE_PRAGMA:
      return read_only_pragma(a, b) ? SQLITE_OK : SQLITE_DENY;
    default:
      return SQLITE_DENY;
  }
}

/// Clears the authorizer however the query ends.
struct AuthorizerScope {
  explicit AuthorizerScope(sqlite3* db) : db_(db) {
    sqlite3_set_authorizer(db_, authorize_reads, nullptr);
  }
  ~AuthorizerScope() { sqlite3_set_authorizer(db_, nullptr, nullptr); }
  AuthorizerScope(const AuthorizerScope&) = delete;
  AuthorizerScope& operator=(const AuthorizerScope&) = delete;
  sqlite3* db_;
};

}  // namespace

QueryResult run_read_only_query(Database& db, const std::string& sql) {
  sqlite3* h = db.handle();
  AuthorizerScope scope(h);
  sqlite3_stmt* first = nullptr;
  const char* tail = nullptr;
  if (sqlite3_prepare_v2(h, sql.c_str(), static_cast<int>(sql.size()), &first, &tail) !=
      SQLITE_OK) {
    const std::string message = sqlite3_errmsg(h);
    sqlite3_finalize(first);
    throw std::runtime_error(message == "not authorized"
                                 ? "not allowed: query is readonly (it runs SELECT, WITH and a "
                                   "few read-only PRAGMAs, nothing that writes or attaches)"
                                 : message);
  }
  if (first == nullptr) throw std::runtime_error("no SQL statement given");
  const bool read_only = sqlite3_stmt_readonly(first) != 0;
  const std::size_t first_length = static_cast<std::size_t>(tail - sql.c_str());
  sqlite3_finalize(first);
  if (!read_only)
    throw std::runtime_error("not allowed: query is readonly and the statement would write");
  // Anything after the first statement must be blanks or comments (which prepare to nothing).
  sqlite3_stmt* second = nullptr;
  const int rc = sqlite3_prepare_v2(h, tail, -1, &second, nullptr);
  sqlite3_finalize(second);
  if (rc != SQLITE_OK || second != nullptr) {
    throw std::runtime_error("one SQL statement only: text follows the first one at \"" +
                             std::string(tail).substr(0, 60) + "\"");
  }
  return QueryResult::run(db, sql.substr(0, first_length));
}

}  // namespace rotorsweep::sched
