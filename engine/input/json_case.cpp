#include "engine/input/json_case.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

#include "engine/input/deck.h"
#include "engine/input/json_document.h"
#include "engine/input/json_positions.h"
#include "engine/model/validation.h"

namespace sssp::input {
namespace {

using json = nlohmann::ordered_json;
using model::Block;
using model::CaseInput;
using model::ParameterRegistry;
using model::ParameterSet;
using model::ParameterSpec;
using model::Scope;
using model::Use;

constexpr size_t kTitleColumns = 59;  // TITLES card columns 2-60

std::string Pointer(const std::vector<std::string>& keys) {
  std::string out;
  for (const std::string& key : keys) out += "/" + key;
  return out.empty() ? "/" : out;
}

// "C(103)" -> name "C", subscripts {103}; "ATMC" -> no subscripts.
bool SplitKey(const std::string& key, std::string& name, std::vector<int>& subscripts,
              bool& has_subscripts) {
  size_t paren = key.find('(');
  has_subscripts = paren != std::string::npos;
  name = key.substr(0, paren);
  if (name.empty()) return false;
  // Upper-case names only, as the manual spells them (the schema says the same).
  for (char c : name) {
    if (!std::isupper(static_cast<unsigned char>(c)) &&
        !std::isdigit(static_cast<unsigned char>(c))) {
      return false;
    }
  }
  if (!std::isupper(static_cast<unsigned char>(name[0]))) return false;
  if (!has_subscripts) return true;
  if (key.back() != ')') return false;
  std::string inner = key.substr(paren + 1, key.size() - paren - 2);
  size_t pos = 0;
  while (pos <= inner.size()) {
    size_t end = inner.find(',', pos);
    if (end == std::string::npos) end = inner.size();
    std::string part = inner.substr(pos, end - pos);
    if (part.empty() || part.size() > 6 ||
        part.find_first_not_of("0123456789") != std::string::npos) {
      return false;
    }
    subscripts.push_back(std::stoi(part));
    pos = end + 1;
  }
  return true;
}

struct Reader {
  JsonPositionIndex locator;
  std::vector<Diagnostic> errors;
  WarningList warnings;

  void Error(const std::vector<std::string>& keys, std::string_view parameter,
             const std::string& message) {
    errors.push_back(locator.ErrorAt(Pointer(keys), std::string(parameter), message));
  }

  void ReadBlock(const json& object, Scope scope, ParameterSet& set,
                 std::vector<std::string> path) {
    if (!object.is_object()) {
      Error(path, "", "expected an object of NAME: value pairs");
      return;
    }
    const ParameterRegistry& registry = ParameterRegistry::Get();
    for (auto it = object.begin(); it != object.end(); ++it) {
      std::vector<std::string> at = path;
      at.push_back(it.key());
      std::string name;
      std::vector<int> subs;
      bool has_subs = false;
      if (!SplitKey(it.key(), name, subs, has_subs)) {
        Error(at, it.key(), "not a parameter name: expected NAME or NAME(i,...)");
        continue;
      }
      const ParameterSpec* spec = registry.Find(set.block(), name);
      if (!spec) {
        std::string message = "unknown " + std::string(model::ScopeName(scope)) + " parameter";
        if (auto other = registry.BlockOf(name)) {
          message += " (it is a $" + std::string(model::BlockName(*other)) + " parameter)";
        } else {
          message += " (did you mean " + registry.Nearest(set.block(), name) + "?)";
        }
        Error(at, name, message);
        continue;
      }
      if (spec->use == Use::kInternal) {
        Error(at, spec->name, "not available to user");
        continue;
      }
      if (spec->name == "MULT") {
        Error(at, "MULT", "MULT belongs to card decks; give several cases as {\"cases\": [...]}");
        continue;
      }
      int start = 0;
      if (has_subs) {
        auto flat = spec->FlatIndex(subs);
        if (!flat) {
          Error(at, spec->name,
                "subscript outside the dimension " + spec->DeclaredName() + " (" +
                    std::string(spec->subscripts) + ")");
          continue;
        }
        start = *flat;
      }
      std::vector<double> values;
      const json& value = it.value();
      bool ok = true;
      if (value.is_number()) {
        values.push_back(value.get<double>());
      } else if (value.is_array() && !value.empty()) {
        for (const json& v : value) {
          if (!v.is_number())
            ok = false;
          else
            values.push_back(v.get<double>());
        }
      } else {
        ok = false;
      }
      if (!ok) {
        Error(at, spec->ElementName(start), "expected a number or a non-empty array of numbers");
        continue;
      }
      if (spec->is_scalar() && values.size() > 1) {
        Error(at, spec->name, std::string(spec->name) + " is not an array; give one number");
        continue;
      }
      if (start + static_cast<int>(values.size()) > spec->element_count()) {
        Error(at, spec->ElementName(start),
              std::to_string(values.size()) + " values from " + spec->ElementName(start) +
                  " run past the end of " + spec->DeclaredName());
        continue;
      }
      for (size_t i = 0; i < values.size(); ++i) {
        const int flat = start + static_cast<int>(i);
        if (!std::isfinite(values[i])) {
          Error(at, spec->ElementName(flat), "value is not a finite number");
          continue;
        }
        const Use use = spec->ElementUse(flat);
        if (use == Use::kInternal) {
          Error(at, spec->ElementName(flat), "not available to user");
          continue;
        }
        if (std::string advice = model::InputAdvice(*spec, flat, scope); !advice.empty()) {
          warnings.Add({Severity::kWarning, locator.Locate(at), spec->ElementName(flat), advice});
        }
        set.Set(*spec, flat, values[i]);
      }
    }
  }

