// No function in sweep/ is longer than 80 lines (docs/architecture.md,
// "Function length"): a long function is a part that has not been named. The
// test reads every source of sweep/, blanks its comments, literals and
// preprocessor lines, and measures each function body from the first line of
// its signature to its closing brace. Lambdas and local classes count towards
// the function that holds them; a lambda at namespace scope counts on its own.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <regex>
#include <string>
#include <vector>

#include "tests/architecture/source_includes.h"
#include "tests/support/test_paths.h"

namespace sssp::testing {
namespace {

constexpr int kMaxFunctionLines = 80;

struct FunctionSpan {
  int first_line = 0;  ///< 1-based line of the signature's first token
  int last_line = 0;   ///< 1-based line of the closing brace
  std::string signature;
  int Lines() const { return last_line - first_line + 1; }
};

bool IsIdentifierChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

/// Replaces text[begin, end) by spaces, keeping its newlines so line numbers hold.
void Blank(std::string& text, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end && i < text.size(); ++i) {
    if (text[i] != '\n') text[i] = ' ';
  }
}

/// The end of the quoted literal that opens at `open` (a ' or "), past its closing quote.
std::size_t QuotedEnd(const std::string& text, std::size_t open) {
  const char quote = text[open];
  std::size_t i = open + 1;
  while (i < text.size() && text[i] != quote && text[i] != '\n') i += text[i] == '\\' ? 2 : 1;
  return std::min(i + 1, text.size());
}

/// The end of the raw string literal whose `"` is at `quote` (R"delimiter( ... )delimiter").
std::size_t RawStringEnd(const std::string& text, std::size_t quote) {
  const std::size_t paren = text.find('(', quote);
  if (paren == std::string::npos) return text.size();
  const std::string closing = ")" + text.substr(quote + 1, paren - quote - 1) + "\"";
  const std::size_t close = text.find(closing, paren);
  return close == std::string::npos ? text.size() : close + closing.size();
}

/// `text` with comments, string and character literals and preprocessor
/// lines blanked, so that only code's braces and parentheses remain.
std::string CodeOnly(std::string text) {
  std::size_t i = 0;
  bool line_start = true;
  while (i < text.size()) {
    const char c = text[i];
    const char next = i + 1 < text.size() ? text[i + 1] : '\0';
    std::size_t end = i;
    if (line_start && c == '#') {
      end = i;
      while (end < text.size() && (text[end] != '\n' || (end > i && text[end - 1] == '\\'))) ++end;
    } else if (c == '/' && next == '/') {
      end = text.find('\n', i);
      if (end == std::string::npos) end = text.size();
    } else if (c == '/' && next == '*') {
      end = text.find("*/", i + 2);
      end = end == std::string::npos ? text.size() : end + 2;
    } else if (c == '"' && i > 0 && text[i - 1] == 'R' && (i < 2 || !IsIdentifierChar(text[i - 2]) ||
                                                           text[i - 2] == '8' || text[i - 2] == 'u' ||
                                                           text[i - 2] == 'U' || text[i - 2] == 'L')) {
      end = RawStringEnd(text, i);
    } else if (c == '"') {
      end = QuotedEnd(text, i);
    } else if (c == '\'' && !(i > 0 && std::isxdigit(static_cast<unsigned char>(text[i - 1])) &&
                              std::isxdigit(static_cast<unsigned char>(next)))) {
      end = QuotedEnd(text, i);  // a character literal, not a digit separator (1'000)
    }
    if (end > i) {
      Blank(text, i, end);
      i = end;
      continue;
    }
    if (c == '\n') line_start = true;
    else if (std::isspace(static_cast<unsigned char>(c)) == 0) line_start = false;
    ++i;
  }
  return text;
}

enum class Scope { kContainer, kFunction, kOther };

/// What a `{` opens, read from the text between the previous `;`, `{` or `}` and it.
Scope ScopeOpenedBy(const std::string& head) {
  static const std::regex kFunctionHead(
      R"re(\)\s*(const\s*)?(&&?\s*)?(mutable\s*)?(noexcept(\s*\([^)]*\))?\s*)?)re"
      R"re((override\s*|final\s*)*(->\s*[\w:<>,&*\s]+)?$)re");
  static const std::regex kContainerHead(R"re(\b(namespace|class|struct|union|enum|extern)\b)re");
  if (std::regex_search(head, kFunctionHead)) return Scope::kFunction;
  if (std::regex_search(head, kContainerHead)) return Scope::kContainer;
  return Scope::kOther;
}

std::string Squeezed(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (std::isspace(static_cast<unsigned char>(c)) != 0) {
      if (!out.empty() && out.back() != ' ') out += ' ';
    } else {
      out += c;
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out.size() > 90 ? out.substr(0, 90) + "..." : out;
}

/// The function bodies of a source's `code` (already CodeOnly), outermost only.
std::vector<FunctionSpan> FunctionBodies(const std::string& code) {
  std::vector<FunctionSpan> found;
  std::vector<Scope> scopes;
  std::size_t head_begin = 0;
  int line = 1;
  int function_depth = 0;  // how many open scopes belong to the outermost function
  FunctionSpan open;
  for (std::size_t i = 0; i < code.size(); ++i) {
    const char c = code[i];
    if (c == '\n') ++line;
    if (c != '{' && c != '}' && c != ';') continue;
    if (function_depth > 0) {
      if (c == '{') ++function_depth;
      if (c == '}' && --function_depth == 0) {
        open.last_line = line;
        found.push_back(open);
        head_begin = i + 1;
      }
      continue;
    }
    if (c == '{') {
      const std::string head = code.substr(head_begin, i - head_begin);
      const bool in_containers =
          std::all_of(scopes.begin(), scopes.end(), [](Scope s) { return s == Scope::kContainer; });
      const Scope scope = in_containers ? ScopeOpenedBy(head) : Scope::kOther;
      if (scope == Scope::kFunction) {
        const std::size_t first = code.find_first_not_of(" \t\n", head_begin);
        open = {line - static_cast<int>(std::count(code.begin() + static_cast<std::ptrdiff_t>(first),
                                                   code.begin() + static_cast<std::ptrdiff_t>(i), '\n')),
                0, Squeezed(head)};
        function_depth = 1;
        continue;
      }
      scopes.push_back(scope);
    } else if (c == '}' && !scopes.empty()) {
      scopes.pop_back();
    }
    head_begin = i + 1;
  }
  return found;
}

std::vector<FunctionSpan> FunctionsOf(const std::string& source) {
  return FunctionBodies(CodeOnly(source));
}

std::string Repeated(const std::string& line, int count) {
  std::string text;
  for (int i = 0; i < count; ++i) text += line;
  return text;
}

TEST(FunctionLengthTest, MeasuresABodyFromItsSignatureToItsBrace) {
  const std::string source = "namespace a {\n"
                             "int Short(int x) {\n"
                             "  return x;\n"
                             "}\n"
                             "std::vector<int>\n"
                             "Long(const std::string& s) const {\n" +
                             Repeated("  if (s.empty()) { call(\"}\"); }\n", 79) +
                             "}\n"
                             "}  // namespace a\n";
  const std::vector<FunctionSpan> functions = FunctionsOf(source);
  ASSERT_EQ(functions.size(), 2u);
  EXPECT_EQ(functions[0].Lines(), 3);
  EXPECT_EQ(functions[1].first_line, 5);
  EXPECT_EQ(functions[1].Lines(), 82);
}

TEST(FunctionLengthTest, BracesInLiteralsCommentsAndInitializersAreNotFunctions) {
  const std::string source = "#define OPEN {\n"
                             "// void Commented() {\n"
                             "/* int Block() { */\n"
                             "const char* kPage = R\"html(<script>f() { }</script>)html\";\n"
                             "const char kBrace = '{';\n"
                             "const int kBig = 1'000'000;\n"
                             "const std::vector<Row> kRows = {{\"a\", F(1)}, {\"b\", F(2)}};\n"
                             "struct Point { double X() const { return x; } double x; };\n"
                             "const auto kTwice = [](int v) { return 2 * v; };\n";
  const std::vector<FunctionSpan> functions = FunctionsOf(source);
  ASSERT_EQ(functions.size(), 2u);
  EXPECT_EQ(functions[0].first_line, 8);  // the member function
  EXPECT_EQ(functions[1].first_line, 9);  // the lambda at namespace scope
}

TEST(FunctionLengthTest, NoFunctionInSweepIsOverEightyLines) {
  std::vector<std::string> long_functions;
  int measured = 0;
  for (const std::string& file : SourceFiles(SourceDir(), "sweep")) {
    for (const FunctionSpan& function : FunctionsOf(ReadSource(SourceDir(), file))) {
      ++measured;
      if (function.Lines() > kMaxFunctionLines) {
        long_functions.push_back(file + ":" + std::to_string(function.first_line) + ": " +
                                 std::to_string(function.Lines()) + " lines: " +
                                 function.signature);
      }
    }
  }
  EXPECT_GT(measured, 500) << "the scan found too few functions to be reading the sources";
  std::string listing;
  for (const std::string& entry : long_functions) listing += entry + "\n";
  EXPECT_TRUE(long_functions.empty())
      << long_functions.size() << " functions over " << kMaxFunctionLines << " lines:\n"
      << listing;
}

}  // namespace
}  // namespace sssp::testing
