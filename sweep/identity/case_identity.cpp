#include "sweep/identity/case_identity.h"

#include <cstdio>

#include "engine/input/json_case.h"

namespace sssp::sweep {

std::string CanonicalInputText(const model::CaseInput& input) {
  nlohmann::ordered_json j = input::CaseToJson(input);
  j.erase("title");
  j.erase("print");
  return j.dump();
}

std::uint64_t Fnv1a64(std::string_view text) {
  return Fnv1a64Continue(0xcbf29ce484222325ull, text);  // FNV offset basis
}

std::uint64_t Fnv1a64Continue(std::uint64_t hash, std::string_view text) {
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 0x100000001b3ull;  // FNV prime
  }
  return hash;
}

std::string CaseIdentity(const model::CaseInput& input) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx",
                static_cast<unsigned long long>(Fnv1a64(CanonicalInputText(input))));
  return hex;
}

}  // namespace sssp::sweep