  CaseInput ReadCase(const json& object, std::vector<std::string> path) {
    CaseInput input;
    if (!object.is_object()) {
      Error(path, "", "expected a case object");
      return input;
    }
    for (auto it = object.begin(); it != object.end(); ++it) {
      std::vector<std::string> at = path;
      at.push_back(it.key());
      const std::string& key = it.key();
      if (key == "title") {
        if (!it.value().is_string()) {
          Error(at, "TITLES", "the title must be a string");
        } else {
          std::string title = it.value().get<std::string>();
          while (!title.empty() && title.back() == ' ') title.pop_back();  // as a card reads
          const bool printable =
              std::all_of(title.begin(), title.end(), [](char c) { return c >= ' ' && c <= '~'; });
          if (title.size() > kTitleColumns || !printable || (!title.empty() && title[0] == '$')) {
            Error(at, "TITLES",
                  "the title must fit card columns 2-60: at most 59 printable ASCII characters, "
                  "not starting with $");
          } else {
            input.title = title;
          }
        }
      } else if (key == "print") {
        ReadPrint(it.value(), at, input.print);
      } else if (key == "orbiter") {
        ReadBlock(it.value(), Scope::kOrbiter, input.orbiter, at);
      } else if (key == "booster") {
        ReadBlock(it.value(), Scope::kBooster, input.booster, at);
      } else if (key == "synthesis") {
        ReadBlock(it.value(), Scope::kSynthesis, input.synthesis, at);
      } else if (key == "trajectory") {
        ReadBlock(it.value(), Scope::kTrajectory, input.trajectory, at);
      } else {
        Error(at, key,
              "unknown key: a case has title, print, orbiter, booster, synthesis, trajectory");
      }
    }
    for (const model::ValueProblem& p : model::ValidateCase(input)) {
      std::vector<std::string> at = path;
      at.push_back(std::string(model::ScopeName(p.scope)));
      at.push_back(p.spec->ElementName(p.flat_index));
      Error(at, p.spec->ElementName(p.flat_index), p.message);
    }
    return input;
  }

