#include "engine/input/json_positions.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>

namespace sssp::input {

SourcePosition PositionOfOffset(std::string_view text, std::size_t offset,
                                const std::string& file) {
  SourcePosition at{file, 1, 1};
  // Held at the largest int: a text of more lines (only past the default
  // size limit) is positioned at its last countable line, never overflowed.
  constexpr int kMost = std::numeric_limits<int>::max();
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      if (at.line < kMost) ++at.line;
      at.column = 1;
    } else if (at.column < kMost) {
      ++at.column;
    }
  }
  return at;
}

JsonPositionIndex::JsonPositionIndex(std::string_view text, std::string file)
    : text_(text), file_(std::move(file)) {
  std::size_t pos = 0;
  ScanValue(pos, "");
}

JsonPositionIndex::JsonPositionIndex(std::string_view text, std::string file,
                                     const std::string& prefix, SourcePosition origin)
    : text_(text),
      file_(std::move(file)),
      origin_line_(std::max(origin.line, 1)),
      origin_column_(std::max(origin.column, 1)) {
  std::size_t pos = 0;
  ScanValue(pos, prefix);
}

SourcePosition JsonPositionIndex::PositionOf(std::size_t offset) const {
  SourcePosition at = PositionOfOffset(text_, offset, file_);
  // On the value's first line, columns count from where the value starts.
  const auto held = [](std::int64_t n) {
    return static_cast<int>(std::min<std::int64_t>(n, std::numeric_limits<int>::max()));
  };
  if (at.line == 1) at.column = held(std::int64_t{at.column} + origin_column_ - 1);
  at.line = held(std::int64_t{at.line} + origin_line_ - 1);
  return at;
}

SourcePosition JsonPositionIndex::Locate(std::string_view pointer) const {
  std::string_view path = pointer;
  while (!path.empty()) {
    if (auto it = offsets_.find(path); it != offsets_.end()) return PositionOf(it->second);
    const std::size_t slash = path.rfind('/');
    if (slash == std::string_view::npos) break;
    path = path.substr(0, slash);
  }
  return PositionOf(0);
}

SourcePosition JsonPositionIndex::Locate(const std::vector<std::string>& keys) const {
  std::string pointer;
  for (const std::string& key : keys) pointer += "/" + key;
  return Locate(std::string_view(pointer));
}

Diagnostic JsonPositionIndex::ErrorAt(std::string_view pointer, const std::string& parameter,
                                      const std::string& message) const {
  const std::string at = pointer.empty() ? "/" : std::string(pointer);
  return {Severity::kError, Locate(pointer), parameter, message + " (at " + at + ")"};
}

void JsonPositionIndex::SkipSpace(std::size_t& pos) const {
  while (pos < text_.size() && text_[pos] != '\0' && std::strchr(" \t\r\n", text_[pos])) ++pos;
}

// A string starting at pos (a quote); its text with escapes kept as written
// (the keys the readers look up have none).
std::string JsonPositionIndex::ScanString(std::size_t& pos) const {
  std::string out;
  ++pos;
  while (pos < text_.size() && text_[pos] != '"') {
    if (text_[pos] == '\\' && pos + 1 < text_.size()) out += text_[pos++];
    out += text_[pos++];
  }
  ++pos;
  return out;
}

void JsonPositionIndex::ScanValue(std::size_t& pos, const std::string& path) {
  SkipSpace(pos);
  if (pos >= text_.size()) return;
  const char c = text_[pos];
  if (c == '{' || c == '[') {
    const bool object = c == '{';
    ++pos;
    for (int index = 0;; ++index) {
      SkipSpace(pos);
      if (pos >= text_.size()) return;
      if (text_[pos] == (object ? '}' : ']')) {
        ++pos;
        return;
      }
      if (text_[pos] == ',') {
        ++pos;
        SkipSpace(pos);
      }
      std::string child = path + "/";
      const std::size_t start = pos;
      if (object) {
        child += ScanString(pos);
        SkipSpace(pos);
        ++pos;  // ':'
      } else {
        child += std::to_string(index);
      }
      offsets_.emplace(child, start);
      ScanValue(pos, child);
      if (pos == start) return;  // no progress: not well-formed, stop scanning
    }
  }
  if (c == '"') {
    ScanString(pos);
    return;
  }
  while (pos < text_.size() && !std::strchr(",}] \t\r\n", text_[pos])) ++pos;
}

}  // namespace sssp::input
