// What a case is in its design, the one enum of it and its words: the
// expansion gives each case its role, the store writes the role's word
// (`role` TEXT in a study's table), the MPI wire checks a sent role against
// it, and every reader reads the word back as this enum.
#pragma once

#include <optional>
#include <string_view>

namespace sssp::sweep {

/// A case's part in its design: `role` TEXT in the study's table, NULL for kNone.
enum class CaseRole {
  kNone,       ///< grid, sampled and listed designs: no role
  kBase,       ///< one-at-a-time: the base case
  kMinus,      ///< one-at-a-time: one variable moved down
  kPlus,       ///< one-at-a-time: one variable moved up
  kSampleA,    ///< saltelli: a row of matrix A
  kSampleB,    ///< saltelli: a row of matrix B
  kSampleAB,   ///< saltelli: a row of A_B^i (role_variable i)
  kOptimizer,  ///< an optimizer's evaluation
};

/// The stored word: "" for kNone, else "base", "minus", "plus", "sample_a", "sample_b",
/// "sample_ab", "optimizer"; "" for a value that is none of the enum's.
std::string_view RoleText(CaseRole role);
/// The enum of a stored word ("" or NULL read as "" is kNone); nullopt for an unknown word.
std::optional<CaseRole> ParseRole(std::string_view text);

}  // namespace sssp::sweep
