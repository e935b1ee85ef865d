#include "tests/support/stored_rows.h"

#include <sqlite3.h>

#include <cstdint>
#include <cstring>

namespace sssp::testing {
namespace {

std::vector<std::vector<std::string>> Rows(const std::filesystem::path& db, const std::string& sql) {
  std::vector<std::vector<std::string>> rows;
  sqlite3* handle = nullptr;
  if (sqlite3_open_v2(db.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_busy_timeout(handle, 10000);
    std::string error;
    rows = RowsOf(handle, sql, &error);
  }
  sqlite3_close(handle);
  return rows;
}

std::string Quoted(const std::string& name) { return "\"" + name + "\""; }

}  // namespace

std::vector<std::vector<std::string>> RowsOf(sqlite3* db, const std::string& sql,
                                             std::string* error) {
  std::vector<std::vector<std::string>> rows;
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK) {
    *error = sqlite3_errmsg(db);
    sqlite3_finalize(stmt);
    return rows;
  }
  while (sqlite3_step(stmt) == SQLITE_ROW) {
    std::vector<std::string> row;
    for (int i = 0; i < sqlite3_column_count(stmt); ++i) {
      if (sqlite3_column_type(stmt, i) == SQLITE_FLOAT) {
        const double v = sqlite3_column_double(stmt, i);
        std::uint64_t bits;
        std::memcpy(&bits, &v, sizeof bits);
        row.push_back(std::to_string(bits));
      } else {
        const unsigned char* text = sqlite3_column_text(stmt, i);
        row.push_back(text ? reinterpret_cast<const char*>(text) : "NULL");
      }
    }
    rows.push_back(std::move(row));
  }
  sqlite3_finalize(stmt);
  return rows;
}

std::vector<std::string> ComparedColumns(const std::filesystem::path& db,
                                         const std::string& table) {
  std::vector<std::string> columns;
  for (const auto& row : Rows(db, "SELECT name FROM pragma_table_info('" + table + "')")) {
    if (row[0] != "wall_s") columns.push_back(row[0]);
  }
  return columns;
}

std::vector<std::vector<std::string>> StoredRows(const std::filesystem::path& db,
                                                 const std::string& table) {
  const std::vector<std::string> columns = ComparedColumns(db, table);
  if (columns.empty()) return {};
  std::string sql = "SELECT ";
  for (size_t i = 0; i < columns.size(); ++i) sql += (i ? ", " : "") + Quoted(columns[i]);
  return Rows(db, sql + " FROM " + Quoted(table) + " ORDER BY case_index");
}

}  // namespace sssp::testing
