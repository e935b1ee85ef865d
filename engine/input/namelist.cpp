#include "engine/input/namelist.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <system_error>

#include "engine/model/parameter_registry.h"
#include "engine/model/validation.h"

namespace sssp::input {
namespace {

using model::Block;
using model::ParameterRegistry;
using model::ParameterSpec;
using model::Scope;
using model::Use;

bool IsBlank(std::string_view text) {
  for (char c : text) {
    if (c != ' ' && c != '\t' && c != '\r') return false;
  }
  return true;
}

enum class TokenKind { kIdent, kNumber, kLParen, kRParen, kComma, kEquals, kStar, kEnd, kEof };

struct Token {
  TokenKind kind = TokenKind::kEof;
  std::string text;
  double number = 0.0;
  bool integral = false;  ///< digits only, no point or exponent
  // Where the token starts; a SourcePosition (which holds the file name) is
  // made only for what is kept or reported.
  int line = 0;
  int column = 0;
};

// Splits the data cards of one block into tokens. Card boundaries act as blanks.
class Lexer {
 public:
  Lexer(CardReader& cards, int line, size_t column0)
      : cards_(cards), line_(line), column0_(column0) {
    text_ = cards_.Peek();
  }

  Token Next() {
    for (;;) {
      while (column0_ < text_.size() && IsSpace(text_[column0_])) ++column0_;
      if (column0_ < text_.size()) break;
      // Next card: column 1 is unused (rule 1).
      cards_.Advance();
      if (cards_.AtEnd()) {
        Token eof;
        eof.kind = TokenKind::kEof;
        eof.line = line_;
        eof.column = static_cast<int>(text_.size()) + 1;
        return eof;
      }
      text_ = cards_.Peek();
      line_ = cards_.PeekLine();
      column0_ = 1;
      if (!text_.empty() && !IsSpace(text_[0])) column_one_.push_back({line_, text_[0]});
    }
    Token token;
    token.line = line_;
    token.column = static_cast<int>(column0_) + 1;
    const char c = text_[column0_];
    switch (c) {
      case '(':
        token.kind = TokenKind::kLParen;
        ++column0_;
        return token;
      case ')':
        token.kind = TokenKind::kRParen;
        ++column0_;
        return token;
      case ',':
        token.kind = TokenKind::kComma;
        ++column0_;
        return token;
      case '=':
        token.kind = TokenKind::kEquals;
        ++column0_;
        return token;
      case '*':
        token.kind = TokenKind::kStar;
        ++column0_;
        return token;
      case '$':
        token.kind = TokenKind::kEnd;
        ++column0_;
        if (text_.size() >= column0_ + 3 && model::UpperCase(text_.substr(column0_, 3)) == "END") {
          column0_ += 3;
        }
        return token;
      default:
        break;
    }
    if (std::isalpha(static_cast<unsigned char>(c))) {
      size_t end = column0_;
      while (end < text_.size() && std::isalnum(static_cast<unsigned char>(text_[end]))) ++end;
      token.kind = TokenKind::kIdent;
      token.text = model::UpperCase(text_.substr(column0_, end - column0_));
      column0_ = end;
      return token;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '+' || c == '-') {
      return LexNumber(token);
    }
    throw InputError({{Severity::kError, cards_.Position(token.line, token.column), "",
                       std::string("unexpected character '") + c + "' in NAMELIST input"}});
  }

  // The data cards whose column 1 held text (rule 1 says it is not read).
  struct ColumnOne {
    int line = 0;
    char text = ' ';  ///< what column 1 held
  };
  const std::vector<ColumnOne>& column_one() const { return column_one_; }
  int line() const { return line_; }

 private:
  static bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r'; }

