// The JSON form of cases, with the manual's names:
//   {"title": "...", "print": {"MPRNTO": 1, ...},
//    "orbiter": {"C(103)": 25000, "CFUEL(3)": 6},
//    "booster": {...}, "synthesis": {"IDVEL": 30500},
//    "trajectory": {"STEP(1)": 2, "XM2(1,1)": [0, 0.8, 1.1]}}
// A number sets one element; an array sets elements serially from the one
// named (first index fastest), as a NAMELIST card does. Only values that
// differ from the compiled ones are written. A file holds one case, or
// {"cases": [...]} for several. Described by schemas/case.schema.json.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "engine/input/deck.h"
#include "engine/input/diagnostics.h"
#include "engine/model/case_input.h"

namespace sssp::input {

nlohmann::ordered_json CaseToJson(const model::CaseInput& input);
/// The entries one parameter adds to its block's object in CaseToJson: its
/// elements of `set` that differ from `defaults` (the block's compiled
/// values), a run of changed elements as one array.
void AddParameterJson(nlohmann::ordered_json& block, const model::ParameterSet& set,
                      const model::ParameterSet& defaults, const model::ParameterSpec& spec);
/// One case as an object, several as {"cases": [...]}.
nlohmann::ordered_json CasesToJson(const std::vector<model::CaseInput>& cases);

struct JsonCases {
  std::vector<model::CaseInput> cases;
  std::vector<Diagnostic> warnings;
};

/// Parses and checks a JSON case file. Throws InputError with each problem
/// positioned at the line and column of its key and named by its JSON path.
JsonCases ReadJsonCases(std::string_view text, const std::string& file);

/// The cases of a deck or JSON case file, read one at a time, so that a file
/// of any number of cases is read in the memory of one or two (a deck's
/// reader holds the case the next one starts from; a multi-case JSON file is
/// parsed a case at a time). Construction reads the file and checks every
/// case in it, keeping only the first: it throws InputError with every error
/// found, as ReadCasesFile does, so that nothing is written for a file that
/// does not read. ForEach reads the cases again and hands each on.
class CaseFile {
 public:
  explicit CaseFile(const std::filesystem::path& path,
                    std::uintmax_t max_bytes = kDefaultMaxFileBytes);
  /// A file's text already read (named `file` in messages).
  CaseFile(std::string text, std::string file);

  std::size_t case_count() const { return case_count_; }
  const std::vector<Diagnostic>& warnings() const { return warnings_; }
  /// Hands each case in order to `visit` (its zero-based index and the
  /// case); stops when `visit` returns false.
  void ForEach(const std::function<bool(std::size_t, const CaseRecord&)>& visit) const;

 private:
  void Check();

  std::string text_;
  std::string file_;
  std::size_t case_count_ = 0;
  std::vector<Diagnostic> warnings_;
  CaseRecord first_;  ///< a file of one case is not read twice
};

/// Reads a deck or JSON case file only as far as its case `number`
/// (one-based) and returns it: what a study whose base is one case of a file
/// needs. Throws InputError for the errors of the cases up to it (a JSON file
/// must also be well-formed as a whole). Returns nullopt when the file holds
/// fewer cases, with their number in `*case_count`.
std::optional<model::CaseInput> ReadCaseOfFile(const std::filesystem::path& path,
                                               std::size_t number, std::size_t* case_count,
                                               std::uintmax_t max_bytes = kDefaultMaxFileBytes);

/// Writes cases to `out` one at a time, byte for byte as
/// `CasesToJson(cases).dump(2) + "\n"`: `case_count`, known beforehand, says
/// whether the file is one case object or {"cases": [...]}.
class CasesJsonWriter {
 public:
  CasesJsonWriter(std::ostream& out, std::size_t case_count);
  void Write(const model::CaseInput& input);
  /// After the last case.
  void Finish();

 private:
  std::ostream& out_;
  std::size_t case_count_;
  std::size_t written_ = 0;
};

/// A value's `dump(2)` as it reads nested `levels` deep in a document dumped
/// with indent 2: every line after the first indented 2 * levels more (a
/// dump holds no newline but those between its lines). What lets a writer
/// give a long array one element at a time, byte for byte as one dump.
std::string IndentNested(std::string_view dumped, int levels);

/// Reads a deck or a JSON case file, chosen by content (a JSON file starts with '{').
/// `ios` (when given) receives each case's IOS card as the deck holds it; a
/// JSON case reads both stages in full (JO = JB = 1).
std::vector<model::CaseInput> ReadCasesFile(const std::filesystem::path& path,
                                            std::vector<Diagnostic>* warnings,
                                            std::vector<IosCard>* ios = nullptr,
                                            std::uintmax_t max_bytes = kDefaultMaxFileBytes);

/// The JSON Schema (2020-12) of the case format, generated from the parameter
/// table; schemas/case.schema.json is this text.
nlohmann::ordered_json CaseSchema();

}  // namespace sssp::input
