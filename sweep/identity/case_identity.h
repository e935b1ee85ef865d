// Case identity: a stable digest of a case's resolved inputs. Two cases with
// the same inputs have the same identity whatever produced them (a deck, a
// JSON case, a study expansion), which is what lets a study resume, dedupe
// and merge by identity.
#pragma once

#include <cstdint>
#include <string>

#include "engine/model/case_input.h"

namespace sssp::sweep {

/// The canonical text a case is identified by: its JSON form (only values
/// that differ from the compiled ones, in registry order, shortest round-trip
/// numbers) without the title and print flags, which do not change results.
std::string CanonicalInputText(const model::CaseInput& input);

/// 64-bit FNV-1a of a text.
std::uint64_t Fnv1a64(std::string_view text);
/// FNV-1a of the concatenation of the texts hashed so far (`hash`) and `text`.
std::uint64_t Fnv1a64Continue(std::uint64_t hash, std::string_view text);

/// 16 lower-case hex digits of Fnv1a64(CanonicalInputText(input)).
std::string CaseIdentity(const model::CaseInput& input);

}  // namespace sssp::sweep
