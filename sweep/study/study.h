// A study: a base case, the variables that move and the design that places
// them (docs/sweep.md). Read from JSON (schemas/study.schema.json,
// docs/sweep.md); every error names the file, line, column and JSON path.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/input/deck.h"
#include "engine/input/diagnostics.h"
#include "engine/model/case_input.h"
#include "engine/synthesis/case_evaluation.h"

namespace sssp::sweep {

/// One element of one manual parameter, e.g. trajectory.EC1(1).
struct ParameterTarget {
  model::Scope scope = model::Scope::kTrajectory;
  const model::ParameterSpec* spec = nullptr;
  int flat_index = 0;
  std::string Name() const;  ///< "trajectory.EC1(1)"
};

/// Maps a variable's value (the unit the study speaks) to the parameter value.
enum class Transform {
  kIdentity,  ///< parameter = value
  kLog10,     ///< parameter = log10(value); value > 0
};
const char* TransformName(Transform transform);

/// A named variable that stands for parameters with a transform, e.g.
/// staging_q_psf -> trajectory.EC1(1) = log10(q) (output parameter 92).
struct Alias {
  std::string name;
  std::vector<std::string> parameters;  ///< scoped names, ranges allowed
  Transform transform = Transform::kIdentity;
  std::string description;
};
/// The aliases every study knows (docs/sweep.md lists them).
const std::vector<Alias>& BuiltInAliases();

/// Parses "orbiter.C(103)", "synthesis.IVACO(5..7)", "trajectory.C2(1,1,2..4)":
/// one subscript may be a range, which targets every element in it. Returns
/// the targets, or nullopt with a message naming the nearest manual name.
std::optional<std::vector<ParameterTarget>> ParseTargets(std::string_view text, std::string* error);

/// Where a variable's values come from.
enum class ValueSource {
  kNone,          ///< none given (allowed for one-at-a-time only)
  kValues,        ///< explicit list
  kLinearRange,   ///< count points from..to, evenly spaced
  kLogRange,      ///< count points from..to, evenly spaced in log
  kRelativeSpan,  ///< count points base*(1-r)..base*(1+r)
};

struct Variable {
  std::string name;  ///< column name in the database (alias name or parameter text)
  std::vector<ParameterTarget> targets;
  Transform transform = Transform::kIdentity;
  ValueSource source = ValueSource::kNone;
  std::vector<double> values;   ///< kValues
  double from = 0.0, to = 0.0;  ///< ranges, in the variable's unit
  int count = 0;                ///< ranges and spans
  double relative_span = 0.0;   ///< kRelativeSpan: r
  /// One-at-a-time step: absolute, or relative to |base value| (default 1%).
  double step = 0.01;
  bool step_is_relative = true;
  /// The base case's value in the variable's unit (inverse transform of the
  /// first target's element).
  double base_value = 0.0;

  /// The value list of grid and zip designs.
  std::vector<double> Levels() const;
  /// Levels().size(), without listing them.
  std::size_t LevelCount() const;
  /// Levels()[index], without listing them (index < LevelCount()).
  double LevelAt(std::size_t index) const;
  /// The value at a unit-interval coordinate u in [0, 1) (sampling designs):
  /// linear or log interpolation over the range or span, or the
  /// floor(u*n)-th explicit value.
  double AtUnit(double u) const;
  /// The parameter value for a variable value.
  double ParameterValue(double value) const;
  /// Half-width of the one-at-a-time step about the base value.
  double StepSize() const;
};

enum class DesignType {
  kGrid,            ///< full factorial; the first variable varies slowest
  kZip,             ///< the i-th case takes the i-th level of every variable
  kOneAtATime,      ///< the base, then base-step and base+step per variable
  kLatinHypercube,  ///< `samples` strata per variable, shuffled with `seed`
  kSobol,           ///< the first `samples` points of a Sobol sequence, digitally shifted by `seed`
  kSaltelli,        ///< Saltelli 2010: `samples` rows of A, B and every A_B^i (Sobol indices)
  kOptimize,  ///< an optimizer places the cases as it goes (sweep/optimize reads the rest of `design`)
};
const char* DesignTypeName(DesignType type);

struct Design {
  DesignType type = DesignType::kGrid;
  int samples = 0;         ///< sampling designs (saltelli: N, the rows of A)
  std::uint64_t seed = 0;  ///< sampling designs
};

/// Where a case's iterations start (docs/sweep.md, "Warm starts").
enum class WarmStartMode {
  kOff,   ///< every case starts cold, as a case alone does (the default)
  kBase,  ///< the base case runs first; every case starts from its converged state
};
const char* WarmStartModeName(WarmStartMode mode);  ///< "off" / "base"
/// "off" or "base"; nullopt for anything else.
std::optional<WarmStartMode> ParseWarmStartMode(std::string_view text);

struct Study;
/// Sets the study's warm start (the `--warm-start` override) and records it in
/// its definition, so that the stored document says how the study ran.
void SetWarmStart(Study* study, WarmStartMode mode);

struct Study {
  std::string name;  ///< [A-Za-z0-9_-]+; the view is study_<name with - as _>
  std::string description;
  std::filesystem::path file;  ///< where it was read from ("" for text)
  model::CaseInput base;       ///< after "fixed"
  synthesis::EvaluationMode mode = synthesis::EvaluationMode::kSynthesis;
  synthesis::CaseBudget budget;
  WarmStartMode warm_start = WarmStartMode::kOff;  ///< "warm_start", or --warm-start
  std::vector<Variable> variables;
  Design design;
  nlohmann::ordered_json definition;  ///< the document as read
};

/// The largest count a study may give (a range's or span's `count`, a
/// design's `samples`, `base_case`).
inline constexpr int kMaxStudyCount = 10'000'000;

/// The most JSON values (numbers, strings, arrays, objects, ...) a study
/// document may hold, explicit `values` lists included: the document is
/// held, with a position per value, while it is read, so this bounds what
/// reading takes (about 150 bytes a value). Checked before it is parsed.
inline constexpr std::size_t kMaxStudyJsonValues = 1'000'000;

/// The most cases a study may have unless told otherwise (`--max-cases`).
inline constexpr std::uint64_t kDefaultMaxCases = 10'000'000;

/// What a reading of a study may take.
struct StudyLimits {
  std::uintmax_t max_file_bytes = input::kDefaultMaxFileBytes;  ///< the study and its base file
  std::uint64_t max_cases = kDefaultMaxCases;  ///< CaseCount() above this is an error
};

/// The number of cases the design places, before duplicates are removed
/// (saturates at the largest std::uint64_t). Needs no expansion.
std::uint64_t CaseCount(const Study& study);

/// Reads a study. `file` names the document in messages and anchors a
/// relative base-case path. Throws input::InputError, also when the study
/// has more than `limits.max_cases` cases.
Study ReadStudy(std::string_view text, const std::filesystem::path& file,
                const StudyLimits& limits = {});
Study ReadStudyFile(const std::filesystem::path& path, const StudyLimits& limits = {});

}  // namespace sssp::sweep