  Token LexNumber(Token& token) {
    const std::string_view t = text_;
    size_t i = column0_;
    std::string digits;
    if (t[i] == '+' || t[i] == '-') digits += t[i++];
    size_t mantissa_digits = 0;
    bool point = false, exponent = false;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) {
      digits += t[i++];
      ++mantissa_digits;
    }
    if (i < t.size() && t[i] == '.') {
      point = true;
      digits += t[i++];
      while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) {
        digits += t[i++];
        ++mantissa_digits;
      }
    }
    bool ok = mantissa_digits > 0;
    if (ok && i < t.size() && std::strchr("EeDd", t[i])) {
      exponent = true;
      digits += 'e';
      ++i;
      if (i < t.size() && (t[i] == '+' || t[i] == '-')) digits += t[i++];
      size_t exponent_digits = 0;
      while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) {
        digits += t[i++];
        ++exponent_digits;
      }
      ok = exponent_digits > 0;
    }
    // A number ends at a separator; "1.2.3" or "5X" is not a number.
    if (ok && i < t.size() && !IsSpace(t[i]) && !std::strchr(",$*)", t[i])) ok = false;
    size_t end = i;
    while (!ok && end < t.size() && !IsSpace(t[end]) && !std::strchr(",$", t[end])) ++end;
    if (!ok) {
      throw InputError(
          {{Severity::kError, cards_.Position(token.line, token.column), "",
            "bad number '" + std::string(t.substr(column0_, std::max(end, i) - column0_)) + "'"}});
    }
    const char* first = digits.data() + (digits[0] == '+' ? 1 : 0);
    double value = 0.0;
    auto [ptr, ec] = std::from_chars(first, digits.data() + digits.size(), value);
    if (ec != std::errc() || !std::isfinite(value)) {
      throw InputError({{Severity::kError, cards_.Position(token.line, token.column), "",
                         "bad number '" + std::string(t.substr(column0_, i - column0_)) +
                             "' (outside the range of a double)"}});
    }
    (void)ptr;
    token.kind = TokenKind::kNumber;
    token.text = t.substr(column0_, i - column0_);
    token.number = value;
    token.integral = !point && !exponent;
    column0_ = i;
    return token;
  }

  CardReader& cards_;
  std::string_view text_;
  int line_;
  size_t column0_;
  std::vector<ColumnOne> column_one_;
};

[[noreturn]] void Fail(const SourcePosition& at, std::string parameter, std::string message) {
  throw InputError({{Severity::kError, at, std::move(parameter), std::move(message)}});
}

std::string Describe(const Token& token) {
  switch (token.kind) {
    case TokenKind::kIdent:
      return "name " + token.text;
    case TokenKind::kNumber:
      return "number " + token.text;
    case TokenKind::kLParen:
      return "'('";
    case TokenKind::kRParen:
      return "')'";
    case TokenKind::kComma:
      return "','";
    case TokenKind::kEquals:
      return "'='";
    case TokenKind::kStar:
      return "'*'";
    case TokenKind::kEnd:
      return "terminator '$'";
    case TokenKind::kEof:
      return "end of file";
  }
  return "?";
}

}  // namespace

CardReader::CardReader(std::string_view text, std::string file)
    : text_(text), file_(std::move(file)) {
  FindCard();
}

void CardReader::FindCard() {
  if (next_ >= text_.size()) {
    card_ = {};
    card_end_ = next_;
    return;
  }
  std::size_t end = text_.find('\n', next_);
  card_end_ = end == std::string_view::npos ? text_.size() : end + 1;
  if (end == std::string_view::npos) end = text_.size();
  card_ = text_.substr(next_, end - next_);
  if (!card_.empty() && card_.back() == '\r') card_.remove_suffix(1);
}

void CardReader::Advance() {
  if (AtEnd()) return;
  // Line numbers are ints in every position; a file of more lines (only
  // possible past the default size limit) is refused, not miscounted.
  if (line_ == std::numeric_limits<int>::max()) {
    throw InputError({{Severity::kError,
                       {file_, 0, 0},
                       "",
                       "has more than " + GroupThousands(std::numeric_limits<int>::max()) +
                           " lines; no deck is near that size"}});
  }
  next_ = card_end_;
  ++line_;
  FindCard();
}

