#include "sweep/store/case_status.h"

#include <array>
#include <utility>

namespace sssp::sweep {
namespace {

constexpr std::array<std::pair<CaseStatus, std::string_view>, 3> kStatusWords{{
    {CaseStatus::kPending, "pending"},
    {CaseStatus::kConverged, "converged"},
    {CaseStatus::kFailed, "failed"},
}};

}  // namespace

std::string_view StatusText(CaseStatus status) {
  for (const auto& [value, word] : kStatusWords) {
    if (value == status) return word;
  }
  return {};
}

std::optional<CaseStatus> ParseStatus(std::string_view text) {
  for (const auto& [value, word] : kStatusWords) {
    if (word == text) return value;
  }
  return std::nullopt;
}

}  // namespace sssp::sweep
