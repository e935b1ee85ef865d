// The NAMELIST card reader (manual §4, rules 1-6):
//   1) card column 1 is unused;
//   2) the $ before the block name is in column 2;
//   3) NAME=value, pairs, values with or without a decimal point, E (or D)
//      exponents, a comma after each value;
//   4) serial input from the first element given (first index fastest) and
//      repeat counts n*value; several pairs per card;
//   5) input may start on the card with the block name;
//   6) the terminator ($ or $END) may end a data card.
// The reader only parses; binding names to parameters is ApplyNamelist's job.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "engine/input/diagnostics.h"
#include "engine/model/case_input.h"

namespace sssp::input {

/// The cards of one input file, read in order. The reader is a view of the
/// file's text (which must outlive it): it keeps no copy of the cards, so a
/// file of millions of blank lines costs nothing beyond its text.
class CardReader {
 public:
  CardReader(std::string_view text, std::string file);

  bool AtEnd() const { return next_ >= text_.size(); }
  /// The next card (whole line, column 1 included, without its line end).
  std::string_view Peek() const { return card_; }
  /// The one-based line number of the next card.
  int PeekLine() const { return line_; }
  void Advance();
  const std::string& file() const { return file_; }
  SourcePosition Position(int line, int column) const { return {file_, line, column}; }
  /// Lines not yet read that hold anything but blanks.
  std::int64_t RemainingNonBlank() const;

 private:
  void FindCard();  // card_ from the line that starts at next_

  std::string_view text_;
  std::string file_;
  std::size_t next_ = 0;      ///< offset of the next card's first byte
  std::size_t card_end_ = 0;  ///< offset one past the next card's line end
  std::string_view card_;
  int line_ = 1;
};

/// A place on a card of the block's file: what a value and a name keep, so
/// that a block of thousands of values does not hold the file's name
/// thousands of times (NamelistBlock::At makes the SourcePosition).
struct CardPlace {
  int line = 0;    ///< one-based
  int column = 0;  ///< one-based card column
};

/// The largest repeat count a card may give (`n*value`). No array has
/// anywhere near this many elements; the bound keeps a count, and the sum of
/// the counts of a value list (std::int64_t), far from overflowing.
inline constexpr std::int64_t kMaxRepeatCount = 1'000'000'000;

/// One value of a value list: `value`, `n*value`, or `n*` (n elements left unchanged).
struct NamelistItem {
  std::int64_t repeat = 1;      ///< the count as written (at most kMaxRepeatCount)
  std::optional<double> value;  ///< nullopt: "n*" leaves the elements as they are
  CardPlace place;
};

/// NAME(subscripts)=value, value, ...
struct NamelistAssignment {
  std::string name;  ///< as written, upper-cased
  bool has_subscripts = false;
  std::vector<int> subscripts;
  std::vector<CardPlace> subscript_places;
  CardPlace place;  ///< of the name
  std::vector<NamelistItem> items;
};

struct NamelistBlock {
  std::string name;         ///< "DATA3" ...
  SourcePosition position;  ///< of the '$' that opens the block
  std::vector<NamelistAssignment> assignments;
  std::vector<Diagnostic> warnings;  ///< data cards with text in column 1 (rule 1)

  /// A place on one of the block's cards, in the block's file.
  SourcePosition At(CardPlace place) const { return {position.file, place.line, place.column}; }
};

/// Reads the next block. Blank cards before it are skipped. Throws InputError
/// when the next non-blank card is not `$expected_name` (with `what` naming
/// the block for the message, e.g. "booster weight/volume data"), or on a
/// syntax error, or when the terminator is missing.
NamelistBlock ReadNamelist(CardReader& cards, std::string_view expected_name,
                           std::string_view what);

/// Applies a block's assignments to one parameter set. Errors (unknown name,
/// subscript outside the dimension, too many values, a parameter not available
/// to the user) go to `errors`; advice (orbiter-only input in the booster block
/// and the reverse, inputs the synthesis overwrites, unused inputs, an element
/// set twice) to `warnings`. `positions[offset]` records where each element
/// got its value, for later value checks.
struct ElementPositions {
  std::string file;  ///< of the cards (every block of a deck is in one file)
  /// Only the elements a card set (a deck sets hundreds of the thousands),
  /// by storage offset: a table of every element would be filled and paged
  /// in for every block read.
  std::unordered_map<int, CardPlace> by_offset;
  /// Where the element at storage offset `slot` got its value; nullopt where no card set it.
  std::optional<SourcePosition> At(std::size_t slot) const {
    const auto found = by_offset.find(static_cast<int>(slot));
    if (found == by_offset.end()) return std::nullopt;
    return SourcePosition{file, found->second.line, found->second.column};
  }
};
void ApplyNamelist(const NamelistBlock& block, model::Scope scope, model::ParameterSet& set,
                   ElementPositions& positions, WarningList& warnings,
                   std::vector<Diagnostic>& errors);

/// Formats a value the way a NAMELIST card carries it: shortest exact form
/// with a decimal point ("25000.", "0.03", "1.407654E+16").
std::string FormatCardNumber(double value);

}  // namespace sssp::input