std::int64_t CardReader::RemainingNonBlank() const {
  std::int64_t count = 0;
  std::size_t pos = next_;
  while (pos < text_.size()) {
    std::size_t end = text_.find('\n', pos);
    if (end == std::string_view::npos) end = text_.size();
    count += IsBlank(text_.substr(pos, end - pos)) ? 0 : 1;
    pos = end + 1;
  }
  return count;
}

NamelistBlock ReadNamelist(CardReader& cards, std::string_view expected_name,
                           std::string_view what) {
  while (!cards.AtEnd() && IsBlank(cards.Peek())) cards.Advance();
  if (cards.AtEnd()) {
    Fail(cards.Position(cards.PeekLine() - 1, 0), "",
         "end of file where $" + std::string(expected_name) + " (" + std::string(what) +
             ") was expected");
  }
  const std::string_view card = cards.Peek();
  const int line = cards.PeekLine();
  const size_t dollar = card.find_first_not_of(" \t");
  if (card[dollar] != '$') {
    Fail(cards.Position(line, static_cast<int>(dollar) + 1), "",
         "expected $" + std::string(expected_name) + " (" + std::string(what) + "), found '" +
             std::string(card.substr(dollar, 20)) + "'");
  }
  if (dollar != 1) {
    Fail(cards.Position(line, static_cast<int>(dollar) + 1), "",
         "the $ of a NAMELIST block name must be in card column 2 (manual §4 rule 2), found in "
         "column " +
             std::to_string(dollar + 1));
  }
  size_t name_end = 2;
  while (name_end < card.size() && std::isalnum(static_cast<unsigned char>(card[name_end]))) {
    ++name_end;
  }
  const std::string name = model::UpperCase(card.substr(2, name_end - 2));
  if (name != expected_name) {
    const bool known = name == "DATA1" || name == "DATA2" || name == "DATA3";
    Fail(cards.Position(line, 2), "",
         (known ? "block out of order: expected $" : "unknown block: expected $") +
             std::string(expected_name) + " (" + std::string(what) + "), found $" + name +
             " (deck order: IOS, TITLES, $DATA3 orbiter, TITLES, $DATA3 booster, $DATA2, "
             "$DATA1; JO/JB = 0 omit a stage's TITLES and $DATA3)");
  }
  NamelistBlock block;
  block.name = name;
  block.position = cards.Position(line, 2);

  Lexer lexer(cards, line, name_end);
  auto where = [&](const Token& t) { return cards.Position(t.line, t.column); };
  auto place = [](const Token& t) { return CardPlace{t.line, t.column}; };
  try {
    Token token = lexer.Next();
    for (;;) {
      if (token.kind == TokenKind::kEnd) break;
      if (token.kind == TokenKind::kEof) {
        Fail(where(token), "",
             "missing terminator ($ or $END) for $" + name + " opened at line " +
                 std::to_string(line));
      }
      if (token.kind != TokenKind::kIdent) {
        Fail(where(token), "", "expected a parameter name, found " + Describe(token));
      }
      NamelistAssignment assignment;
      assignment.name = token.text;
      assignment.place = place(token);
      token = lexer.Next();
      if (token.kind == TokenKind::kLParen) {
        assignment.has_subscripts = true;
        for (;;) {
          token = lexer.Next();
          if (token.kind != TokenKind::kNumber || !token.integral) {
            Fail(where(token), assignment.name,
                 "expected a whole-number subscript, found " + Describe(token));
          }
          assignment.subscripts.push_back(
              static_cast<int>(std::max(-1e9, std::min(1e9, token.number))));
          assignment.subscript_places.push_back(place(token));
          token = lexer.Next();
          if (token.kind == TokenKind::kRParen) break;
          if (token.kind != TokenKind::kComma) {
            Fail(where(token), assignment.name, "expected ',' or ')' in the subscripts");
          }
        }
        token = lexer.Next();
      }
      if (token.kind != TokenKind::kEquals) {
        Fail(where(token), assignment.name,
             "expected '=' after the name, found " + Describe(token));
      }
      token = lexer.Next();
      // Value list: items separated by commas or blanks, up to the next name or terminator.
      while (token.kind == TokenKind::kNumber) {
        NamelistItem item;
        item.place = place(token);
        Token number = token;
        token = lexer.Next();
        if (token.kind == TokenKind::kStar) {
          if (!number.integral || number.number < 1) {
            Fail(where(number), assignment.name,
                 "a repeat count before '*' must be a positive whole number, found " + number.text);
          }
          if (number.number > static_cast<double>(kMaxRepeatCount)) {
            Fail(where(number), assignment.name,
                 "the repeat count " + number.text + " is more than " +
                     GroupThousands(static_cast<std::size_t>(kMaxRepeatCount)) +
                     " (no array has anywhere near that many elements)");
          }
          // A whole number of at most 10 digits: the double holds it exactly.
          item.repeat = static_cast<std::int64_t>(number.number);
          token = lexer.Next();
          if (token.kind == TokenKind::kNumber) {
            item.value = token.number;
            token = lexer.Next();
          }
        } else {
          item.value = number.number;
        }
        assignment.items.push_back(item);
        if (token.kind == TokenKind::kComma) token = lexer.Next();
      }
      if (assignment.items.empty()) {
        Fail(where(token), assignment.name, "expected a value after '=', found " + Describe(token));
      }
      if (token.kind == TokenKind::kLParen || token.kind == TokenKind::kEquals ||
          token.kind == TokenKind::kRParen || token.kind == TokenKind::kStar) {
        Fail(where(token), assignment.name, "unexpected " + Describe(token) + " after the values");
      }
      block.assignments.push_back(std::move(assignment));
    }
  } catch (const InputError& error) {
    // Text in column 1 is not read (rule 1): say so where it explains the error.
    std::vector<Diagnostic> errors = error.errors();
    for (const Lexer::ColumnOne& at : lexer.column_one()) {
      if (at.line == errors.front().position.line) {
        errors.front().message += " (card column 1 is not read, manual §4 rule 1: '" +
                                  std::string(1, at.text) + "' was skipped)";
      }
    }
    throw InputError(std::move(errors));
  }
  for (const Lexer::ColumnOne& at : lexer.column_one()) {
    block.warnings.push_back({Severity::kWarning, cards.Position(at.line, 1), "",
                              "card column 1 is not read (manual §4 rule 1): '" +
                                  std::string(1, at.text) + "' is skipped"});
  }
  // The rest of the terminator's card is not read (rule 6).
  cards.Advance();
  return block;
}

