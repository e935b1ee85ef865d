// What a case is in its design, the one enum of it: the expansion gives each
// case its role, the store writes the role's word (sweep/store/case_status.h)
// and every reader reads it back as this enum.
#pragma once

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

}  // namespace sssp::sweep
