#include "sweep/identity/case_identity.h"

#include <cstdio>
#include <cstring>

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

std::string HexDigest(std::uint64_t hash) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

namespace {

bool SameBits(std::span<const double> a, std::span<const double> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// A parameter's entries as CaseToJson writes them inside its block's braces
// (the text of an object holding only them, without the braces).
std::string ParameterPiece(const model::ParameterSet& set, const model::ParameterSet& defaults,
                           const model::ParameterSpec& spec) {
  nlohmann::ordered_json one = nlohmann::ordered_json::object();
  input::AddParameterJson(one, set, defaults, spec);
  if (one.empty()) return {};
  std::string text = one.dump();
  return text.substr(1, text.size() - 2);
}

}  // namespace

std::string CaseIdentity(const model::CaseInput& input) {
  return HexDigest(Fnv1a64(CanonicalInputText(input)));
}

CaseIdentifier::CaseIdentifier(const model::CaseInput& base) : base_(base) {
  const model::ParameterRegistry& registry = model::ParameterRegistry::Get();
  for (model::Scope scope : model::kAllScopes) {
    const model::ParameterSet& set = model::ScopeSet(base_, scope);
    Scope s{scope,
            model::ParameterSet(set.block()),
            std::string(scopes_.empty() ? "" : ",") + "\"" + std::string(model::ScopeName(scope)) +
                "\":{",
            {}};
    for (const model::ParameterSpec& spec : registry.Parameters(set.block()))
      s.pieces.push_back(ParameterPiece(set, s.defaults, spec));
    scopes_.push_back(std::move(s));
  }
}

std::string CaseIdentifier::operator()(const model::CaseInput& input) const {
  const model::ParameterRegistry& registry = model::ParameterRegistry::Get();
  std::uint64_t hash = Fnv1a64("{");
  std::string piece;
  for (const Scope& s : scopes_) {
    const model::ParameterSet& set = model::ScopeSet(input, s.scope);
    const model::ParameterSet& base = model::ScopeSet(base_, s.scope);
    const bool same_scope = SameBits(set.storage(), base.storage());
    hash = Fnv1a64Continue(hash, s.prefix);
    bool first = true;
    const auto specs = registry.Parameters(base.block());
    for (size_t i = 0; i < specs.size(); ++i) {
      const std::string* text = &s.pieces[i];
      if (!same_scope && !SameBits(set.Values(specs[i]), base.Values(specs[i]))) {
        piece = ParameterPiece(set, s.defaults, specs[i]);
        text = &piece;
      }
      if (text->empty()) continue;
      if (!first) hash = Fnv1a64Continue(hash, ",");
      hash = Fnv1a64Continue(hash, *text);
      first = false;
    }
    hash = Fnv1a64Continue(hash, "}");
  }
  return HexDigest(Fnv1a64Continue(hash, "}"));
}

}  // namespace sssp::sweep
