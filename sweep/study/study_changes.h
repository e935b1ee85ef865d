// What tells two versions of one study apart beyond their levels: what
// `--extend` (sweep/store/study_registration.h) may not change.
#pragma once

#include <string>

#include "sweep/study/study.h"

namespace sssp::sweep {

/// Empty when `study` differs from `stored` in its levels at most (the
/// values of a variable, the sample count); else what changed beyond them,
/// in words: the mode, the budget, the design's type, or what a variable
/// sets. Cases of another mode, budget or design, or of a variable that
/// names another parameter, would share the study's columns and mean
/// something else.
std::string ChangedBeyondLevels(const Study& stored, const Study& study);

}  // namespace sssp::sweep
