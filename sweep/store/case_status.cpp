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

constexpr std::array<std::pair<CaseRole, std::string_view>, 8> kRoleWords{{
    {CaseRole::kNone, ""},
    {CaseRole::kBase, "base"},
    {CaseRole::kMinus, "minus"},
    {CaseRole::kPlus, "plus"},
    {CaseRole::kSampleA, "sample_a"},
    {CaseRole::kSampleB, "sample_b"},
    {CaseRole::kSampleAB, "sample_ab"},
    {CaseRole::kOptimizer, "optimizer"},
}};

template <typename Enum, size_t N>
std::string_view WordOf(const std::array<std::pair<Enum, std::string_view>, N>& words,
                        Enum value) {
  for (const auto& [e, word] : words) {
    if (e == value) return word;
  }
  return {};
}

template <typename Enum, size_t N>
std::optional<Enum> EnumOf(const std::array<std::pair<Enum, std::string_view>, N>& words,
                           std::string_view text) {
  for (const auto& [e, word] : words) {
    if (word == text) return e;
  }
  return std::nullopt;
}

}  // namespace

std::string_view StatusText(CaseStatus status) { return WordOf(kStatusWords, status); }
std::string_view RoleText(CaseRole role) { return WordOf(kRoleWords, role); }
std::optional<CaseStatus> ParseStatus(std::string_view text) { return EnumOf(kStatusWords, text); }
std::optional<CaseRole> ParseRole(std::string_view text) { return EnumOf(kRoleWords, text); }

}  // namespace sssp::sweep
