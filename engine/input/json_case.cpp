#include "engine/input/json_case.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <optional>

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
  ErrorList errors;
  WarningList warnings;

  void Error(const std::vector<std::string>& keys, std::string_view parameter,
             const std::string& message) {
    errors.Add(locator.ErrorAt(Pointer(keys), std::string(parameter), message));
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
      if (static_cast<std::int64_t>(start) + static_cast<std::int64_t>(values.size()) >
          spec->element_count()) {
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

bool IsJsonSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// Scanning helpers for text that the library has already validated.
void SkipSpace(std::string_view text, std::size_t& pos) {
  while (pos < text.size() && IsJsonSpace(text[pos])) ++pos;
}

void SkipString(std::string_view text, std::size_t& pos) {
  for (++pos; pos < text.size() && text[pos] != '"'; ++pos) {
    if (text[pos] == '\\') ++pos;
  }
  ++pos;
}

void SkipValue(std::string_view text, std::size_t& pos) {
  if (pos >= text.size()) return;
  if (text[pos] == '"') return SkipString(text, pos);
  if (text[pos] == '{' || text[pos] == '[') {
    int depth = 0;
    while (pos < text.size()) {
      const char c = text[pos];
      if (c == '"') {
        SkipString(text, pos);
        continue;
      }
      ++pos;
      if (c == '{' || c == '[') ++depth;
      if ((c == '}' || c == ']') && --depth == 0) return;
    }
    return;
  }
  while (pos < text.size() && !IsJsonSpace(text[pos]) && !std::strchr(",}]", text[pos])) ++pos;
}

// The cases of a JSON case file. A file of one case is parsed whole; the
// cases of {"cases": [...]} are parsed and checked one at a time, each with a
// position index of its own text, so that a file of 100,000 cases is read in
// the memory of one.
class JsonCaseReader {
 public:
  JsonCaseReader(std::string_view text, const std::string& file)
      : text_(text),
        file_(file),
        reader_{JsonPositionIndex({}, file), ErrorList(file), WarningList(file)} {
    CheckJsonDocument(text, file, &reader_.warnings);
    // The members of the top-level object: is it {"cases": [...]}?
    std::size_t pos = 0;
    SkipSpace(text, pos);
    bool has_cases = false, has_other = false;
    std::size_t cases_key = 0, cases_value = 0;
    if (pos < text.size() && text[pos] == '{') {
      ++pos;
      for (;;) {
        SkipSpace(text, pos);
        if (pos >= text.size() || text[pos] == '}') break;
        if (text[pos] == ',') {
          ++pos;
          SkipSpace(text, pos);
        }
        const std::size_t key_start = pos;
        SkipString(text, pos);
        const std::string_view quoted = text.substr(key_start, pos - key_start);
        const bool is_cases =
            quoted == "\"cases\"" || (quoted.find('\\') != std::string_view::npos &&
                                      nlohmann::ordered_json::parse(quoted) == "cases");
        SkipSpace(text, pos);
        ++pos;  // ':'
        SkipSpace(text, pos);
        if (is_cases) {
          if (!has_cases) cases_key = key_start;
          has_cases = true;
          cases_value = pos;  // a key given twice: the library keeps the later value
        } else {
          has_other = true;
        }
        SkipValue(text, pos);
      }
    }
    if (!has_cases) {
      // One case: the document whole.
      const json document = nlohmann::ordered_json::parse(text);
      reader_.locator = JsonPositionIndex(text, file);
      single_.emplace(reader_.ReadCase(document, {}));
      return;
    }
    pos = cases_value;
    std::size_t first = pos + 1;
    SkipSpace(text, first);
    if (has_other || text[pos] != '[' || text[first] == ']') {
      reader_.errors.Add({Severity::kError, PositionOfOffset(text, cases_key, file), "",
                          "a multi-case file is {\"cases\": [case, ...]} with no other key (at "
                          "/cases)"});
      return;
    }
    next_ = first;
    in_array_ = true;
  }

  bool Next(CaseRecord& out) {
    if (single_) {
      out.input = std::move(*single_);
      single_.reset();
      SetIos(out);
      return true;
    }
    if (!in_array_) return false;
    SkipSpace(text_, next_);
    if (next_ < text_.size() && text_[next_] == ',') {
      ++next_;
      SkipSpace(text_, next_);
    }
    if (next_ >= text_.size() || text_[next_] == ']') {
      in_array_ = false;
      return false;
    }
    const std::size_t begin = next_;
    SkipValue(text_, next_);
    const std::string_view element = text_.substr(begin, next_ - begin);
    const std::string index = std::to_string(index_++);
    reader_.locator = JsonPositionIndex(element, file_, "/cases/" + index, PositionAt(begin));
    out.input = reader_.ReadCase(nlohmann::ordered_json::parse(element), {"cases", index});
    SetIos(out);
    return true;
  }

  bool has_errors() const { return !reader_.errors.empty(); }

  std::vector<Diagnostic> Finish() {
    if (!reader_.errors.empty()) throw InputError(reader_.errors.Take());
    return reader_.warnings.Take();
  }

 private:
  static void SetIos(CaseRecord& out) {
    const model::PrintFlags& p = out.input.print;
    out.ios = {1, 1, p.MPRNTO, p.MPRNTB, p.MPNCHO, p.MPNCHB};
    out.positions = {};
  }

  // The position of `offset`, counted on from the last one asked for (the
  // cases come in order, so the file is counted through once).
  SourcePosition PositionAt(std::size_t offset) {
    for (; counted_ < offset; ++counted_) {
      if (text_[counted_] == '\n') {
        if (line_ < std::numeric_limits<int>::max()) ++line_;
        line_start_ = counted_ + 1;
      }
    }
    const std::size_t column = offset - line_start_ + 1;
    return {file_, line_,
            static_cast<int>(std::min<std::size_t>(column, std::numeric_limits<int>::max()))};
  }

  std::string_view text_;
  std::string file_;
  Reader reader_;
  std::optional<CaseInput> single_;
  bool in_array_ = false;
  std::size_t next_ = 0;  ///< offset of the next element of "cases"
  std::size_t index_ = 0;
  std::size_t counted_ = 0, line_start_ = 0;
  int line_ = 1;
};

bool IsJsonText(std::string_view text) {
  const size_t first = text.find_first_not_of(" \t\r\n");
  return first != std::string_view::npos && text[first] == '{';
}

// The cases of a deck or a JSON case file, chosen by content; every call
// under GuardReader.
class AnyCaseReader {
 public:
  AnyCaseReader(std::string_view text, const std::string& file) : file_(file) {
    GuardReader(file_, [&] {
      if (IsJsonText(text))
        json_.emplace(text, file);
      else
        deck_.emplace(text, file);
      return 0;
    });
  }
  bool Next(CaseRecord& out) {
    return GuardReader(file_, [&] { return json_ ? json_->Next(out) : deck_->Next(out); });
  }
  bool has_errors() const { return json_ ? json_->has_errors() : deck_->has_errors(); }
  std::vector<Diagnostic> Finish() {
    return GuardReader(file_, [&] { return json_ ? json_->Finish() : deck_->Finish(); });
  }

 private:
  std::string file_;
  std::optional<JsonCaseReader> json_;
  std::optional<DeckCaseReader> deck_;
};

JsonCases ReadJsonCasesUnguarded(std::string_view text, const std::string& file) {
  JsonCaseReader reader(text, file);
  JsonCases result;
  CaseRecord record;
  while (reader.Next(record)) result.cases.push_back(std::move(record.input));
  result.warnings = reader.Finish();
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

std::vector<CaseInput> ReadCasesFile(const std::filesystem::path& path,
                                     std::vector<Diagnostic>* warnings, std::vector<IosCard>* ios,
                                     std::uintmax_t max_bytes) {
  const std::string text = ReadTextFile(path, max_bytes);
  if (IsJsonText(text)) {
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

CaseFile::CaseFile(const std::filesystem::path& path, std::uintmax_t max_bytes)
    : text_(ReadTextFile(path, max_bytes)), file_(path.string()) {
  Check();
}

CaseFile::CaseFile(std::string text, std::string file)
    : text_(std::move(text)), file_(std::move(file)) {
  Check();
}

void CaseFile::Check() {
  AnyCaseReader reader(text_, file_);
  CaseRecord record;
  while (reader.Next(record)) {
    if (case_count_++ == 0) first_ = record;
  }
  warnings_ = reader.Finish();
}

void CaseFile::ForEach(const std::function<bool(std::size_t, const CaseRecord&)>& visit) const {
  if (case_count_ == 1) {
    visit(0, first_);
    return;
  }
  // Checked by the constructor: this reading finds no error.
  AnyCaseReader reader(text_, file_);
  CaseRecord record;
  for (std::size_t index = 0; reader.Next(record); ++index) {
    if (!visit(index, record)) return;
  }
}

std::optional<CaseInput> ReadCaseOfFile(const std::filesystem::path& path, std::size_t number,
                                        std::size_t* case_count, std::uintmax_t max_bytes) {
  const std::string text = ReadTextFile(path, max_bytes);
  AnyCaseReader reader(text, path.string());
  CaseRecord record;
  std::size_t read = 0;
  while (reader.Next(record)) {
    if (++read == number) {
      // The cases after it are not read: their errors are not this case's.
      if (reader.has_errors()) reader.Finish();  // throws them
      return std::move(record.input);
    }
  }
  reader.Finish();  // the errors of a file of fewer cases
  if (case_count) *case_count = read;
  return std::nullopt;
}

std::string IndentNested(std::string_view dumped, int levels) {
  const std::string indent(static_cast<std::size_t>(2 * levels), ' ');
  std::string out;
  out.reserve(dumped.size() + dumped.size() / 8);
  for (char c : dumped) {
    out += c;
    if (c == '\n') out += indent;
  }
  return out;
}

CasesJsonWriter::CasesJsonWriter(std::ostream& out, std::size_t case_count)
    : out_(out), case_count_(case_count) {}

void CasesJsonWriter::Write(const CaseInput& input) {
  // CasesToJson: one case is the object itself, several {"cases": [...]}.
  if (case_count_ == 1) {
    out_ << CaseToJson(input).dump(2);
  } else {
    out_ << (written_ == 0 ? "{\n  \"cases\": [\n    " : ",\n    ")
         << IndentNested(CaseToJson(input).dump(2), 2);
  }
  ++written_;
}

void CasesJsonWriter::Finish() {
  if (case_count_ == 1) {
    out_ << '\n';
  } else if (written_ == 0) {
    out_ << "{\n  \"cases\": []\n}\n";
  } else {
    out_ << "\n  ]\n}\n";
  }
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
