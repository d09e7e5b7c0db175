#pragma once
/// \file ReadOnlyQuery.hpp
/// A user's SQL run so that it can only read: `rotorsweep query` on any connection.

#include <string>

#include "scheduler/Database.hpp"
#include "scheduler/QueryResult.hpp"

namespace rotorsweep::sched {

/// Runs exactly one statement of `sql` that only reads. While it is prepared and run, an
/// authorizer allows reading tables and views, functions, common table expressions and a few
/// read-only PRAGMAs (table_info, table_xinfo, index_list, index_info, index_xinfo,
/// foreign_key_list, integrity_check, quick_check, foreign_key_check, user_version,
/// page_size, page_count, journal_mode without a value) and denies everything else (ATTACH,
/// VACUUM INTO, writes, CREATE, other PRAGMAs); the statement must also satisfy
/// sqlite3_stmt_readonly. Text after the first statement other than blanks and comments is an
/// error, not silently dropped. Throws std::runtime_error saying why.
QueryResult run_read_only_query(Database& db, const std::string& sql);

}  // namespace rotorsweep::sched
