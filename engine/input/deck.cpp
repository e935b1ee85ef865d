#include "engine/input/deck.h"

#include <cctype>
#include <fstream>
#include <sstream>

#include "engine/input/namelist.h"
#include "engine/model/validation.h"

namespace sssp::input {
namespace {

using model::Block;
using model::CaseInput;
using model::ParameterRegistry;
using model::ParameterSet;
using model::ParameterSpec;
using model::Scope;

bool IsBlankText(std::string_view text) {
  return text.find_first_not_of(" \t\r") == std::string_view::npos;
}

// IOS card, format 6I2: six right-justified two-column integer fields.
IosCard ReadIos(CardReader& cards, WarningList& warnings) {
  const std::string card(cards.Peek());
  const int line = cards.PeekLine();
  cards.Advance();
  static constexpr const char* kNames[6] = {"JO", "JB", "MPRNTO", "MPRNTB", "MPNCHO", "MPNCHB"};
  int values[6] = {0, 0, 0, 0, 0, 0};
  auto valid = [](int field, int v) { return field < 2 ? (v >= 0 && v <= 2) : (v == 0 || v == 1); };
  bool strict_ok = true;
  for (int f = 0; f < 6 && strict_ok; ++f) {
    std::string field = card.size() > static_cast<size_t>(2 * f)
                            ? card.substr(static_cast<size_t>(2 * f), 2)
                            : std::string();
    // Fortran I-format reads blanks in a numeric field as zeros.
    int v = 0;
    bool digits = true;
    for (char c : field) {
      if (c == ' ') {
        v = v * 10;
      } else if (std::isdigit(static_cast<unsigned char>(c))) {
        v = v * 10 + (c - '0');
      } else {
        digits = false;
      }
    }
    if (!digits || !valid(f, v)) strict_ok = false;
    values[f] = v;
  }
  if (!strict_ok) {
    // A card such as "1 1 1 1 0 0" written from column 1: read it free-form.
    std::istringstream in(card);
    std::vector<std::string> tokens;
    for (std::string t; in >> t;) tokens.push_back(t);
    bool free_ok = tokens.size() >= 2 && tokens.size() <= 6;
    for (size_t f = 0; free_ok && f < tokens.size(); ++f) {
      free_ok = tokens[f].size() == 1 && std::isdigit(static_cast<unsigned char>(tokens[f][0])) &&
                valid(static_cast<int>(f), tokens[f][0] - '0');
      if (free_ok) values[f] = tokens[f][0] - '0';
    }
    for (size_t f = tokens.size(); free_ok && f < 6; ++f) values[f] = 0;
    if (!free_ok) {
      throw InputError({{Severity::kError, cards.Position(line, 1), "IOS",
                         "the IOS card must hold JO, JB (0, 1 or 2) and MPRNTO, MPRNTB, MPNCHO, "
                         "MPNCHB (0 or 1) in format 6I2, e.g. ' 1 1 1 1 0 0'; found '" +
                             card + "'"}});
    }
    warnings.Add({Severity::kWarning, cards.Position(line, 1), "IOS",
                  "the flags are not right-justified in 2-column fields (6I2); read "
                  "free-form as " +
                      [&] {
                        std::string s;
                        for (int f = 0; f < 6; ++f)
                          s += std::string(kNames[f]) + "=" + std::to_string(values[f]) + " ";
                        return s.substr(0, s.size() - 1);
                      }()});
  } else if (card.size() > 12 && !IsBlankText(std::string_view(card).substr(12))) {
    warnings.Add({Severity::kWarning, cards.Position(line, 13), "IOS",
                  "text after column 12 of the IOS card is ignored"});
  }
  return {values[0], values[1], values[2], values[3], values[4], values[5]};
}

// TITLES card: columns 2-60 are the run title.
std::string ReadTitle(CardReader& cards, std::string_view stage) {
  if (cards.AtEnd()) {
    throw InputError({{Severity::kError, cards.Position(cards.PeekLine() - 1, 0), "TITLES",
                       "end of file where the TITLES card before the " + std::string(stage) +
                           " $DATA3 block was expected"}});
  }
  const std::string card(cards.Peek());
  const size_t first = card.find_first_not_of(' ');
  if (first == 1 && card.size() > 1 && card[1] == '$') {
    const std::string block = card.substr(1, card.find_first_of(" ,", 1) - 1);
    std::string message = block == "$DATA3"
                              ? "a TITLES card (or a blank card) must precede the " +
                                    std::string(stage) + " $DATA3 block (manual §4.1.3)"
                              : "block out of order: expected the TITLES card and $DATA3 (" +
                                    std::string(stage) + " weight/volume data), found " + block +
                                    " (the IOS card's " + (stage == "orbiter" ? "JO" : "JB") +
                                    " says " + std::string(stage) + " data follows; 0 omits it)";
    throw InputError(
        {{Severity::kError, cards.Position(cards.PeekLine(), 2), "TITLES", std::move(message)}});
  }
  std::string title = card.size() > 1 ? card.substr(1, 59) : std::string();
  while (!title.empty() && (title.back() == ' ' || title.back() == '\t')) title.pop_back();
  // A card holds the characters of the card code, which are printable ASCII;
  // so does a JSON case's title. A byte outside it (a Latin-1 letter from an
  // editor, a control byte) is refused here, where it can be positioned,
  // rather than carried into output that must be UTF-8 and read back.
  for (size_t i = 0; i < title.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(title[i]);
    if (c < 0x20 || c > 0x7E) {
      static constexpr char kHex[] = "0123456789ABCDEF";
      const std::string byte = {'0', 'x', kHex[c >> 4], kHex[c & 0xF]};
      throw InputError(
          {{Severity::kError, cards.Position(cards.PeekLine(), static_cast<int>(i) + 2), "TITLES",
            "card column " + std::to_string(i + 2) + " holds the byte " + byte +
                ", which is not a printable ASCII character; a TITLES card holds "
                "letters, digits, blanks and punctuation of the card code (write "
                "the title in ASCII)"}});
    }
  }
  cards.Advance();
  return title;
}

// Reports the value problems of one case at the position each value came from.
void ReportValueProblems(const CaseInput& input, const std::array<ElementPositions, 4>& positions,
                         const CasePositions& blocks, std::vector<Diagnostic>& errors) {
  for (const model::ValueProblem& p : model::ValidateCase(input)) {
    const size_t scope = static_cast<size_t>(p.scope);
    const size_t slot = static_cast<size_t>(p.spec->offset + p.flat_index);
    SourcePosition at;
    if (const std::optional<SourcePosition> given = positions[scope].At(slot)) {
      at = *given;
    } else {
      switch (p.scope) {
        case Scope::kOrbiter:
          at = blocks.orbiter;
          break;
        case Scope::kBooster:
          at = blocks.booster;
          break;
        case Scope::kSynthesis:
          at = blocks.synthesis;
          break;
        case Scope::kTrajectory:
          at = blocks.trajectory;
          break;
      }
    }
    errors.push_back({Severity::kError, at, p.spec->ElementName(p.flat_index), p.message});
  }
}

}  // namespace

struct DeckCaseReader::State {
  State(std::string_view text, std::string file_name)
      : file(std::move(file_name)), cards(text, file), warnings(file), kept_errors(file) {}

