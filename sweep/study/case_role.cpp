#include "sweep/study/case_role.h"

#include <array>
#include <utility>

namespace sssp::sweep {
namespace {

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

}  // namespace

std::string_view RoleText(CaseRole role) {
  for (const auto& [value, word] : kRoleWords) {
    if (value == role) return word;
  }
  return {};
}

std::optional<CaseRole> ParseRole(std::string_view text) {
  for (const auto& [value, word] : kRoleWords) {
    if (word == text) return value;
  }
  return std::nullopt;
}

}  // namespace sssp::sweep
