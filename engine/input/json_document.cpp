#include "engine/input/json_document.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "engine/input/json_positions.h"

namespace sssp::input {
namespace {

[[noreturn]] void Fail(std::string_view text, std::size_t offset, const std::string& file,
                       const std::string& message) {
  throw InputError({{Severity::kError, PositionOfOffset(text, offset, file), "", message}});
}

bool IsNumberChar(char c) {
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
}

// One open array or object of the scan.
struct Frame {
  bool object = false;
  bool expect_key = false;  ///< an object's next string is a key
  std::size_t index = 0;    ///< an array's element being scanned
  std::string key;          ///< an object's member being scanned
  /// The keys of an object so far, with the line and column of each. Only
  /// the open objects are held: a multi-case file's cases one at a time.
  std::unordered_map<std::string, std::pair<int, int>> keys;
};

// The text of a JSON string (with its quotes) as the library reads it.
std::string KeyText(std::string_view quoted) {
  const std::string_view raw = quoted.substr(1, quoted.size() - 2);
  if (raw.find('\\') == std::string_view::npos) return std::string(raw);
  try {
    return nlohmann::ordered_json::parse(quoted).get<std::string>();
  } catch (const std::exception&) {
    return std::string(raw);  // not well-formed: the parse that follows says where
  }
}

std::string PointerOf(const std::vector<Frame>& stack, const std::string& key) {
  std::string out;
  for (std::size_t i = 0; i + 1 < stack.size(); ++i) {
    out += "/" + (stack[i].object ? stack[i].key : std::to_string(stack[i].index));
  }
  return out + "/" + key;
}

// One pass over the text outside strings: the nesting depth, each number's
// range and each object's keys. Anything else malformed is left to the
// parser, which positions it.
void ScanDocument(std::string_view text, const std::string& file, WarningList* duplicate_keys) {
  std::vector<Frame> stack;
  bool in_string = false;
  std::size_t string_start = 0;
  bool string_is_key = false;
  // The line and column of text[i], kept as the scan goes (PositionOfOffset
  // per key would make a file of many keys quadratic).
  int line = 1;
  std::size_t line_start = 0;
  int key_line = 0, key_column = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      if (line < std::numeric_limits<int>::max()) ++line;
      line_start = i + 1;
    }
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
        if (string_is_key && !stack.empty()) {
          Frame& frame = stack.back();
          std::string key = KeyText(text.substr(string_start, i + 1 - string_start));
          const auto [first, inserted] =
              frame.keys.try_emplace(key, std::pair<int, int>{key_line, key_column});
          if (!inserted) {
            const std::string message = "the key is given twice in this object (first at line " +
                                        std::to_string(first->second.first) + ", column " +
                                        std::to_string(first->second.second) + ")";
            const std::string at = " (at " + PointerOf(stack, key) + ")";
            const SourcePosition position{file, key_line, key_column};
            if (!duplicate_keys) {
              throw InputError(
                  {{Severity::kError, position, key, message + "; give each key once" + at}});
            }
            duplicate_keys->Add(
                {Severity::kWarning, position, key, message + "; the later value is kept" + at});
          }
          frame.key = std::move(key);
        }
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
      string_start = i;
      string_is_key = !stack.empty() && stack.back().object && stack.back().expect_key;
      if (string_is_key) {
        stack.back().expect_key = false;
        key_line = line;
        const std::size_t column = i - line_start + 1;
        key_column = column > static_cast<std::size_t>(std::numeric_limits<int>::max())
                         ? std::numeric_limits<int>::max()
                         : static_cast<int>(column);
      }
    } else if (c == '[' || c == '{') {
      if (static_cast<int>(stack.size()) + 1 > kMaxJsonDepth) {
        Fail(text, i, file,
             "arrays and objects nest deeper than " + std::to_string(kMaxJsonDepth) +
                 " levels; no input format needs more than a few");
      }
      Frame frame;
      frame.object = c == '{';
      frame.expect_key = frame.object;
      stack.push_back(std::move(frame));
    } else if (c == ']' || c == '}') {
      if (!stack.empty()) stack.pop_back();
    } else if (c == ',') {
      if (!stack.empty()) {
        if (stack.back().object)
          stack.back().expect_key = true;
        else
          ++stack.back().index;
      }
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      std::size_t end = i;
      while (end < text.size() && IsNumberChar(text[end])) ++end;
      const std::string token(text.substr(i, end - i));
      errno = 0;
      char* parsed_end = nullptr;
      const double value = std::strtod(token.c_str(), &parsed_end);
      if (parsed_end != token.c_str() && !std::isfinite(value)) {
        Fail(text, i, file,
             "the number " + (token.size() > 40 ? token.substr(0, 40) + "..." : token) +
                 " is outside the range of a double (about 1.8e308)");
      }
      i = end - 1;
    }
  }
}

// "[json.exception.parse_error.101] parse error at line 1, column 5: syntax
// error ..." -> "syntax error ...": the position is ours.
std::string LibraryMessage(const std::string& what) {
  std::string message = what;
  if (auto p = message.find("] "); p != message.npos) message = message.substr(p + 2);
  if (auto p = message.find(", column "); p != message.npos) {
    if (auto colon = message.find(": ", p); colon != message.npos)
      message = message.substr(colon + 2);
  }
  return message;
}

}  // namespace

nlohmann::ordered_json ParseJsonDocument(std::string_view text, const std::string& file,
                                         WarningList* duplicate_keys) {
  ScanDocument(text, file, duplicate_keys);
  try {
    return nlohmann::ordered_json::parse(text.begin(), text.end());
  } catch (const nlohmann::ordered_json::parse_error& e) {
    // byte is one past the offending character.
    Fail(text, e.byte > 0 ? e.byte - 1 : 0, file, "malformed JSON: " + LibraryMessage(e.what()));
  } catch (const nlohmann::ordered_json::exception& e) {
    Fail(text, 0, file, "malformed JSON: " + LibraryMessage(e.what()));
  }
}

namespace {

// Validates without building anything: the one fault kept is the first.
class ValidatingSax : public nlohmann::json_sax<nlohmann::ordered_json> {
 public:
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& error) override {
    failed = true;
    byte = position;
    what = error.what();
    return false;
  }

  bool failed = false;
  std::size_t byte = 0;  ///< one past the offending character, as parse_error::byte
  std::string what;
};

}  // namespace

void CheckJsonDocument(std::string_view text, const std::string& file,
                       WarningList* duplicate_keys) {
  ScanDocument(text, file, duplicate_keys);
  ValidatingSax sax;
  nlohmann::ordered_json::sax_parse(text.begin(), text.end(), &sax);
  if (sax.failed) {
    Fail(text, sax.byte > 0 ? sax.byte - 1 : 0, file,
         "malformed JSON: " + LibraryMessage(sax.what));
  }
}

}  // namespace sssp::input
