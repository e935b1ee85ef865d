#include "sweep/identity/case_identity.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>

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

// The hash continued over JsonNumberText(value).
std::uint64_t HashJsonNumber(std::uint64_t hash, double value) {
  std::array<char, 64> digits;
  return Fnv1a64Continue(hash, JsonNumberText(value, digits));
}

// The element name ElementName gives ("C(103)", "PT(2,3)"), handed to
// `write` a piece at a time: for a hash and for a text alike.
template <class Write>
void WriteElementName(const model::ParameterSpec& spec, int flat_index, Write&& write) {
  write(std::string_view(spec.name));
  if (spec.is_scalar()) return;
  std::array<char, 16> number;
  for (size_t k = 0; k < spec.extents.size(); ++k) {
    const int extent = spec.extents[k];
    const auto [end, error] =
        std::to_chars(number.data(), number.data() + number.size(), flat_index % extent + 1);
    flat_index /= extent;
    write(std::string_view(k == 0 ? "(" : ","));
    write(std::string_view(number.data(), static_cast<size_t>(end - number.data())));
  }
  write(std::string_view(")"));
}

// The hash continued over `"NAME(i,j)":`, the key ElementName gives (a
// registry name needs no escaping: tests/sweep/identity/case_identity_test.cpp).
std::uint64_t HashElementKey(std::uint64_t hash, const model::ParameterSpec& spec, int flat_index) {
  hash = Fnv1a64Continue(hash, "\"");
  WriteElementName(spec, flat_index,
                   [&](std::string_view piece) { hash = Fnv1a64Continue(hash, piece); });
  return Fnv1a64Continue(hash, "\":");
}

// The hash continued over the entries ParameterPiece writes for `spec`, each
// after a comma unless it is the scope's first (*first): the same bytes,
// written into the hash instead of into a JSON object and its text, so that
// a study's case allocates nothing for them. The runs are model::ChangedRuns'.
std::uint64_t HashParameterEntries(std::uint64_t hash, const model::ParameterSet& set,
                                   const model::ParameterSet& defaults,
                                   const model::ParameterSpec& spec, bool* first) {
  const auto values = set.Values(spec);
  const auto old = defaults.Values(spec);
  const int n = spec.element_count();
  const bool split = !spec.element_notes.empty();
  for (int i = 0; i < n;) {
    if (values[static_cast<size_t>(i)] == old[static_cast<size_t>(i)]) {
      ++i;
      continue;
    }
    int end = i + 1;
    while (!split && end < n && values[static_cast<size_t>(end)] != old[static_cast<size_t>(end)])
      ++end;
    if (!*first) hash = Fnv1a64Continue(hash, ",");
    *first = false;
    hash = HashElementKey(hash, spec, i);
    if (end - i == 1) {
      hash = HashJsonNumber(hash, values[static_cast<size_t>(i)]);
    } else {
      for (int j = i; j < end; ++j) {
        hash = Fnv1a64Continue(hash, j == i ? "[" : ",");
        hash = HashJsonNumber(hash, values[static_cast<size_t>(j)]);
      }
      hash = Fnv1a64Continue(hash, "]");
    }
    i = end;
  }
  return hash;
}

}  // namespace

std::string_view JsonNumberText(double value, std::array<char, 64>& buffer) {
  // The serializer's own conversion, into a buffer of its number buffer's size.
  if (!std::isfinite(value)) return "null";
  const char* end = nlohmann::detail::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string_view(buffer.data(), static_cast<size_t>(end - buffer.data()));
}

void AppendElementName(const model::ParameterSpec& spec, int flat_index, std::string* out) {
  WriteElementName(spec, flat_index, [&](std::string_view piece) { out->append(piece); });
}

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
  for (const Scope& s : scopes_) {
    const model::ParameterSet& set = model::ScopeSet(input, s.scope);
    const model::ParameterSet& base = model::ScopeSet(base_, s.scope);
    const bool same_scope = SameBits(set.storage(), base.storage());
    hash = Fnv1a64Continue(hash, s.prefix);
    bool first = true;
    const auto specs = registry.Parameters(base.block());
    for (size_t i = 0; i < specs.size(); ++i) {
      if (!same_scope && !SameBits(set.Values(specs[i]), base.Values(specs[i]))) {
        hash = HashParameterEntries(hash, set, s.defaults, specs[i], &first);
        continue;
      }
      const std::string& text = s.pieces[i];
      if (text.empty()) continue;
      if (!first) hash = Fnv1a64Continue(hash, ",");
      hash = Fnv1a64Continue(hash, text);
      first = false;
    }
    hash = Fnv1a64Continue(hash, "}");
  }
  return HexDigest(Fnv1a64Continue(hash, "}"));
}

}  // namespace sssp::sweep
