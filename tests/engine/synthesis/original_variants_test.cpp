// Decks fed to the original program (MSC-13914, 64-bit) against what it printed
// for them: tests/data/original/<case>/ holds each deck and the original's
// listing (tests/data/README.md). The trial deck with one input changed at a
// time, the shipped option decks and the baseline together cover the
// fixed-weight loops, the flyback and cruise-fuel methods, the propulsion
// options, the GIS-1 target (q or gamma), the launch site, the steering limits
// and the integration controls.
//
// Which lines are compared: every line of both summary pages, the first page
// (weights, volumes, geometry, propulsion, trajectory) and the last (losses,
// steering, flyback), character for character once trailing blanks are
// removed (the original pads its title to 60 columns). The header and title
// lines are compared too: we print the deck's title as the original does.
// The only lines left out are those named below for their case, each with
// the reason: still open differences in the last printed digits. Where we
// print otherwise on purpose (docs/weights.md), the line is compared up to the
// figure that differs, and a line we add to say so is checked, then left out.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "engine/input/deck.h"
#include "engine/input/json_case.h"
#include "engine/report/summary_sheet.h"
#include "engine/synthesis/synthesis.h"
#include "tests/support/original_listing.h"
#include "tests/support/test_paths.h"

namespace sssp::synthesis {
namespace {

/// A line of the original's sheet compared only in its first `columns`
/// characters: where we print otherwise on purpose (docs/weights.md, "Where we
/// part from the original, on purpose"), by the start of the line.
struct DeliberateLine {
  std::string start;
  size_t columns;
};

struct OriginalCase {
  const char* name;  ///< the folder under tests/data/original
  /// Lines of the original's sheet that ours does not yet print alike, each
  /// by the start of the line as the original prints it.
  std::vector<std::string> differing = {};
  std::vector<DeliberateLine> deliberate = {};
  /// Lines our first page adds to the original's, saying where we part from
  /// it: each must be there, and is left out before the pages are compared.
  std::vector<std::string> ours_only = {};
};

std::ostream& operator<<(std::ostream& out, const OriginalCase& c) { return out << c.name; }

const std::vector<OriginalCase>& Cases() {
  static const std::vector<OriginalCase> cases = {
      // The trial deck and the shipped baseline (its GIS block 2 limit widened).
      {"trial-25klb"},
      {"baseline-25klb"},
      // The trial deck with one input (or one option and its inputs) changed.
      {"gwreq-2600klb"},          // GWREQ = 2,600,000 lb: fixed gross liftoff weight
      {"woreq-480klb"},           // WOREQ = 480,000 lb: fixed orbiter gross weight
      {"woreq-480klb-fbpar400"},  // the same with FBPAR = 400
      {"wporeq-400klb"},          // WPOREQ = 400,000 lb: fixed orbiter propellant
      {"flybck1"},                // FLYBCK = 1: parametric flyback range
      {"flybck1-clvg12"},         // FLYBCK = 1 with CLVG = 1.2
      {"flybck3-drng300"},        // FLYBCK = 3: input flyback range, DRNG = 300 n.mi.
      {"flybck4"},                // FLYBCK = 4: ballistic impact range
      {"drng50"},                 // DRNG = 50 n.mi. added to the staging-q range
      {"fbfuel2"},                // FBFUEL = 2: four flyback segments (CA, CB, RT, R1, R3)
      {"bootw0-tratio144"},       // BOOTW = 0, TRATIO = 1.44: booster thrust from the orbiter's
      {"twlo1371"},               // the TWLO iteration (BOOTW = 0, TWLO = 1.371, TWLOI = 8)
      {"booster-cargo-40klb"},    // booster C(103) = 40,000 lb (stays in the booster total)
      {"orbiter-isp5-300"},       // orbiter secondary ISP(5) = 300 s
      {"booster-isp455-395"},     // booster IVACB/ISLB(1-2) = 455/395 s
      {"gis1-gamma6"},            // GIS 1 targets the staging flight-path angle, 6 deg
      // staging q 15 psf (EC1(1) = log10 15); the orbiter's entry and landing
      // weights print 149202. where the original prints 149201. (open): the
      // original's WENTRY is 149201.49996, ours 149201.50006, 7e-10 apart. It
      // comes from the angle conversions: the original divides by its input
      // CNV2 = 57.29578 (8.5e-9 from 180/pi), we convert with pi/180
      // (docs/equations-of-motion.md). Fed CNV1 = pi and CNV2 = 180/pi, the
      // original prints our sheet to the character (staging-q15-exact-pi).
      {"staging-q15", {"     ENTRY   ", "     LANDING   "}},
      {"staging-q15-exact-pi"},
      {"twd14-7-2g5"},      // orbiter axial-load limit 2.5 g in section 7
      {"lat34-azm100"},     // launch latitude 34.6 deg, azimuth 100 deg
      {"idvel29500"},       // IDVEL = 29,500 ft/s (four passes)
      {"integration-tol"},  // TOL1 0.5, HTL1 0.05, HCOEF 1.5 in sections 1-7
      {"tolmu5e-5"},        // TOLMU = 5e-5
      // The option decks of studies/decks, as the original read them.
      {"option-fbfuel3"},
      // option-fire1-nxfob with section 1 ended on time, STGC(1) = 0, as we
      // read the deck's STGC(1) = 1 (docs/synthesis.md): the original fails
      // that termination at t = 0 and its sheet is another vehicle's.
      {"fire1-nxfob-stgc0"},
      {"option-fire1"},
      // The solids are counted in the vehicle total (the original's SUMOUT
      // prints booster + orbiter only), and the sheet says so.
      {"option-solids",
       {},
       {{"     TOTAL                          ", 62}},
       {"            (the vehicle total weight above includes the solids)"}},
      {"option-flyback5"},
      // With blocks 3 and 4 the end altitude (19954.2 vs 19953.1 ft) and the
      // cruise fuel's last digit (open): block 4 extrapolates its glide-end
      // altitude STGV(10) 40,000 ft from 60,000 ft with the slope of a 10 ft
      // secant step, which magnifies the 1.6e-4 n.mi. (3e-7) by which the
      // return's range differs at the same controls into 1 ft (19,959.8 vs
      // 19,958.8 ft), within the block's tolerance. The range differs
      // by the angle conversions (CNV2, as staging-q15 above): fed CNV1 = pi
      // and CNV2 = 180/pi, the original prints our sheet to the character
      // (flyback5-blocks34-exact-pi).
      {"option-flyback5-blocks34",
       {"     ALTITUDE =", "     CRUISE FUEL =", "     FLYBACK FUEL ="}},
      {"flyback5-blocks34-exact-pi"},
      // SALP(5) and PSIDT(5) differ in their 6th and 7th digits (open), from
      // rounding that cannot be reproduced: with TRANOM = 0 the target
      // flight-path angle is acos(v_aT r_aT / (v_T r_T)) of a ratio that is 1
      // in exact arithmetic. Rounding leaves it 1 or 1 -+ 2.2e-16, and
      // acos(1 - 2.2e-16) is 1.2e-6 deg: on some of block 2's trajectories the
      // original's ratio is 1 - 2.2e-16 where ours is 1, so output 102 carries
      // up to 1.2e-6 deg of rounding noise, which the block's 2x2 steps pass
      // into the converged controls. With the same pi in both (the original
      // fed CNV1 = pi, CNV2 = 180/pi, QARG's constants exact and our clamp on
      // that ACOS, without which it fails this deck) SALP(5) still differs in
      // its 7th digit (-8.037747 vs -8.037749) and PSIDT(5) agrees.
      {"option-orbit-target", {" SALP(5)  =", " PSIDT(5) ="}},
  };
  return cases;
}

std::filesystem::path CaseFile(const OriginalCase& c, const std::string& file) {
  return testing::DataFile("original/" + std::string(c.name) + "/" + file);
}

bool Differing(const OriginalCase& c, const std::string& line) {
  return std::any_of(c.differing.begin(), c.differing.end(),
                     [&line](const std::string& start) { return line.rfind(start, 0) == 0; });
}

/// How many leading characters of the original's `line` are compared.
size_t ComparedColumns(const OriginalCase& c, const std::string& line) {
  for (const DeliberateLine& d : c.deliberate) {
    if (line.rfind(d.start, 0) == 0) return d.columns;
  }
  return std::string::npos;
}

void ExpectPageAgrees(const OriginalCase& c, const char* page,
                      const std::vector<std::string>& original,
                      const std::vector<std::string>& ours) {
  EXPECT_EQ(ours.size(), original.size()) << c.name << ": lines on the " << page << " page";
  for (size_t i = 0; i < std::min(ours.size(), original.size()); ++i) {
    if (Differing(c, original[i])) continue;
    const size_t columns = ComparedColumns(c, original[i]);
    EXPECT_EQ(ours[i].substr(0, columns), original[i].substr(0, columns))
        << c.name << ": " << page << " page, line " << i + 1;
  }
}

/// `page` without the lines of `c.ours_only`, each of which must be on it.
std::vector<std::string> WithoutOursOnly(const OriginalCase& c, std::vector<std::string> page) {
  for (const std::string& extra : c.ours_only) {
    const auto at = std::find(page.begin(), page.end(), extra);
    EXPECT_NE(at, page.end()) << c.name << ": our sheet lacks \"" << extra << "\"";
    if (at != page.end()) page.erase(at);
  }
  return page;
}

class OriginalVariantsTest : public ::testing::TestWithParam<OriginalCase> {};

TEST_P(OriginalVariantsTest, SheetPrintsTheOriginalsPages) {
  const OriginalCase& c = GetParam();
  const auto cases = input::ReadCasesFile(CaseFile(c, std::string(c.name) + ".deck"), nullptr);
  ASSERT_EQ(cases.size(), 1u);
  const SynthesisResult r = Synthesize(cases.front(), SynthesisBudget{});
  ASSERT_TRUE(r.succeeded()) << c.name << ": " << SynthesisFailureName(r.failure) << ": "
                             << r.message;
  const testing::SummaryPages original =
      testing::OriginalSummaryPages(CaseFile(c, "original-listing.txt"));
  const testing::SummaryPages ours =
      testing::SheetPages(report::FormatSummarySheet(r, cases.front().title, 1));
  ExpectPageAgrees(c, "first", original.first, WithoutOursOnly(c, ours.first));
  ExpectPageAgrees(c, "last", original.last, ours.last);
}

INSTANTIATE_TEST_SUITE_P(Original, OriginalVariantsTest, ::testing::ValuesIn(Cases()),
                         [](const auto& info) {
                           std::string name = info.param.name;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// Every folder of tests/data/original is compared above: none is left behind.
TEST(OriginalVariants, EveryCaseInTheDataIsCompared) {
  std::set<std::string> listed;
  for (const OriginalCase& c : Cases()) listed.insert(c.name);
  std::set<std::string> folders;
  for (const auto& entry : std::filesystem::directory_iterator(testing::DataFile("original"))) {
    if (entry.is_directory()) folders.insert(entry.path().filename().string());
  }
  EXPECT_EQ(folders, listed);
}

// The original reads only `$END` as the end of a NAMELIST block; the shipped
// decks use the manual's bare `$`. Otherwise each option deck the original
// read is the shipped one: both give the same cases.
TEST(OriginalVariants, OptionDecksAreTheShippedOnes) {
  int compared = 0;
  for (const OriginalCase& c : Cases()) {
    const std::string name = c.name;
    const auto shipped = testing::SourceDir() / "studies" / "decks" / (name + ".deck");
    if (name.rfind("option-", 0) != 0 && name != "baseline-25klb") continue;
    EXPECT_EQ(input::WriteDeck(input::ReadCasesFile(shipped, nullptr)),
              input::WriteDeck(input::ReadCasesFile(CaseFile(c, name + ".deck"), nullptr)))
        << name;
    ++compared;
  }
  EXPECT_EQ(compared, 7);
}

}  // namespace
}  // namespace sssp::synthesis
