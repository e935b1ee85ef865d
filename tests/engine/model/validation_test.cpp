#include "engine/model/validation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sssp::model {
namespace {

CaseInput ValidCase() {
  CaseInput input;
  input.synthesis.Set("IDVEL", {}, 30500.0);
  return input;
}

std::string Problems(const CaseInput& input) {
  std::string out;
  for (const ValueProblem& p : ValidateCase(input)) {
    out += p.spec->ElementName(p.flat_index) + ": " + p.message + "\n";
  }
  return out;
}

TEST(Validation, CompiledValuesAreValidOnceIdvelIsGiven) {
  EXPECT_EQ(Problems(ValidCase()), "");
  std::string error;
  EXPECT_FALSE(IsValid(CaseInput(), &error));
  EXPECT_NE(error.find("IDVEL"), std::string::npos) << error;
}

TEST(Validation, OptionFlagsTakeOnlyTheirValues) {
  CaseInput input = ValidCase();
  input.synthesis.Set("FIRE", {}, 3.0);
  input.synthesis.Set("FLYBCK", {}, 2.5);
  input.trajectory.Set("SEC", {}, 16.0);
  const std::string problems = Problems(input);
  EXPECT_NE(problems.find("FIRE"), std::string::npos);
  EXPECT_NE(problems.find("FLYBCK"), std::string::npos);
  EXPECT_NE(problems.find("SEC"), std::string::npos);
}

TEST(Validation, OptionsNotAvailableToTheUser) {
  CaseInput input = ValidCase();
  input.trajectory.Set("ALPC", {5}, 16.0);
  input.trajectory.Set("CRGF", {3}, 3.0);
  const std::string problems = Problems(input);
  EXPECT_NE(problems.find("ALPC(5): ALPC=16 is not available to user"), std::string::npos)
      << problems;
  EXPECT_NE(problems.find("CRGF(3): CRGF=3 is not available to user"), std::string::npos)
      << problems;
}

TEST(Validation, PropulsionCodesAreTenAPlusB) {
  CaseInput input = ValidCase();
  for (double ok : {0.0, 6.0, 9.0, 11.0, 62.0, 101.0, 102.0}) {
    input.trajectory.Set("TWC", {8}, ok);
    EXPECT_EQ(Problems(input), "") << ok;
  }
  input.trajectory.Set("TWC", {8}, 35.0);
  EXPECT_NE(Problems(input).find("TWC(8)"), std::string::npos);
}

TEST(Validation, TableSizesWithinTheirDimensions) {
  CaseInput input = ValidCase();
  input.trajectory.Set("XKA2", {2, 1}, 13.0);  // 12 angles of attack at most
  input.trajectory.Set("XKPT", {1}, 26.0);     // 25 points at most
  input.trajectory.Set("XKA0", {}, 201.0);     // 200 atmosphere points at most
  const std::string problems = Problems(input);
  EXPECT_NE(problems.find("XKA2(2,1)"), std::string::npos);
  EXPECT_NE(problems.find("XKPT(1)"), std::string::npos);
  EXPECT_NE(problems.find("XKA0"), std::string::npos);
}

TEST(Validation, TableArgumentsMustIncrease) {
  CaseInput input = ValidCase();
  input.trajectory.Set("XKA2", {1, 1}, 3.0);
  input.trajectory.Set("XM2", {1, 1}, 0.0);
  input.trajectory.Set("XM2", {2, 1}, 2.0);
  input.trajectory.Set("XM2", {3, 1}, 1.0);
  EXPECT_NE(Problems(input).find("XM2(3,1)"), std::string::npos);
}

TEST(Validation, NonFiniteValues) {
  CaseInput input = ValidCase();
  input.booster.Set("C", {10}, std::nan(""));
  EXPECT_NE(Problems(input).find("C(10): value is not a finite number"), std::string::npos);
}

TEST(Validation, AdviceForInputsInTheWrongStage) {
  const ParameterSpec& c = *ParameterRegistry::Get().Find(Block::kData3, "C");
  EXPECT_NE(InputAdvice(c, 128, Scope::kBooster).find("orbiter input"), std::string::npos);
  EXPECT_EQ(InputAdvice(c, 128, Scope::kOrbiter), "");
  const ParameterSpec& mr = *ParameterRegistry::Get().Find(Block::kData3, "MR");
  EXPECT_NE(InputAdvice(mr, 2, Scope::kOrbiter).find("booster input"), std::string::npos);
  EXPECT_EQ(InputAdvice(mr, 2, Scope::kBooster), "");
}

}  // namespace
}  // namespace sssp::model