  std::string file;
  CardReader cards;
  WarningList warnings;
  std::vector<Diagnostic> errors;  ///< of the case being read
  ErrorList kept_errors;           ///< of every case read (bounded)
  CaseInput current;               ///< the case last read: the next one starts from it
  std::string title;               ///< the last TITLES card read (a case with JO = JB = 0 keeps it)
  bool done = false;

  // Reads one case into `current`; true when another follows (MULT=1).
  bool ReadCase(CaseRecord& out) {
    const ParameterSpec& mult = *ParameterRegistry::Get().Find(Block::kData1, "MULT");
    CasePositions where;
    where.ios = cards.Position(cards.PeekLine(), 1);
    IosCard ios = ReadIos(cards, warnings);
    std::array<ElementPositions, 4> positions;
    auto read_block = [&](Scope scope, const char* name, const char* what) {
      NamelistBlock block = ReadNamelist(cards, name, what);
      const size_t slot = static_cast<size_t>(scope);
      ApplyNamelist(block, scope, model::ScopeSet(current, scope), positions[slot], warnings,
                    errors);
      return block.position;
    };
    // A stage's TITLES card and $DATA3 block, present unless its flag is 0.
    auto read_stage = [&](int flag, Scope scope, const char* stage, const char* what) {
      if (flag == 0) return where.ios;
      title = ReadTitle(cards, stage);
      if (flag == 1) model::ScopeSet(current, scope).ResetToDefaults();
      return read_block(scope, "DATA3", what);
    };
    where.orbiter = read_stage(ios.JO, Scope::kOrbiter, "orbiter", "orbiter weight/volume data");
    where.booster = read_stage(ios.JB, Scope::kBooster, "booster", "booster weight/volume data");
    where.synthesis = read_block(Scope::kSynthesis, "DATA2", "synthesis data");
    where.trajectory = read_block(Scope::kTrajectory, "DATA1", "GTSM trajectory data");
    // MULT asks for one more case and is reset to zero (manual §4.2.3.1).
    const double mult_value = current.trajectory.Get(mult, 0);
    current.trajectory.Set(mult, 0, 0.0);
    if (mult_value != 0.0 && mult_value != 1.0) {
      const std::optional<SourcePosition> given =
          positions[static_cast<size_t>(Scope::kTrajectory)].At(static_cast<size_t>(mult.offset));
      errors.push_back({Severity::kError, given ? *given : where.trajectory, "MULT",
                        "MULT must be 0 (last case) or 1 (another case follows)"});
    }
    current.title = title;
    current.print = {ios.MPRNTO, ios.MPRNTB, ios.MPNCHO, ios.MPNCHB};
    ReportValueProblems(current, positions, where, errors);
    KeepErrors();
    // A copy: the next case starts from this one's values.
    out.input = current;
    out.ios = ios;
    out.positions = where;
    return mult_value == 1.0;
  }

