#include "engine/input/diagnostics.h"

namespace sssp::input {

std::string Diagnostic::Format() const {
  std::string out = position.file.empty() ? "<input>" : EscapeForMessage(position.file);
  if (position.line > 0) {
    out += ":" + std::to_string(position.line);
    if (position.column > 0) out += ":" + std::to_string(position.column);
  }
  out += severity == Severity::kError ? ": error: " : ": warning: ";
  if (!parameter.empty()) out += EscapeForMessage(parameter) + ": ";
  return out + EscapeForMessage(message);
}

namespace {
std::string Join(const std::vector<Diagnostic>& errors) {
  std::string out;
  for (const Diagnostic& d : errors) {
    if (!out.empty()) out += '\n';
    out += d.Format();
  }
  return out;
}
}  // namespace

void WarningList::Add(Diagnostic warning) {
  if (kept_.size() < kMaxWarningsPerFile) {
    kept_.push_back(std::move(warning));
  } else {
    ++omitted_;
  }
}

std::vector<Diagnostic> WarningList::Take() {
  std::vector<Diagnostic> out = std::move(kept_);
  if (omitted_ > 0) {
    out.push_back({Severity::kWarning,
                   {file_, 0, 0},
                   "",
                   "... and " + GroupThousands(omitted_) +
                       (omitted_ == 1 ? " more warning" : " more warnings")});
  }
  kept_.clear();
  omitted_ = 0;
  return out;
}

void ErrorList::Add(Diagnostic error) {
  if (kept_.size() < kMaxErrorsPerFile) {
    kept_.push_back(std::move(error));
  } else {
    ++omitted_;
  }
}

std::vector<Diagnostic> ErrorList::Take() {
  std::vector<Diagnostic> out = std::move(kept_);
  if (omitted_ > 0) {
    out.push_back(
        {Severity::kError,
         {file_, 0, 0},
         "",
         "... and " + GroupThousands(omitted_) + (omitted_ == 1 ? " more error" : " more errors")});
  }
  kept_.clear();
  omitted_ = 0;
  return out;
}

std::string GroupThousands(std::size_t n) {
  std::string digits = std::to_string(n);
  for (int i = static_cast<int>(digits.size()) - 3; i > 0; i -= 3) digits.insert(i, ",");
  return digits;
}

namespace {

// The length of the well-formed UTF-8 sequence of two or more bytes at the
// start of `text` (RFC 3629: no overlong forms, no surrogates, at most
// U+10FFFF), or 0 when there is none.
std::size_t Utf8SequenceLength(std::string_view text) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(0);
  std::size_t length = 0;
  unsigned char low = 0x80, high = 0xBF;  // the range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;
    if (lead == 0xED) high = 0x9F;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;
    if (lead == 0xF4) high = 0x8F;
  } else {
    return 0;
  }
  if (text.size() < length || byte(1) < low || byte(1) > high) return 0;
  for (std::size_t i = 2; i < length; ++i) {
    if (byte(i) < 0x80 || byte(i) > 0xBF) return 0;
  }
  return length;
}

}  // namespace

std::string EscapeForMessage(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7F) {
      out += static_cast<char>(c);
      ++i;
      continue;
    }
    if (c >= 0x80) {
      if (const std::size_t length = Utf8SequenceLength(text.substr(i)); length > 0) {
        out.append(text.substr(i, length));
        i += length;
        continue;
      }
    }
    static constexpr char kHex[] = "0123456789ABCDEF";
    out += "\\x";
    out += kHex[c >> 4];
    out += kHex[c & 0xF];
    ++i;
  }
  return out;
}

InputError::InputError(std::vector<Diagnostic> errors)
    : std::runtime_error(Join(errors)), errors_(std::move(errors)) {}

}  // namespace sssp::input
