#include "engine/input/diagnostics.h"

namespace sssp::input {

std::string Diagnostic::Format() const {
  std::string out = position.file.empty() ? "<input>" : position.file;
  if (position.line > 0) {
    out += ":" + std::to_string(position.line);
    if (position.column > 0) out += ":" + std::to_string(position.column);
  }
  out += severity == Severity::kError ? ": error: " : ": warning: ";
  if (!parameter.empty()) out += parameter + ": ";
  return out + message;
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

InputError::InputError(std::vector<Diagnostic> errors)
    : std::runtime_error(Join(errors)), errors_(std::move(errors)) {}

}  // namespace sssp::input