  void KeepErrors() {
    for (Diagnostic& d : errors) kept_errors.Add(std::move(d));
    errors.clear();
  }
};

DeckCaseReader::DeckCaseReader(std::string_view text, std::string file)
    : state_(std::make_unique<State>(text, std::move(file))) {
  if (state_->cards.RemainingNonBlank() == 0) {
    throw InputError({{Severity::kError, state_->cards.Position(1, 1), "IOS",
                       "the deck is empty: it must start with the IOS card"}});
  }
}

DeckCaseReader::~DeckCaseReader() = default;

bool DeckCaseReader::Next(CaseRecord& out) {
  State& s = *state_;
  if (s.done) return false;
  // A syntax error ends the reading; report it after the errors already found.
  try {
    if (s.cards.AtEnd()) {
      s.kept_errors.Add({Severity::kError, s.cards.Position(s.cards.PeekLine() - 1, 0), "IOS",
                         "MULT=1 asked for another case but the deck ends before its IOS card"});
      s.done = true;
      return false;
    }
    s.done = !s.ReadCase(out);
    return true;
  } catch (const InputError& syntax) {
    s.done = true;
    s.KeepErrors();
    std::vector<Diagnostic> errors = s.kept_errors.Take();
    errors.insert(errors.end(), syntax.errors().begin(), syntax.errors().end());
    throw InputError(std::move(errors));
  }
}

bool DeckCaseReader::has_errors() const { return !state_->kept_errors.empty(); }

std::vector<Diagnostic> DeckCaseReader::Finish() {
  State& s = *state_;
  if (const std::int64_t rest = s.cards.RemainingNonBlank(); rest > 0) {
    s.warnings.Add({Severity::kWarning, s.cards.Position(s.cards.PeekLine(), 1), "MULT",
                    std::to_string(rest) +
                        " non-blank card(s) after the last case are ignored (the last "
                        "case's $DATA1 has MULT=0)"});
  }
  if (!s.kept_errors.empty()) throw InputError(s.kept_errors.Take());
  return s.warnings.Take();
}

namespace {

Deck ReadDeckUnguarded(std::string_view text, const std::string& file) {
  Deck deck;
  deck.file = file;
  DeckCaseReader reader(text, file);
  CaseRecord record;
  while (reader.Next(record)) {
    deck.cases.push_back(std::move(record.input));
    deck.ios.push_back(record.ios);
    deck.positions.push_back(record.positions);
  }
  deck.warnings = reader.Finish();
  return deck;
}

}  // namespace

Deck ReadDeck(std::string_view text, const std::string& file) {
  return GuardReader(file, [&] { return ReadDeckUnguarded(text, file); });
}

std::string DescribeBytes(std::uintmax_t bytes) {
  constexpr std::uintmax_t kMiB = std::uintmax_t{1} << 20;
  if (bytes < kMiB) return std::to_string(bytes) + " bytes";
  std::ostringstream out;
  out << static_cast<double>(bytes) / static_cast<double>(kMiB) << " MiB";
  return out.str();
}

std::string ReadTextFile(const std::filesystem::path& path, std::uintmax_t max_bytes) {
  const auto fail = [&](const std::string& why) -> std::string {
    throw InputError({{Severity::kError, {path.string(), 0, 0}, "", why}});
  };
  // status() follows symbolic links; a loop or a dangling link is an error code.
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (error) return fail("cannot open the file: " + error.message());
  if (std::filesystem::is_directory(status)) return fail("is a directory, not a file");
  if (!std::filesystem::is_regular_file(status)) {
    return fail("is not a regular file (a device, pipe or socket); give a file");
  }
  const auto too_large = [&] {
    return fail("is larger than the limit of " + DescribeBytes(max_bytes) +
                " for an input file (--max-file-mib raises it)");
  };
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (!error && size > max_bytes) return too_large();
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail("cannot open the file");
  // Read at most one byte past the limit: a file that grows while it is read
  // is still bounded.
  std::string content;
  content.resize(static_cast<std::size_t>(std::min<std::uintmax_t>(size, max_bytes)) + 1);
  std::size_t have = 0;
  while (in) {
    if (have == content.size()) {
      if (have > max_bytes) break;
      content.resize(
          std::min<std::size_t>(content.size() * 2, static_cast<std::size_t>(max_bytes) + 1));
    }
    in.read(content.data() + have, static_cast<std::streamsize>(content.size() - have));
    have += static_cast<std::size_t>(in.gcount());
  }
  if (have > max_bytes) return too_large();
  if (in.bad()) return fail("cannot read the file");
  content.resize(have);
  return content;
}

Deck ReadDeckFile(const std::filesystem::path& path, std::uintmax_t max_bytes) {
  return ReadDeck(ReadTextFile(path, max_bytes), path.string());
}

std::string WriteNamelistBlock(const ParameterSet& set, const ParameterSet& base) {
  std::vector<std::string> items;
  for (const ParameterSpec& spec : ParameterRegistry::Get().Parameters(set.block())) {
    const auto values = set.Values(spec);
    for (const model::ElementRun& run : model::ChangedRuns(set, base, spec)) {
      std::string item = spec.ElementName(run.first) + "=";
      for (int j = run.first; j < run.end;) {
        int k = j;
        while (k < run.end && values[static_cast<size_t>(k)] == values[static_cast<size_t>(j)]) ++k;
        const std::string number = FormatCardNumber(values[static_cast<size_t>(j)]);
        item += (k - j > 1 ? std::to_string(k - j) + "*" : "") + number + ",";
        j = k;
      }
      items.push_back(std::move(item));
    }
  }
  // Cards of at most 72 columns; column 1 blank; a long item is split after a comma.
  std::string out;
  std::string card = " ";
  auto flush = [&] {
    if (card.size() > 1) out += card + "\n";
    card = " ";
  };
  for (const std::string& item : items) {
    if (card.size() + 1 + item.size() <= 72) {
      card += (card.size() > 1 ? " " : "") + item;
      continue;
    }
    flush();
    size_t pos = 0;
    while (item.size() - pos > 71) {
      size_t cut = item.rfind(',', pos + 70);
      if (cut == std::string::npos || cut < pos) cut = pos + 70;  // cannot happen: values are short
      card += item.substr(pos, cut + 1 - pos);
      flush();
      pos = cut + 1;
    }
    card += item.substr(pos);
  }
  flush();
  return out;
}

std::string DeckWriter::Write(const CaseInput& now, bool last) {
  static const CaseInput defaults;
  const CaseInput* previous = previous_ ? &*previous_ : nullptr;
  const ParameterSpec& mult = *ParameterRegistry::Get().Find(Block::kData1, "MULT");
  std::string out;
  int jo = 1, jb = 1;
  if (previous) {
    jo = now.orbiter == previous->orbiter ? 0 : 2;
    jb = now.booster == previous->booster ? 0 : 2;
    // The title kept is the last TITLES card read: read a booster card when it changes.
    if (now.title != previous->title && jb == 0) jb = 2;
  }
  char ios[32];
  std::snprintf(ios, sizeof ios, "%2d%2d%2d%2d%2d%2d\n", jo, jb, now.print.MPRNTO, now.print.MPRNTB,
                now.print.MPNCHO, now.print.MPNCHB);
  out += ios;
  auto stage = [&](int flag, const ParameterSet& set, const ParameterSet& before) {
    if (flag == 0) return;
    out += " " + now.title + "\n $DATA3\n";
    out += WriteNamelistBlock(set, flag == 1 ? defaults.orbiter : before);
    out += " $END\n";
  };
  stage(jo, now.orbiter, previous ? previous->orbiter : defaults.orbiter);
  stage(jb, now.booster, previous ? previous->booster : defaults.booster);
  out += " $DATA2\n";
  out += WriteNamelistBlock(now.synthesis, previous ? previous->synthesis : defaults.synthesis);
  out += " $END\n $DATA1\n";
  ParameterSet trajectory = now.trajectory;
  const ParameterSet& base = previous ? previous->trajectory : defaults.trajectory;
  if (!last) trajectory.Set(mult, 0, 1.0);
  out += WriteNamelistBlock(trajectory, base);
  out += " $END\n";
  previous_ = now;
  return out;
}

std::string WriteDeck(const std::vector<CaseInput>& cases) {
  std::string out;
  DeckWriter writer;
  for (size_t c = 0; c < cases.size(); ++c) out += writer.Write(cases[c], c + 1 == cases.size());
  return out;
}

}  // namespace sssp::input
