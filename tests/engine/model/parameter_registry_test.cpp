#include "engine/model/parameter_registry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <set>
#include <sstream>

#include "engine/model/case_input.h"
#include "engine/model/parameter_table_reader.h"
#include "engine/model/text_table.h"
#include "tests/support/test_paths.h"

namespace sssp::testing::tables {
// The tables' text, embedded into this test (tests/CMakeLists.txt).
std::string_view parameters_data1();
std::string_view parameters_data2();
std::string_view parameters_data3();
std::string_view patrick_1963_atmosphere();
}  // namespace sssp::testing::tables

namespace sssp::model {
namespace {

const ParameterRegistry& R() { return ParameterRegistry::Get(); }

// The registry is built from tables compiled when the engine is built: they
// are the CSV tables as the reader parses them, row for row, every compiled
// value bit for bit, and a set of compiled values is the specs' defaults.
TEST(ParameterRegistry, CompiledTablesAreTheParseOfTheCsvTables) {
  namespace text = sssp::testing::tables;
  const auto parsed =
      ReadParameterTables({text::parameters_data1(), text::parameters_data2(),
                           text::parameters_data3(), text::patrick_1963_atmosphere()});
  for (Block block : {Block::kData3, Block::kData2, Block::kData1}) {
    const std::vector<ParameterSpec>& expected = parsed[static_cast<size_t>(block)];
    const std::span<const ParameterSpec> compiled = R().Parameters(block);
    ASSERT_EQ(compiled.size(), expected.size()) << BlockName(block);
    const ParameterSet set(block);
    ASSERT_EQ(set.storage().size(), static_cast<size_t>(R().StorageSize(block)));
    for (size_t i = 0; i < expected.size(); ++i) {
      EXPECT_TRUE(compiled[i] == expected[i]) << BlockName(block) << " " << expected[i].name;
      const auto values = set.storage().subspan(static_cast<size_t>(expected[i].offset),
                                                expected[i].defaults.size());
      for (size_t e = 0; e < values.size(); ++e) {
        ASSERT_EQ(std::bit_cast<std::uint64_t>(values[e]),
                  std::bit_cast<std::uint64_t>(expected[i].defaults[e]))
            << expected[i].ElementName(static_cast<int>(e));
      }
    }
    EXPECT_EQ(expected.back().offset + expected.back().element_count(), R().StorageSize(block));
  }
}

// Every name and alias, in either case, finds its own spec; an alias that is
// another parameter's name finds that parameter (a name is never shadowed),
// and of two parameters with the same alias the first in table order wins.
TEST(ParameterRegistry, EveryNameAndAliasFindsItsSpec) {
  for (Block block : {Block::kData3, Block::kData2, Block::kData1}) {
    const std::span<const ParameterSpec> specs = R().Parameters(block);
    for (const ParameterSpec& spec : specs) {
      EXPECT_EQ(R().Find(block, spec.name), &spec) << spec.name;
      std::string lower(spec.name);
      for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      EXPECT_EQ(R().Find(block, lower), &spec) << lower;
      for (std::string_view alias : spec.aliases) {
        const ParameterSpec* found = R().Find(block, alias);
        ASSERT_NE(found, nullptr) << alias;
        const auto named = std::find_if(specs.begin(), specs.end(), [&](const ParameterSpec& s) {
          return UpperCase(s.name) == UpperCase(alias);
        });
        if (named != specs.end()) {
          EXPECT_EQ(found, &*named) << alias << " of " << spec.name;
        } else {
          EXPECT_LE(found, &spec) << alias << " of " << spec.name;
        }
      }
    }
    EXPECT_EQ(R().Find(block, "NOSUCHNM"), nullptr);
    EXPECT_EQ(R().Find(block, "TOOLONGNAME"), nullptr);
    EXPECT_EQ(R().Find(block, ""), nullptr);
  }
}

// Only ASCII letters fold: a name with a NUL, a byte past ASCII, or one
// character more or less is another name.
TEST(ParameterRegistry, NamesMatchWholeAndFoldOnlyAsciiLetters) {
  ASSERT_NE(R().Find(Block::kData1, "LAT"), nullptr);
  EXPECT_EQ(R().Find(Block::kData1, "lAt"), R().Find(Block::kData1, "LAT"));
  EXPECT_EQ(R().Find(Block::kData1, std::string_view("LAT\0", 4)), nullptr);
  EXPECT_EQ(R().Find(Block::kData1, "LA"), nullptr);
  EXPECT_EQ(R().Find(Block::kData1, "LATT"), nullptr);
  EXPECT_EQ(R().Find(Block::kData1, "L\xc1T"), nullptr);  // 'A' | 0x80
}

TEST(ParameterRegistry, HoldsEveryNamelistNameOfTheOriginal) {
  // NAMELIST/DATA1/, /DATA2/ and /DATA3/ of the original program (TRAJA, VEHDF, READY),
  // plus RCOEF(K), which the manual describes and the original's NAMELIST lacks.
  EXPECT_EQ(R().Parameters(Block::kData1).size(), 176u);
  EXPECT_EQ(R().Parameters(Block::kData2).size(), 57u);
  EXPECT_EQ(R().Parameters(Block::kData3).size(), 45u);
  for (const char* name : {"HANM", "RAD", "C2", "XKA2", "PT", "PDT", "TWD7", "ALT", "WOUT"}) {
    EXPECT_NE(R().Find(Block::kData1, name), nullptr) << name;
  }
  for (const char* name : {"IDVEL", "QMXS", "FLYBCK", "VFLY3", "PRNTX", "TFCTRO"}) {
    EXPECT_NE(R().Find(Block::kData2, name), nullptr) << name;
  }
  for (const char* name : {"C", "K", "MR", "ISP", "CFUEL", "DEF", "WGROSS", "RHOX2"}) {
    EXPECT_NE(R().Find(Block::kData3, name), nullptr) << name;
  }
}

TEST(ParameterRegistry, DimensionsAreTheManualsLimits) {
  EXPECT_EQ(R().Find(Block::kData3, "C")->DeclaredName(), "C(300)");
  EXPECT_EQ(R().Find(Block::kData3, "K")->DeclaredName(), "K(30)");
  EXPECT_EQ(R().Find(Block::kData1, "C2")->DeclaredName(), "C2(25,12,5)");
  EXPECT_EQ(R().Find(Block::kData1, "XM3")->DeclaredName(), "XM3(25,5)");
  EXPECT_EQ(R().Find(Block::kData1, "PT")->DeclaredName(), "PT(25,4)");
  EXPECT_EQ(R().Find(Block::kData1, "STEP")->DeclaredName(), "STEP(15)");
  EXPECT_EQ(R().Find(Block::kData1, "EC1")->DeclaredName(), "EC1(4)");
  EXPECT_EQ(R().Find(Block::kData1, "ALT")->DeclaredName(), "ALT(200)");
  EXPECT_EQ(R().Find(Block::kData2, "IVACO")->DeclaredName(), "IVACO(7)");
}

TEST(ParameterRegistry, FlatIndexIsFortranOrderFirstIndexFastest) {
  const ParameterSpec& c2 = *R().Find(Block::kData1, "C2");
  const int subs[] = {3, 6, 3};
  EXPECT_EQ(c2.FlatIndex(subs), (3 - 1) + (6 - 1) * 25 + (3 - 1) * 25 * 12);
  EXPECT_EQ(c2.ElementName(*c2.FlatIndex(subs)), "C2(3,6,3)");
  const int outside[] = {26, 1, 1};
  EXPECT_FALSE(c2.FlatIndex(outside).has_value());
  const int too_few[] = {1, 1};
  EXPECT_FALSE(c2.FlatIndex(too_few).has_value());
  for (int flat : {0, 1, 24, 25, 299, 300, 1499}) {
    EXPECT_EQ(c2.FlatIndex(c2.Subscripts(flat)), flat);
  }
}

TEST(ParameterRegistry, CompiledValuesFollowTheOriginalWhereTheManualScanDisagrees) {
  ParameterSet data1(Block::kData1);
  EXPECT_EQ(data1.Get("LAT"), 34.5815);   // manual index: 34.5615
  EXPECT_EQ(data1.Get("A"), 20925741.0);  // manual index: 20928741.
  EXPECT_EQ(data1.Get("B"), 20855591.0);  // manual index: 20855801.
  EXPECT_EQ(data1.Get("P0"), 14.751);     // manual text: 14.
  EXPECT_EQ(data1.Get("TWE"), 1800.0);    // manual index: 1000.
  EXPECT_EQ(data1.Get("STEP", {1}), 2.0);
  for (int k = 2; k <= 15; ++k) EXPECT_EQ(data1.Get("STEP", {k}), 5.0);
  EXPECT_EQ(data1.Get("ITT1", {4}), 10.0);
  EXPECT_EQ(data1.Get("XKA0"), 193.0);
  ParameterSet data2(Block::kData2);
  EXPECT_EQ(data2.Get("GWREQ"), 3500000.0);
  EXPECT_EQ(data2.Get("TWLO"), 1.371);
  EXPECT_EQ(data2.Get("SYNIT"), 5.0);
  EXPECT_EQ(data2.Get("PRNTX", {1}), 1.0);
  EXPECT_EQ(data2.Get("PRNTX", {2}), 0.0);
  ParameterSet data3(Block::kData3);
  EXPECT_EQ(data3.Get("C", {103}), 0.0);  // $DATA3 starts at zero (manual §4.2.1)
}

// The original's compiled values, extracted into tests/data, agree with ours.
TEST(ParameterRegistry, CompiledValuesMatchTheExtractedTable) {
  const std::filesystem::path csv = testing::DataFile("compiled-defaults.csv");
  std::ifstream in(csv);
  std::stringstream text;
  text << in.rdbuf();
  TextTable table = ParseCsv(text.str(), csv.string());
  const int c_block = table.Column("block"), c_name = table.Column("name"),
            c_code = table.Column("code"), c_value = table.Column("value");
  int checked = 0;
  for (const auto& row : table.rows) {
    if (row[static_cast<size_t>(c_block)] != "DATA1") continue;
    const ParameterSpec* spec = R().Find(Block::kData1, row[static_cast<size_t>(c_name)]);
    ASSERT_NE(spec, nullptr) << row[static_cast<size_t>(c_name)];
    const std::string& code = row[static_cast<size_t>(c_code)];
    if (!code.empty() && code != "none") {
      ASSERT_TRUE(spec->code.has_value()) << spec->name;
      EXPECT_EQ(*spec->code, std::stoi(code)) << spec->name;
    }
    // "n*x" or "x" or "a n*b": expand and compare element by element.
    std::vector<double> expected;
    std::istringstream items(row[static_cast<size_t>(c_value)]);
    for (std::string item; items >> item;) {
      size_t star = item.find('*');
      if (star == std::string::npos) {
        expected.push_back(std::stod(item));
      } else {
        expected.insert(expected.end(), std::stoul(item.substr(0, star)),
                        std::stod(item.substr(star + 1)));
      }
    }
    if (expected.size() == 1)
      expected.assign(static_cast<size_t>(spec->element_count()), expected[0]);
    ASSERT_EQ(expected.size(), spec->defaults.size()) << spec->name;
    for (size_t i = 0; i < expected.size(); ++i)
      EXPECT_EQ(spec->defaults[i], expected[i]) << spec->name;
    ++checked;
  }
  EXPECT_GT(checked, 150);
}

TEST(ParameterRegistry, InputCodesAddressParametersForTheIteration) {
  // Non-section inputs by V index, section inputs by Q row (manual §4.2.3.2).
  EXPECT_EQ(R().FindByCode(5, false)->name, "LAT");
  EXPECT_EQ(R().FindByCode(52, false)->name, "EC1");
  EXPECT_EQ(R().FindByCode(62, true)->name, "PITX");
  EXPECT_EQ(R().FindByCode(35, true)->name, "PSIDT");
  EXPECT_EQ(R().FindByCode(45, true)->name, "SALP");
  EXPECT_EQ(R().FindByCode(54, true)->name, "TOL8");
  EXPECT_EQ(R().FindByCode(999, true), nullptr);
}

TEST(ParameterRegistry, AcceptsTheManualsOtherSpellings) {
  EXPECT_EQ(R().Find(Block::kData1, "LONG"), R().Find(Block::kData1, "LNG"));
  EXPECT_EQ(R().Find(Block::kData1, "PHI"), R().Find(Block::kData1, "PSI"));
  EXPECT_EQ(R().Find(Block::kData1, "ORBK"), R().Find(Block::kData1, "ORB"));
  EXPECT_EQ(R().Find(Block::kData1, "ALTO"), R().Find(Block::kData1, "ALT0"));
  EXPECT_EQ(R().Find(Block::kData1, "lat"), R().Find(Block::kData1, "LAT"));
  EXPECT_EQ(R().Find(Block::kData2, "OMAX"), R().Find(Block::kData2, "QMAX"));
  // SIG (initial roll) and SSIG (section roll constant) are different parameters.
  EXPECT_NE(R().Find(Block::kData1, "SIG"), R().Find(Block::kData1, "SSIG"));
}

TEST(ParameterRegistry, NoAliasShadowsAnotherParameter) {
  for (Block block : {Block::kData1, Block::kData2, Block::kData3}) {
    std::set<std::string_view> names;
    for (const ParameterSpec& spec : R().Parameters(block)) {
      EXPECT_TRUE(names.insert(spec.name).second) << spec.name;
    }
    for (const ParameterSpec& spec : R().Parameters(block)) {
      for (std::string_view alias : spec.aliases) {
        EXPECT_EQ(names.count(alias), 0u) << alias << " aliases " << spec.name;
      }
    }
  }
}

TEST(ParameterRegistry, EveryParameterHasAUnitAndADescription) {
  for (Block block : {Block::kData1, Block::kData2, Block::kData3}) {
    for (const ParameterSpec& spec : R().Parameters(block)) {
      EXPECT_FALSE(spec.unit.empty()) << spec.name;
      EXPECT_FALSE(spec.description.empty()) << spec.name;
      EXPECT_EQ(static_cast<int>(spec.defaults.size()), spec.element_count()) << spec.name;
    }
  }
}

TEST(ParameterRegistry, StageRulesOfTheData3Comments) {
  const ParameterSpec& c = *R().Find(Block::kData3, "C");
  EXPECT_EQ(c.ElementUse(105 - 1), Use::kOrbiterOnly);  // comment 2: booster payload is the orbiter
  EXPECT_EQ(c.ElementUse(129 - 1), Use::kOrbiterOnly);  // comment 3: booster thrust computed
  EXPECT_EQ(c.ElementUse(103 - 1), Use::kUser);
  EXPECT_EQ(c.ElementUse(16 - 1), Use::kUnused);
  EXPECT_NE(c.Note(103 - 1)->description.find("payload"), std::string::npos);
  const ParameterSpec& mr = *R().Find(Block::kData3, "MR");
  EXPECT_EQ(mr.ElementUse(3 - 1), Use::kBoosterOnly);             // comment 8
  EXPECT_EQ(R().Find(Block::kData3, "Q")->use, Use::kSynthesis);  // comment 9
  EXPECT_EQ(R().Find(Block::kData1, "CVC3")->use, Use::kInternal);
  EXPECT_EQ(R().Find(Block::kData2, "IDVEL")->use, Use::kRequired);
}

TEST(ParameterRegistry, StoredAtmosphereIsTheDefaultTable) {
  ParameterSet data1(Block::kData1);
  EXPECT_EQ(data1.Get("ALT", {1}), -30000000.0);  // sentinel end point
  EXPECT_EQ(data1.Get("ALT", {2}), 0.0);
  EXPECT_EQ(data1.Get("PRS", {2}), 14.751);
  EXPECT_EQ(data1.Get("VLS", {2}), 1138.0);
  EXPECT_EQ(data1.Get("ALT", {193}), 5e9);  // sentinel end point
  EXPECT_EQ(data1.Get("ALT", {194}), 0.0);
}

TEST(ParameterRegistry, NearestNameForAMisspelling) {
  EXPECT_EQ(R().Nearest(Block::kData1, "XKPTT"), "XKPT");
  EXPECT_EQ(R().Nearest(Block::kData3, "RHOFUU"), "RHOFU");
  EXPECT_EQ(R().Nearest(Block::kData2, "IDVELL"), "IDVEL");
}

}  // namespace
}  // namespace sssp::model
