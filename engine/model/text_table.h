// A small RFC 4180 reader for the tables the engine embeds (parameter rows,
// the stored atmosphere). Lines starting with '#' are comments.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sssp::model {

struct TextTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  ///< every row has header.size() cells
  std::vector<int> row_lines;                  ///< the 1-based text line each row starts on

  /// Index of a header column; throws std::runtime_error when absent.
  int Column(std::string_view name) const;
  /// Index of a header column, or -1 when absent.
  int FindColumn(std::string_view name) const;
};

/// A malformed row: what() is "source:line: detail"; the line and detail
/// apart, for a reader of a user's table to report them as its diagnostics.
class CsvError : public std::runtime_error {
 public:
  CsvError(std::string_view source, int line, std::string detail);
  int line() const { return line_; }  ///< 1-based
  const std::string& detail() const { return detail_; }

 private:
  int line_;
  std::string detail_;
};

/// Parses CSV text; throws CsvError naming `source` and the line on a
/// malformed row.
TextTable ParseCsv(std::string_view text, std::string_view source);

}  // namespace sssp::model