void ApplyNamelist(const NamelistBlock& block, Scope scope, model::ParameterSet& set,
                   ElementPositions& positions, WarningList& warnings,
                   std::vector<Diagnostic>& errors) {
  const ParameterRegistry& registry = ParameterRegistry::Get();
  const Block kind = set.block();
  for (const Diagnostic& w : block.warnings) warnings.Add(w);
  if (positions.file != block.position.file) positions.file = block.position.file;
  std::vector<char> set_here(static_cast<size_t>(registry.StorageSize(kind)), 0);
  for (const NamelistAssignment& a : block.assignments) {
    const ParameterSpec* spec = registry.Find(kind, a.name);
    if (!spec) {
      std::string message = "unknown $" + std::string(model::BlockName(kind)) + " parameter";
      if (auto other = registry.BlockOf(a.name)) {
        message += " (it is a $" + std::string(model::BlockName(*other)) +
                   " parameter: move it to that block)";
      } else {
        message += " (did you mean " + registry.Nearest(kind, a.name) + "?)";
      }
      errors.push_back({Severity::kError, block.At(a.place), a.name, message});
      continue;
    }
    if (spec->use == Use::kInternal) {
      errors.push_back(
          {Severity::kError, block.At(a.place), std::string(spec->name),
           "not available to user (manual: \"" + std::string(spec->description) + "\")"});
      continue;
    }
    int start = 0;
    if (a.has_subscripts) {
      if (spec->is_scalar()) {
        errors.push_back({Severity::kError, block.At(a.place), std::string(spec->name),
                          std::string(spec->name) + " is not an array and takes no subscript"});
        continue;
      }
      if (a.subscripts.size() != spec->extents.size()) {
        errors.push_back({Severity::kError, block.At(a.place), std::string(spec->name),
                          std::to_string(a.subscripts.size()) + " subscript(s) given; " +
                              spec->DeclaredName() + " takes " +
                              std::to_string(spec->extents.size()) + " (" +
                              std::string(spec->subscripts) + ")"});
        continue;
      }
      bool inside = true;
      for (size_t i = 0; i < a.subscripts.size(); ++i) {
        if (a.subscripts[i] < 1 || a.subscripts[i] > spec->extents[i]) {
          errors.push_back(
              {Severity::kError, block.At(a.subscript_places[i]), std::string(spec->name),
               "subscript " + std::to_string(a.subscripts[i]) + " outside the dimension " +
                   spec->DeclaredName() + " (manual dimension limit)"});
          inside = false;
          break;
        }
      }
      if (!inside) continue;
      start = *spec->FlatIndex(a.subscripts);
    }
    // Counted in 64 bits (an int overflowed after 2,148 items of 1000000*1.
    // and let the fill write past the array), and held below a ceiling that
    // no sum of counts of at most kMaxRepeatCount can step over.
    constexpr std::int64_t kCountCeiling = std::numeric_limits<std::int64_t>::max() / 2;
    std::int64_t count = 0;
    for (const NamelistItem& item : a.items) count = std::min(count + item.repeat, kCountCeiling);
    const std::string first_name = spec->ElementName(start);
    if (start + count > spec->element_count()) {
      std::int64_t seen = 0;
      CardPlace at = a.place;
      for (const NamelistItem& item : a.items) {
        if (start + seen + item.repeat > spec->element_count()) {
          at = item.place;
          break;
        }
        seen += item.repeat;
      }
      errors.push_back({Severity::kError, block.At(at), first_name,
                        std::to_string(count) + " values from " + first_name +
                            " run past the end of " + spec->DeclaredName()});
      continue;
    }
    int flat = start;
    for (const NamelistItem& item : a.items) {
      for (std::int64_t r = 0; r < item.repeat; ++r, ++flat) {
        if (!item.value) continue;
        const size_t slot = static_cast<size_t>(spec->offset + flat);
        // The element's name only where a message needs it.
        auto element = [&] { return spec->ElementName(flat); };
        if (set_here[slot]) {
          warnings.Add({Severity::kWarning, block.At(item.place), element(),
                        "set twice in this $" + block.name + " block (first at line " +
                            std::to_string(positions.by_offset.at(static_cast<int>(slot)).line) +
                            "); the later value is kept"});
        }
        if (spec->ElementUse(flat) == Use::kInternal) {
          errors.push_back(
              {Severity::kError, block.At(item.place), element(), "not available to user"});
          continue;
        }
        if (std::string advice = model::InputAdvice(*spec, flat, scope); !advice.empty()) {
          warnings.Add({Severity::kWarning, block.At(item.place), element(), advice});
        }
        set.Set(*spec, flat, *item.value);
        set_here[slot] = 1;
        positions.by_offset[static_cast<int>(slot)] = item.place;
      }
    }
  }
}

std::string FormatCardNumber(double value) {
  // Shortest text that reads back to the same double: fixed notation for
  // ordinary magnitudes, E notation for the very large and very small.
  char buffer[64];
  const double magnitude = std::fabs(value);
  const bool fixed = magnitude == 0.0 || (magnitude >= 1e-5 && magnitude < 1e15);
  auto result =
      fixed ? std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed)
            : std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::scientific);
  std::string text(buffer, result.ptr);
  size_t e = text.find('e');
  std::string mantissa = e == std::string::npos ? text : text.substr(0, e);
  std::string exponent = e == std::string::npos ? "" : text.substr(e + 1);
  if (mantissa.find('.') == std::string::npos) mantissa += '.';
  if (exponent.empty()) return mantissa;
  if (exponent[0] != '-' && exponent[0] != '+') exponent = "+" + exponent;
  return mantissa + "E" + exponent;
}

}  // namespace sssp::input
