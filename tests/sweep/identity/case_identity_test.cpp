#include "sweep/identity/case_identity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <random>

#include "engine/input/json_case.h"
#include "engine/model/parameter_registry.h"
#include "sweep/study/expansion.h"
#include "sweep/study/study.h"
#include "tests/support/test_paths.h"

namespace sssp::sweep {
namespace {

TEST(CaseIdentity, DependsOnInputsOnly) {
  model::CaseInput a;
  a.synthesis.Set("IDVEL", {}, 30500.0);
  model::CaseInput b = a;
  b.title = "ANOTHER TITLE";
  b.print.MPRNTO = 1;
  EXPECT_EQ(CaseIdentity(a), CaseIdentity(b));  // titles and print flags do not change results
  b.trajectory.Set("LAT", {}, 28.5);
  EXPECT_NE(CaseIdentity(a), CaseIdentity(b));
  b.trajectory.Set("LAT", {}, 34.5815);  // back to the compiled value
  EXPECT_EQ(CaseIdentity(a), CaseIdentity(b));
  EXPECT_EQ(CaseIdentity(a).size(), 16u);
}

TEST(CaseIdentity, StagesAreDistinguished) {
  model::CaseInput a, b;
  a.orbiter.Set("C", {103}, 25000.0);
  b.booster.Set("C", {103}, 25000.0);
  EXPECT_NE(CaseIdentity(a), CaseIdentity(b));
}

// The identifier writes again only the parameters a case changed; its
// identities must be CaseIdentity's, bit for bit, whatever changed: values
// back at the compiled one, -0, NaN, neighbours that join a run of changed
// elements into one array, several scopes at once.
TEST(CaseIdentifier, EqualsCaseIdentityForAnyChange) {
  const model::CaseInput base =
      input::ReadCasesFile(testing::TrialDeck(), nullptr, nullptr).front();
  const CaseIdentifier identify(base);
  EXPECT_EQ(identify(base), CaseIdentity(base));
  EXPECT_EQ(identify(model::CaseInput{}), CaseIdentity(model::CaseInput{}));

  const model::ParameterRegistry& registry = model::ParameterRegistry::Get();
  std::mt19937_64 random(20261218);
  const double specials[] = {
      0.0, -0.0, 1.0, 1e300, -2.5e-310, std::numeric_limits<double>::quiet_NaN(), 25000.0, 0.1};
  int compared = 0;
  for (int trial = 0; trial < 600; ++trial) {
    model::CaseInput c = base;
    const int changes = 1 + static_cast<int>(random() % 3);
    for (int n = 0; n < changes; ++n) {
      const model::Scope scope = model::kAllScopes[random() % std::size(model::kAllScopes)];
      model::ParameterSet& set = model::ScopeSet(c, scope);
      const auto specs = registry.Parameters(set.block());
      const model::ParameterSpec& spec = specs[random() % specs.size()];
      const int element = static_cast<int>(random() % static_cast<unsigned>(spec.element_count()));
      const model::ParameterSet defaults(set.block());
      switch (random() % 4) {
        case 0:  // back to the compiled value
          set.Set(spec, element, defaults.Get(spec, element));
          break;
        case 1:  // a special value
          set.Set(spec, element, specials[random() % std::size(specials)]);
          break;
        case 2:  // this element and the next: a run of two
          set.Set(spec, element, 3.25 + trial);
          if (element + 1 < spec.element_count()) set.Set(spec, element + 1, 7.5 - trial);
          break;
        default:
          set.Set(spec, element, std::ldexp(static_cast<double>(random() % 100000), -7));
      }
    }
    ASSERT_EQ(identify(c), CaseIdentity(c)) << "trial " << trial;
    ++compared;
  }
  EXPECT_EQ(compared, 600);
}

// Every shipped study: each case's identity (as its expansion gives it) is
// CaseIdentity of its resolved input.
TEST(CaseIdentifier, StudyExpansionsKeepTheirIdentities) {
  int studies = 0;
  for (const auto& entry : std::filesystem::directory_iterator(testing::SourceDir() / "studies")) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".json" || name.find(".expect.") != std::string::npos) continue;
    const Study study = ReadStudyFile(entry.path());
    const Expansion expansion(study);
    for (std::int64_t i = 0; i < std::min<std::int64_t>(expansion.size(), 150); ++i) {
      const StudyCase c = expansion.At(i);
      ASSERT_EQ(c.identity, CaseIdentity(c.input)) << name << " case " << i;
    }
    ++studies;
  }
  EXPECT_GE(studies, 8);
}

// The identifier writes a changed parameter's entries straight into the
// hash: the keys are written unescaped, which is the JSON text only while no
// registry name holds a character the serializer escapes.
TEST(CaseIdentifier, RegistryNamesNeedNoEscaping) {
  const model::ParameterRegistry& registry = model::ParameterRegistry::Get();
  int names = 0;
  for (model::Scope scope : model::kAllScopes) {
    for (const model::ParameterSpec& spec : registry.Parameters(model::ScopeBlock(scope))) {
      for (unsigned char c : spec.name) {
        ASSERT_TRUE(c >= 0x20 && c < 0x80 && c != '"' && c != '\\') << spec.name;
      }
      ++names;
    }
  }
  EXPECT_GT(names, 100);
}

// A study row's inputs are written without a JSON object: the same text as
// InputDelta's dump for any change (-0, NaN, runs, several scopes, a title);
// that it allocates nothing is tests/sweep/identity/allocation_test.cpp's.
TEST(WriteInputDelta, IsInputDeltasText) {
  const model::CaseInput base =
      input::ReadCasesFile(testing::TrialDeck(), nullptr, nullptr).front();
  const model::ParameterRegistry& registry = model::ParameterRegistry::Get();
  std::mt19937_64 random(20261225);
  const double specials[] = {0.0,
                             -0.0,
                             1e300,
                             -2.5e-310,
                             std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity(),
                             20100.0,
                             0.1};
  std::string text;
  for (int trial = 0; trial < 400; ++trial) {
    model::CaseInput c = base;
    if (trial % 50 == 7) c.title = "A \"QUOTED\" TITLE";
    for (int n = static_cast<int>(random() % 4); n > 0; --n) {
      const model::Scope scope = model::kAllScopes[random() % std::size(model::kAllScopes)];
      model::ParameterSet& set = model::ScopeSet(c, scope);
      const auto specs = registry.Parameters(set.block());
      const model::ParameterSpec& spec = specs[random() % specs.size()];
      const int element = static_cast<int>(random() % static_cast<unsigned>(spec.element_count()));
      set.Set(spec, element, specials[random() % std::size(specials)]);
    }
    const nlohmann::ordered_json delta = InputDelta(c, base);
    WriteInputDelta(c, base, &text);
    ASSERT_EQ(text, delta.empty() ? std::string() : delta.dump()) << "trial " << trial;
  }
}

TEST(Fnv1a64, KnownVectors) {
  EXPECT_EQ(Fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(Fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(Fnv1a64("foobar"), 0x85944171f73967e8ull);
}

}  // namespace
}  // namespace sssp::sweep
