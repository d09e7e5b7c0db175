#pragma once
/// \file StoreSchema.hpp
/// The store's tables and their migrations. PRAGMA user_version holds the schema version;
/// table schema_migrations records when each step was applied.

#include "scheduler/Database.hpp"

namespace rotorsweep::sched {

/// Schema version this build writes (the last migration).
int latest_store_schema_version();

/// Brings a read-write database up to `target` (default: latest_store_schema_version()) inside
/// one BEGIN IMMEDIATE transaction (a no-op when current). Throws if the file was written by a
/// newer rotorsweep (its version is higher than ours). An older target is for tests that
/// build a store as an older release wrote it.
void migrate_store(Database& db, int target = latest_store_schema_version());

/// Throws if the database is not a rotorsweep store this build can read (version 0 = empty,
/// or higher than ours).
void check_store_readable(Database& db);

}  // namespace rotorsweep::sched