  void ReadPrint(const json& object, const std::vector<std::string>& path,
                 model::PrintFlags& flags) {
    if (!object.is_object()) {
      Error(path, "", "expected an object of IOS print flags");
      return;
    }
    for (auto it = object.begin(); it != object.end(); ++it) {
      std::vector<std::string> at = path;
      at.push_back(it.key());
      int* slot = it.key() == "MPRNTO"   ? &flags.MPRNTO
                  : it.key() == "MPRNTB" ? &flags.MPRNTB
                  : it.key() == "MPNCHO" ? &flags.MPNCHO
                  : it.key() == "MPNCHB" ? &flags.MPNCHB
                                         : nullptr;
      if (!slot) {
        Error(at, it.key(), "unknown print flag: MPRNTO, MPRNTB, MPNCHO or MPNCHB");
      } else if (!it.value().is_number() ||
                 (it.value().get<double>() != 0.0 && it.value().get<double>() != 1.0)) {
        Error(at, it.key(), "a print flag is 0 or 1");
      } else {
        *slot = static_cast<int>(it.value().get<double>());
      }
    }
  }
};

json BlockToJson(const ParameterSet& set) {
  json out = json::object();
  const ParameterSet defaults(set.block());
  for (const ParameterSpec& spec : ParameterRegistry::Get().Parameters(set.block())) {
    AddParameterJson(out, set, defaults, spec);
  }
  return out;
}

JsonCases ReadJsonCasesUnguarded(std::string_view text, const std::string& file) {
  const json document = ParseJsonDocument(text, file);
  Reader reader{JsonPositionIndex(text, file), {}, WarningList(file)};
  JsonCases result;
  if (document.is_object() && document.contains("cases")) {
    if (document.size() != 1 || !document["cases"].is_array() || document["cases"].empty()) {
      reader.Error({"cases"}, "",
                   "a multi-case file is {\"cases\": [case, ...]} with no other key");
    } else {
      for (size_t i = 0; i < document["cases"].size(); ++i) {
        result.cases.push_back(reader.ReadCase(document["cases"][i], {"cases", std::to_string(i)}));
      }
    }
  } else {
    result.cases.push_back(reader.ReadCase(document, {}));
  }
  if (!reader.errors.empty()) throw InputError(std::move(reader.errors));
  result.warnings = reader.warnings.Take();
  return result;
}

}  // namespace

void AddParameterJson(json& block, const ParameterSet& set, const ParameterSet& defaults,
                      const ParameterSpec& spec) {
  const auto values = set.Values(spec);
  for (const model::ElementRun& run : model::ChangedRuns(set, defaults, spec)) {
    if (run.end - run.first == 1) {
      block[spec.ElementName(run.first)] = values[static_cast<size_t>(run.first)];
    } else {
      json list = json::array();
      for (int j = run.first; j < run.end; ++j) list.push_back(values[static_cast<size_t>(j)]);
      block[spec.ElementName(run.first)] = std::move(list);
    }
  }
}

json CaseToJson(const CaseInput& input) {
  json out = json::object();
  out["title"] = input.title;
  out["print"] = {{"MPRNTO", input.print.MPRNTO},
                  {"MPRNTB", input.print.MPRNTB},
                  {"MPNCHO", input.print.MPNCHO},
                  {"MPNCHB", input.print.MPNCHB}};
  for (Scope scope : model::kAllScopes) {
    out[std::string(model::ScopeName(scope))] = BlockToJson(model::ScopeSet(input, scope));
  }
  return out;
}

json CasesToJson(const std::vector<CaseInput>& cases) {
  if (cases.size() == 1) return CaseToJson(cases.front());
  json list = json::array();
  for (const CaseInput& c : cases) list.push_back(CaseToJson(c));
  return json{{"cases", std::move(list)}};
}

JsonCases ReadJsonCases(std::string_view text, const std::string& file) {
  return GuardReader(file, [&] { return ReadJsonCasesUnguarded(text, file); });
}

JsonCases ReadJsonCaseFile(const std::filesystem::path& path, std::uintmax_t max_bytes) {
  return ReadJsonCases(ReadTextFile(path, max_bytes), path.string());
}
std::vector<CaseInput> ReadCasesFile(const std::filesystem::path& path,
                                     std::vector<Diagnostic>* warnings, std::vector<IosCard>* ios,
                                     std::uintmax_t max_bytes) {
  const std::string text = ReadTextFile(path, max_bytes);
  const size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '{') {
    JsonCases cases = ReadJsonCases(text, path.string());
    if (warnings) *warnings = std::move(cases.warnings);
    if (ios) {
      ios->clear();
      for (const CaseInput& c : cases.cases) {
        ios->push_back({1, 1, c.print.MPRNTO, c.print.MPRNTB, c.print.MPNCHO, c.print.MPNCHB});
      }
    }
    return std::move(cases.cases);
  }
  Deck deck = ReadDeck(text, path.string());
  if (warnings) *warnings = std::move(deck.warnings);
  if (ios) *ios = deck.ios;
  return std::move(deck.cases);
}

}  // namespace sssp::input

