// Line and column for JSON paths: nlohmann::json keeps no positions, so the
// readers of JSON cases, studies and expectations index the (already parsed,
// hence well-formed) text once more and point their errors at the member or
// element they are about.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "engine/input/diagnostics.h"

namespace sssp::input {

/// Line and column (1-based) of a byte offset of `text`.
SourcePosition PositionOfOffset(std::string_view text, std::size_t offset, const std::string& file);

/// Where each member key and array element of a JSON text starts, by JSON
/// pointer ("/trajectory/XM2(1,1)", "/variables/0/range").
class JsonPositionIndex {
 public:
  JsonPositionIndex(std::string_view text, std::string file);
  /// The index of one value of a larger document, read on its own (a case of
  /// a multi-case file): `text` is the value, at JSON pointer `prefix` of the
  /// document, and starts at line and column `origin` of its file.
  JsonPositionIndex(std::string_view text, std::string file, const std::string& prefix,
                    SourcePosition origin);

  /// The position of the deepest existing prefix of `pointer` (the start of
  /// the document when none exists).
  SourcePosition Locate(std::string_view pointer) const;
  /// The same for a pointer given as its keys.
  SourcePosition Locate(const std::vector<std::string>& keys) const;
  /// An error positioned at `pointer`, its message ending in " (at pointer)"
  /// ("/" for the document), as every JSON reader reports one.
  Diagnostic ErrorAt(std::string_view pointer, const std::string& parameter,
                     const std::string& message) const;

 private:
  void SkipSpace(std::size_t& pos) const;
  std::string ScanString(std::size_t& pos) const;
  void ScanValue(std::size_t& pos, const std::string& path);

  SourcePosition PositionOf(std::size_t offset) const;

  std::string_view text_;
  std::string file_;
  int origin_line_ = 1;
  int origin_column_ = 1;
  std::map<std::string, std::size_t, std::less<>> offsets_;
};

}  // namespace sssp::input
