// The stored words for a case's status (schemas/results.sql), as an enum
// inside the program; a role's words live with its enum (sweep/study/case_role.h).
// The words are the database's and the JSON's; code compares enums, so a
// misspelt status is a compile error, not a case that silently matches nothing.
#pragma once

#include <optional>
#include <string_view>

#include "sweep/study/case_role.h"

namespace sssp::sweep {

/// A case's state in the study's table: `status` TEXT.
enum class CaseStatus { kPending, kConverged, kFailed };

/// The stored word: "pending", "converged", "failed".
std::string_view StatusText(CaseStatus status);

/// The enum of a stored word; nullopt for a word the schema does not know.
std::optional<CaseStatus> ParseStatus(std::string_view text);

}  // namespace sssp::sweep
