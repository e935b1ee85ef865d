// Positions and messages for bad input. Every error a reader reports names
// the file, the line and column (one-based, card columns for decks), the
// parameter and what is wrong, in the form compilers use:
//   deck.dat:12:3: error: XKPTT: unknown $DATA1 parameter (did you mean XKPT?)
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sssp::input {

struct SourcePosition {
  std::string file;
  int line = 0;    ///< one-based; 0 when unknown
  int column = 0;  ///< one-based card column; 0 when unknown
};

enum class Severity { kWarning, kError };

struct Diagnostic {
  Severity severity = Severity::kError;
  SourcePosition position;
  std::string parameter;  ///< e.g. "C2(3,6,3)"; empty when none applies
  std::string message;

  /// "file:line:column: error: PARAMETER: message".
  std::string Format() const;
};

/// Thrown by the readers for malformed input; carries every error found
/// (a reader stops at the first error that makes the rest unreadable).
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> errors);
  const std::vector<Diagnostic>& errors() const { return errors_; }

 private:
  std::vector<Diagnostic> errors_;
};

/// Runs a reader of `file`. An InputError passes through; any other exception
/// a library throws on hostile input (a filesystem error, a JSON type or range
/// error) becomes an InputError naming the file, so that no input ends in a
/// crash.
template <class Read>
auto GuardReader(const std::string& file, Read&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(
        {{Severity::kError, {file, 0, 0}, "", std::string("cannot read: ") + e.what()}});
  }
}

/// The most warnings a reader keeps for one file; the rest are only counted.
inline constexpr std::size_t kMaxWarningsPerFile = 100;

/// The warnings of one file: the first kMaxWarningsPerFile are kept, the rest
/// counted, so that a deck of millions of repeated assignments can neither
/// fill memory nor print millions of lines.
class WarningList {
 public:
  explicit WarningList(std::string file) : file_(std::move(file)) {}
  void Add(Diagnostic warning);
  std::size_t omitted() const { return omitted_; }
  /// The kept warnings, then "FILE: warning: ... and 3,969,912 more warnings"
  /// when some were omitted.
  std::vector<Diagnostic> Take();

 private:
  std::string file_;
  std::vector<Diagnostic> kept_;
  std::size_t omitted_ = 0;
};

/// The most errors a reader keeps for one file; the rest are only counted.
inline constexpr std::size_t kMaxErrorsPerFile = 100;

/// The errors of one file, kept as WarningList keeps warnings, so that a file
/// of 100,000 bad cases neither fills memory nor prints 100,000 lines.
class ErrorList {
 public:
  explicit ErrorList(std::string file) : file_(std::move(file)) {}
  void Add(Diagnostic error);
  bool empty() const { return kept_.empty(); }
  /// The kept errors, then "FILE: error: ... and 99,900 more errors" when
  /// some were omitted.
  std::vector<Diagnostic> Take();

 private:
  std::string file_;
  std::vector<Diagnostic> kept_;
  std::size_t omitted_ = 0;
};

/// 3969912 -> "3,969,912".
std::string GroupThousands(std::size_t n);

/// `text` safe to print on one line of a message: control bytes (a NUL, a
/// newline, DEL) and bytes that are not part of well-formed UTF-8 (a Latin-1
/// byte of a deck) are written as \xNN; other text, UTF-8 included, is kept.
/// Diagnostic::Format applies it to what it prints, because readers echo
/// input (a parameter name, a card) into their messages.
std::string EscapeForMessage(std::string_view text);

}  // namespace sssp::input
