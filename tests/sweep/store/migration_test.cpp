// Results schema 3 from a database of sssp 0.2.0 (tests/data/store/schema2.sqlite):
// the migrated database has the schema of a new one, object for object and
// statement for statement, and keeps every row of every table.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "sweep/store/results_store.h"
#include "sweep/store/schema_migration.h"
#include "sweep/store/sqlite.h"
#include "tests/support/test_paths.h"

namespace sssp::sweep {
namespace {

std::string One(Connection& db, const std::string& sql) {
  Statement select(db, sql);
  if (!select.Step()) return "";
  return select.IsNull(0) ? "NULL" : select.Text(0);
}

std::vector<std::string> Column(Connection& db, const std::string& sql) {
  Statement select(db, sql);
  std::vector<std::string> out;
  while (select.Step()) out.push_back(select.IsNull(0) ? "NULL" : select.Text(0));
  return out;
}

// Every object of the schema as SQLite stores it: type, name, table and the
// CREATE statement, in name order; `where` picks some.
std::vector<std::string> Schema(Connection& db, const std::string& where) {
  return Column(db,
                "SELECT type || ' ' || name || ' ' || tbl_name || ' ' || COALESCE(sql, '')"
                " FROM sqlite_master WHERE " +
                    where + " ORDER BY name");
}

const char* kFixedTables = "tbl_name NOT LIKE 'study\\_%' ESCAPE '\\'";
const char* kStudyTables = "tbl_name LIKE 'study\\_%' ESCAPE '\\'";

// A copy of the fixture, and the copy migrated to schema 3.
struct Migrated {
  std::filesystem::path dir = testing::ScratchDir();
  std::filesystem::path before = dir / "before.sqlite", db = dir / "schema2.sqlite";
  Migrated() {
    std::filesystem::copy_file(testing::DataFile("store/schema2.sqlite"), before);
    std::filesystem::copy_file(before, db);
    ResultsStore store(db);  // migrates on opening for writing
  }
};

TEST(StoreMigration, TheFixtureIsASchema2DatabaseOfSssp020) {
  Connection old(testing::DataFile("store/schema2.sqlite"), OpenMode::kProbe);
  EXPECT_EQ(StoredSchemaVersion(old), 2);
  EXPECT_FALSE(HasColumn(old, "studies", "warm_start")) << "gained after 0.2.0's release";
  EXPECT_EQ(One(old, "SELECT COUNT(*) FROM sensitivities"), "22");
  EXPECT_EQ(One(old, "SELECT group_concat(engine_version) FROM studies"), "0.2.0,0.2.0");
}

TEST(StoreMigration, ASchema2DatabaseGetsTheSchemaOfANewOne) {
  const Migrated m;
  const auto fresh_path = m.dir / "fresh.sqlite";
  { ResultsStore fresh(fresh_path); }
  Connection migrated(m.db, OpenMode::kReadOnly), fresh(fresh_path, OpenMode::kReadOnly);
  EXPECT_EQ(One(migrated, "PRAGMA user_version"), std::to_string(kResultsSchemaVersion));
  EXPECT_EQ(One(migrated, "PRAGMA application_id"), std::to_string(kResultsApplicationId));
  // Every table of schemas/results.sql, the analysis tables included, as a
  // new database has it: the same columns in the same order, the same text.
  const std::vector<std::string> expected = Schema(fresh, kFixedTables);
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(Schema(migrated, kFixedTables), expected);
  // The study tables are the same in schema 2 and 3: left as they were.
  Connection before(m.before, OpenMode::kReadOnly);
  EXPECT_EQ(Schema(migrated, kStudyTables), Schema(before, kStudyTables));
  EXPECT_EQ(One(migrated, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(One(migrated, "SELECT COUNT(*) FROM pragma_foreign_key_check"), "0");
}

TEST(StoreMigration, EveryRowOfEveryTableIsKept) {
  const Migrated m;
  Connection before(m.before, OpenMode::kReadOnly);
  const std::vector<std::string> tables =
      Column(before, "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name");
  ASSERT_GE(tables.size(), 8u);
  Connection migrated(m.db, OpenMode::kReadWrite);
  {
    Statement attach(migrated, "ATTACH DATABASE ?1 AS before");
    attach.Bind(1, m.before.string()).Run();
  }
  for (const std::string& table : tables) {
    // The columns the table had, compared value for value (EXCEPT both ways).
    std::string columns;
    for (const std::string& c :
         Column(before, "SELECT name FROM pragma_table_info('" + table + "')"))
      columns += (columns.empty() ? "" : ", ") + QuotedIdentifier(c);
    const std::string now = "SELECT " + columns + " FROM main." + QuotedIdentifier(table);
    const std::string then = "SELECT " + columns + " FROM before." + QuotedIdentifier(table);
    EXPECT_EQ(One(migrated, "SELECT COUNT(*) FROM main." + QuotedIdentifier(table)),
              One(migrated, "SELECT COUNT(*) FROM before." + QuotedIdentifier(table)))
        << table;
    EXPECT_EQ(One(migrated, "SELECT COUNT(*) FROM (" + now + " EXCEPT " + then + ")"), "0")
        << table;
    EXPECT_EQ(One(migrated, "SELECT COUNT(*) FROM (" + then + " EXCEPT " + now + ")"), "0")
        << table;
  }
  // What 0.2.0 did not have reads as it did: a cold study, an unknown pid start.
  EXPECT_EQ(One(migrated, "SELECT COUNT(*) FROM studies WHERE warm_start IS NULL"), "2");
  EXPECT_EQ(One(migrated, "SELECT COUNT(*) FROM writers WHERE pid_start IS NOT NULL"), "0");
}

TEST(StoreMigration, TheMigratedDatabaseIsUsedAsANewOneAndMigratesOnce) {
  const Migrated m;
  std::vector<std::string> schema;
  {
    ResultsStore store(m.db);
    const std::optional<StudyInfo> info = store.Info("Older-Grid");
    ASSERT_TRUE(info);
    EXPECT_EQ(info->engine_version, "0.2.0");
    EXPECT_EQ(info->warm_start, "off");
    EXPECT_EQ(info->table, "study_older_grid");
    EXPECT_EQ(store.StudyNames().size(), 2u);
    schema = Schema(store.connection(), "1");
  }
  ResultsStore again(m.db);
  EXPECT_EQ(Schema(again.connection(), "1"), schema) << "a second open changed the schema";
  // A read-only command reads a schema-2 database as it stands, migrating nothing.
  const auto untouched = m.dir / "untouched.sqlite";
  std::filesystem::copy_file(m.before, untouched);
  {
    const std::unique_ptr<ResultsStore> reader = ResultsStore::OpenReadOnly(untouched);
    EXPECT_EQ(reader->StudyNames().size(), 2u);
  }
  Connection probe(untouched, OpenMode::kProbe);
  EXPECT_EQ(StoredSchemaVersion(probe), 2);
}

}  // namespace
}  // namespace sssp::sweep
