// The results database's schema: its version, its application_id and its
// text (schemas/results.sql, embedded at build time). The one place that
// says which schema this sssp writes; sweep/store/schema_migration.h brings
// older databases to it.
#pragma once

#include <cstdint>
#include <string_view>

namespace sssp::sweep {

/// The schema this sssp writes (PRAGMA user_version). 1 is the schema of
/// sssp 0.1.0 (a `cases` and a `metrics` table), 2 that of sssp 0.2.0 (which
/// gained columns after its release), 3 every table in schemas/results.sql,
/// the analysis tables included. Older ones are migrated on first write.
inline constexpr int kResultsSchemaVersion = 3;

/// PRAGMA application_id of every results database sssp writes: "SSSP" in
/// ASCII (0x53535350 = 1397969744; schemas/results.sql). A database with
/// another application_id, or none and not our schema, is another
/// application's: refused, never written.
inline constexpr std::uint32_t kResultsApplicationId = 0x53535350;

/// The schema text applied to every database (schemas/results.sql).
std::string_view ResultsSchemaSql();

}  // namespace sssp::sweep