namespace sssp::input {
namespace {

// A regular expression for the whole numbers 1..n (subscripts within a dimension).
std::string RangeRegex(int n) {
  const std::string digits = std::to_string(n);
  std::vector<std::string> parts;
  for (size_t len = 1; len < digits.size(); ++len) {
    parts.push_back("[1-9]" + (len > 1 ? "[0-9]{" + std::to_string(len - 1) + "}" : ""));
  }
  // Numbers with as many digits as n and at most n: fix a prefix of n, lower one digit.
  for (size_t i = 0; i < digits.size(); ++i) {
    const int d = digits[i] - '0';
    const int low = i == 0 ? 1 : 0;
    const bool last = i + 1 == digits.size();
    const int high = last ? d : d - 1;
    if (high < low) continue;
    std::string part = digits.substr(0, i);
    part += high == low ? std::string(1, static_cast<char>('0' + low))
                        : "[" + std::to_string(low) + "-" + std::to_string(high) + "]";
    const size_t rest = digits.size() - i - 1;
    if (rest > 0) part += "[0-9]" + (rest > 1 ? "{" + std::to_string(rest) + "}" : "");
    parts.push_back(part);
  }
  std::string out = "(?:";
  for (size_t i = 0; i < parts.size(); ++i) out += (i ? "|" : "") + parts[i];
  return out + ")";
}

json BlockSchema(Block block, const std::string& description) {
  json patterns = json::object();
  for (const ParameterSpec& spec : ParameterRegistry::Get().Parameters(block)) {
    if (spec.use == Use::kInternal || spec.name == "MULT") continue;
    std::string names(spec.name);
    for (std::string_view alias : spec.aliases) (names += '|') += alias;
    std::string pattern = "^(?:" + names + ")";
    if (spec.is_scalar()) {
      patterns[pattern + "$"] = {{"$ref", "#/$defs/scalar"}};
      continue;
    }
    std::string subscripts = "\\(";
    for (size_t i = 0; i < spec.extents.size(); ++i) {
      subscripts += (i ? "," : "") + RangeRegex(spec.extents[i]);
    }
    subscripts += "\\)";
    patterns[pattern + "(?:" + subscripts + ")?$"] = {{"$ref", "#/$defs/serial"}};
  }
  return {{"type", "object"},
          {"description", description},
          {"patternProperties", std::move(patterns)},
          {"additionalProperties", false}};
}

}  // namespace

json CaseSchema() {
  json flag = {{"enum", {0, 1}}};
  json case_schema = {
      {"type", "object"},
      {"description",
       "One SSSP case: the TITLES card, the IOS print flags and the four NAMELIST "
       "blocks, each holding only values that differ from the compiled ones"},
      {"properties",
       {{"title",
         {{"type", "string"},
          {"description", "Run title (TITLES card columns 2-60)"},
          {"pattern", "^(?:[ -#%-~][ -~]{0,58})?$"}}},
        {"print",
         {{"type", "object"},
          {"description", "IOS card print and punch flags (manual 4.1.2)"},
          {"properties", {{"MPRNTO", flag}, {"MPRNTB", flag}, {"MPNCHO", flag}, {"MPNCHB", flag}}},
          {"additionalProperties", false}}},
        {"orbiter", {{"$ref", "#/$defs/data3"}}},
        {"booster", {{"$ref", "#/$defs/data3"}}},
        {"synthesis", {{"$ref", "#/$defs/data2"}}},
        {"trajectory", {{"$ref", "#/$defs/data1"}}}}},
      {"additionalProperties", false}};
  return {
      {"$schema", "https://json-schema.org/draft/2020-12/schema"},
      {"$id", "urn:sssp:case"},
      {"title", "SSSP case input"},
      {"description",
       "Generated from the parameter table by `sssp schema case`; do not edit. Names are the "
       "manual's acronyms; NAME(i,...) sets one element (a number) or elements serially from it "
       "(an array, first index fastest). The reader also checks values (option flags, table "
       "sizes) and that a serial array stays inside its dimension."},
      {"oneOf",
       {{{"$ref", "#/$defs/case"}},
        {{"type", "object"},
         {"properties",
          {{"cases", {{"type", "array"}, {"minItems", 1}, {"items", {{"$ref", "#/$defs/case"}}}}}}},
         {"required", {"cases"}},
         {"additionalProperties", false}}}},
      {"$defs",
       {{"case", case_schema},
        {"scalar", {{"type", "number"}}},
        {"serial",
         {{"oneOf",
           {{{"type", "number"}},
            {{"type", "array"}, {"minItems", 1}, {"items", {{"type", "number"}}}}}}}},
        {"data3", BlockSchema(Block::kData3, "$DATA3 weight/volume data of one stage")},
        {"data2", BlockSchema(Block::kData2, "$DATA2 synthesis driver data")},
        {"data1", BlockSchema(Block::kData1, "$DATA1 GTSM trajectory data")}}}};
}

}  // namespace sssp::input
