// Card decks (manual §4.1): the IOS card, TITLES cards, the blocks $DATA3
// (orbiter), $DATA3 (booster), $DATA2, $DATA1, and multiple cases chained by
// MULT=1 with the JO/JB carry-over rules. ReadDeck gives every case fully
// resolved; WriteDeck ("punch") writes cases back as a cleaned deck that
// reads to the same cases.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/input/diagnostics.h"
#include "engine/model/case_input.h"

namespace sssp::input {

/// The six flags of the IOS card (format 6I2).
struct IosCard {
  int JO = 1;  ///< orbiter $DATA3: 0 keep previous, 1 reset to defaults and read, 2 read changes
  int JB = 1;  ///< booster $DATA3: same codes
  int MPRNTO = 0, MPRNTB = 0, MPNCHO = 0, MPNCHB = 0;
};

/// Where each block of one case began (for messages about the case as a whole).
struct CasePositions {
  SourcePosition ios, orbiter, booster, synthesis, trajectory;
};

struct Deck {
  std::string file;
  std::vector<model::CaseInput> cases;   ///< resolved inputs, one per case
  std::vector<IosCard> ios;              ///< the IOS card of each case as read
  std::vector<CasePositions> positions;  ///< one per case
  std::vector<Diagnostic> warnings;
};

/// The largest input file a reader reads unless told otherwise (64 MiB): a
/// deck of the 1970 program is a few hundred cards, a study a few kB.
inline constexpr std::uintmax_t kDefaultMaxFileBytes = std::uintmax_t{64} << 20;

/// One case of a deck or JSON case file, with the IOS card it was read
/// under (a JSON case reads both stages in full: JO = JB = 1) and, for a
/// deck, where its blocks began.
struct CaseRecord {
  model::CaseInput input;
  IosCard ios;
  CasePositions positions;
};

/// Reads a deck one case at a time. It holds the case last read, which the
/// next one starts from (JO/JB = 0 or 2 keep or change the stage before,
/// manual §4.1.2), and nothing of the cases before that: a deck of any number
/// of cases is read in the memory of two.
class DeckCaseReader {
 public:
  /// `text` must outlive the reader. Throws InputError for an empty deck.
  DeckCaseReader(std::string_view text, std::string file);
  ~DeckCaseReader();
  DeckCaseReader(const DeckCaseReader&) = delete;
  DeckCaseReader& operator=(const DeckCaseReader&) = delete;

  /// Reads the next case into `out`; false when the deck has no more (the
  /// last case read had MULT=0). An error in a case's values is kept
  /// (errors()) and the reading goes on; a syntax error ends it, throwing
  /// InputError with every error found up to it.
  bool Next(CaseRecord& out);
  /// Whether an error was found so far.
  bool has_errors() const;
  /// Ends the reading: throws InputError with the errors when there was any
  /// (the first kMaxErrorsPerFile, then their count); else returns the warnings.
  std::vector<Diagnostic> Finish();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// Reads a deck. Throws InputError with every error found (all positioned).
Deck ReadDeck(std::string_view text, const std::string& file);
Deck ReadDeckFile(const std::filesystem::path& path,
                  std::uintmax_t max_bytes = kDefaultMaxFileBytes);

/// Punches cases as a deck: the first case in full (only values that differ
/// from the compiled ones), each later case as changes to the one before it
/// (JO/JB = 2, or 0 when a stage did not change). ReadDeck of the result
/// gives back `cases`.
std::string WriteDeck(const std::vector<model::CaseInput>& cases);

/// WriteDeck one case at a time: it holds the case before, which each later
/// case is written as changes to.
class DeckWriter {
 public:
  /// The cards of `now`; `last` says that no case follows (MULT = 0).
  std::string Write(const model::CaseInput& now, bool last);

 private:
  std::optional<model::CaseInput> previous_;
};

/// The cleaned NAMELIST block of one parameter set: the assignments that
/// differ from `base`, with serial runs and repeat counts, 72 columns a card.
std::string WriteNamelistBlock(const model::ParameterSet& set, const model::ParameterSet& base);

/// Reads a whole file of at most `max_bytes`. Throws InputError naming the
/// file when it cannot be read, is not a regular file (a directory, a device
/// such as /dev/zero, a pipe), or is larger than `max_bytes`.
std::string ReadTextFile(const std::filesystem::path& path,
                         std::uintmax_t max_bytes = kDefaultMaxFileBytes);

/// "64 MiB", "1.5 MiB", "812 bytes".
std::string DescribeBytes(std::uintmax_t bytes);

}  // namespace sssp::input
