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

#include <filesystem>
#include <nlohmann/json.hpp>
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
JsonCases ReadJsonCaseFile(const std::filesystem::path& path,
                           std::uintmax_t max_bytes = kDefaultMaxFileBytes);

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
