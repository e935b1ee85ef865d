// What two runs of one study must agree on, read straight from SQLite: every
// row of the study's table in case_index order, every column but the
// measured wall_s, REAL values as their bits. The 1-vs-2-thread test, the
// MPI test and the shard-merge test all compare with it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

struct sqlite3;

namespace sssp::testing {

/// The rows of `sql` on an open connection, NULL as "NULL" and a REAL as the
/// decimal of its 64 bits (so that comparisons are bit for bit). A statement
/// that does not prepare gives no rows and SQLite's message in *error.
std::vector<std::vector<std::string>> RowsOf(sqlite3* db, const std::string& sql,
                                             std::string* error);

/// The compared columns of `table`, in the table's order (every column but wall_s).
std::vector<std::string> ComparedColumns(const std::filesystem::path& db, const std::string& table);

/// The compared columns' values, one row per case in case_index order;
/// NULL as "NULL", a REAL as the decimal of its 64 bits. Empty when the
/// table cannot be read.
std::vector<std::vector<std::string>> StoredRows(const std::filesystem::path& db,
                                                 const std::string& table);

}  // namespace sssp::testing
