// Case identity: a stable digest of a case's resolved inputs. Two cases with
// the same inputs have the same identity whatever produced them (a deck, a
// JSON case, a study expansion), which is what lets a study resume, dedupe
// and merge by identity.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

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

/// A 64-bit digest as 16 lower-case hex digits (identities, study keys and digests).
std::string HexDigest(std::uint64_t hash);

/// The text nlohmann's dump writes for a double (its shortest round-trip
/// digits, or null when it is not finite), written into `buffer`.
std::string_view JsonNumberText(double value, std::array<char, 64>& buffer);
/// Appends spec.ElementName(flat_index) ("C(103)", "LNG") to *out, making no
/// temporary: a reused *out allocates nothing.
void AppendElementName(const model::ParameterSpec& spec, int flat_index, std::string* out);

/// 16 lower-case hex digits of Fnv1a64(CanonicalInputText(input)).
std::string CaseIdentity(const model::CaseInput& input);

/// CaseIdentity for many cases that each differ from one base case in a few
/// parameters (a study's cases): the canonical text is the concatenation of
/// one piece per parameter, and a parameter whose values are bit for bit the
/// base's gives the base's piece, kept from construction. Only the changed
/// parameters are written again; the digest is of the same text, so the
/// identity is CaseIdentity's exactly (tests/sweep/identity/case_identity_test.cpp).
class CaseIdentifier {
 public:
  explicit CaseIdentifier(const model::CaseInput& base);
  std::string operator()(const model::CaseInput& input) const;

 private:
  struct Scope {
    model::Scope scope;
    model::ParameterSet defaults;     ///< the block's compiled values
    std::string prefix;               ///< `"orbiter":{` (with the comma before it)
    std::vector<std::string> pieces;  ///< per registry parameter: its entries, or empty
  };
  model::CaseInput base_;
  std::vector<Scope> scopes_;
};

}  // namespace sssp::sweep
