#include "engine/trajectory/control_variables.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "engine/model/format.h"

namespace sssp::trajectory {
namespace {

// Codes, sections and flags are stored as doubles; anything farther than this
// from a whole number is an input mistake rather than rounding.
constexpr double kWholeTolerance = 1e-6;
// The largest CVN whose five fields are all valid sections (15 15 15 15 15).
constexpr double kMaxCvn = 1515151515.0;

bool Fail(std::string* error, std::string message) {
  if (error) *error = std::move(message);
  return false;
}

std::optional<std::int64_t> Whole(double value) {
  if (!std::isfinite(value)) return std::nullopt;
  const double rounded = std::nearbyint(value);
  if (std::abs(value - rounded) > kWholeTolerance) return std::nullopt;
  if (std::abs(rounded) > 1e15) return std::nullopt;
  return static_cast<std::int64_t>(rounded);
}

bool IsBlockParameter(const model::ParameterSpec& spec) { return spec.subscripts == "M"; }

const model::ParameterSpec& Data1(std::string_view name) {
  const model::ParameterSpec* spec =
      model::ParameterRegistry::Get().Find(model::Block::kData1, name);
  if (!spec) throw std::logic_error("registry lacks $DATA1 parameter " + std::string(name));
  return *spec;
}

double BlockValue(const model::ParameterSet& data1, std::string_view name, int block) {
  return data1.Get(Data1(name), block - 1);
}

// Reads a whole-number block item ("GIS", "ITT1", ...) or explains why not.
std::optional<int> BlockWhole(const model::ParameterSet& data1, std::string_view name, int block,
                              std::string* error) {
  const double value = BlockValue(data1, name, block);
  const auto whole = Whole(value);
  if (!whole || *whole > 2000000000 || *whole < -2000000000) {
    Fail(error, std::string(name) + "(" + std::to_string(block) +
                    ") = " + model::FormatNumber(value) + " is not a whole number");
    return std::nullopt;
  }
  return static_cast<int>(*whole);
}

}  // namespace

std::vector<int> ControlVariable::secondaries() const {
  std::vector<int> out;
  for (int section : secondary_sections) {
    if (section != 0) out.push_back(section);
  }
  return out;
}

std::string ControlVariable::PrimaryName() const {
  if (!spec) return "?";
  return spec->ElementName(primary_flat_index());
}

std::optional<ControlVariable> DecodeControlVariable(double cvc, double cvn, std::string* error) {
  const auto code = Whole(cvc);
  if (!code) {
    Fail(error,
         "control variable code CVC = " + model::FormatNumber(cvc) + " is not a whole number");
    return std::nullopt;
  }
  const auto packed = Whole(cvn);
  if (!packed) {
    Fail(error, "CVN = " + model::FormatNumber(cvn) + " is not a whole number");
    return std::nullopt;
  }
  if (*packed < 0 || cvn > kMaxCvn) {
    Fail(error, "CVN = " + model::FormatNumber(cvn) + " is outside 0..1515151515");
    return std::nullopt;
  }
  if (*code < 1 || *code > 1000) {
    Fail(error, "control variable code " + model::FormatNumber(cvc) + " names no input parameter");
    return std::nullopt;
  }

  ControlVariable control;
  control.code = static_cast<int>(*code);
  std::int64_t rest = *packed;
  control.primary_section = static_cast<int>(rest % 100);
  rest /= 100;
  for (int i = 0; i < kMaxSecondarySections; ++i) {
    // B4 takes every digit left over, so an oversized one is caught below.
    const std::int64_t field = (i + 1 < kMaxSecondarySections) ? rest % 100 : rest;
    control.secondary_sections[static_cast<size_t>(i)] = static_cast<int>(field);
    rest /= 100;
  }
  const bool has_secondaries =
      std::any_of(control.secondary_sections.begin(), control.secondary_sections.end(),
                  [](int s) { return s != 0; });

  const auto& registry = model::ParameterRegistry::Get();
  const model::ParameterSpec* scalar = registry.FindByCode(control.code, false);
  const model::ParameterSpec* section = registry.FindByCode(control.code, true);
  const std::string cvn_text = "CVN = " + model::FormatNumber(cvn);
  const std::string code_text = "code " + std::to_string(control.code);

  if (control.primary_section == 0) {
    // CNTVR addresses V(CVC) whenever CVN mod 100 is 0.
    if (has_secondaries) {
      std::string message = cvn_text + " names secondary sections but no primary section (A = 0)";
      if (section) message += "; " + std::string(section->name) + "(K) needs A in 1..15";
      if (scalar)
        message += "; " + std::string(scalar->name) +
                   " is a non-section parameter and must be a solo member (CVN = 0)";
      Fail(error, message);
      return std::nullopt;
    }
    if (!scalar) {
      if (section) {
        Fail(error, std::string(section->name) + "(K) (" + code_text +
                        ") is a section parameter: " + cvn_text +
                        " must name its primary section 1..15 (A = CVN mod 100)");
      } else {
        Fail(error, code_text + " names no input parameter");
      }
      return std::nullopt;
    }
    control.spec = scalar;
  } else {
    if (!section) {
      if (scalar) {
        Fail(error, std::string(scalar->name) + " (" + code_text +
                        ") is a non-section parameter and must be a solo member (CVN = 0), not " +
                        cvn_text);
      } else {
        Fail(error, code_text + " names no input parameter");
      }
      return std::nullopt;
    }
    auto in_range = [](int s) { return s >= 1 && s <= kMaxSection; };
    if (!in_range(control.primary_section)) {
      Fail(error, cvn_text + ": primary section " + std::to_string(control.primary_section) +
                      " is outside 1..15");
      return std::nullopt;
    }
    for (int s : control.secondary_sections) {
      if (s != 0 && !in_range(s)) {
        Fail(error, cvn_text + ": secondary section " + std::to_string(s) + " is outside 1..15");
        return std::nullopt;
      }
    }
    control.spec = section;
  }

  const model::ParameterSpec& spec = *control.spec;
  if (IsBlockParameter(spec)) {
    Fail(error, std::string(spec.name) + "(M) (" + code_text +
                    ") is a GIS block parameter: its V slot holds the iterating block's own data");
    return std::nullopt;
  }
  if (!control.is_section_parameter() && !spec.is_scalar()) {
    Fail(error, spec.DeclaredName() + " (" + code_text + ") is an array, not a control variable");
    return std::nullopt;
  }
  if (spec.ElementUse(control.primary_flat_index()) == model::Use::kInternal) {
    Fail(error, control.PrimaryName() + " (" + code_text + ") is not available to user");
    return std::nullopt;
  }
  return control;
}

double ReadControl(const model::ParameterSet& data1, const ControlVariable& control) {
  return data1.Get(*control.spec, control.primary_flat_index());
}

void WriteControl(model::ParameterSet* data1, const ControlVariable& control,
                  double new_primary_value) {
  const model::ParameterSpec& spec = *control.spec;
  const double old_primary = data1->Get(spec, control.primary_flat_index());
  if (control.is_section_parameter()) {
    for (int s : control.secondary_sections) {
      if (s == 0) continue;
      const double offset = data1->Get(spec, s - 1) - old_primary;
      data1->Set(spec, s - 1, new_primary_value + offset);
    }
  }
  data1->Set(spec, control.primary_flat_index(), new_primary_value);
}

namespace {

// GisBlockFrom into `def`, a default definition (its vectors' storage kept).
bool FillGisBlock(const model::ParameterSet& data1, int block, GisBlockDefinition& def,
                  std::string* error) {
  if (block < 1 || block > kGisBlockCount) {
    Fail(error, "GIS block " + std::to_string(block) + " is outside 1..4");
    return false;
  }
  const std::string m = "(" + std::to_string(block) + ")";
  def.block = block;

  const auto gis = BlockWhole(data1, "GIS", block, error);
  if (!gis) return false;
  const auto crgf = BlockWhole(data1, "CRGF", block, error);
  if (!crgf) return false;
  if (*crgf != 0 && *crgf != 1 && *crgf != 2 && *crgf != 4) {
    Fail(error, "CRGF" + m + " = " + std::to_string(*crgf) + " is not 0, 1, 2 or 4");
    return false;
  }
  def.gis = *gis;
  def.crossrange_flag = *crgf;
  if (def.gis == 0) return true;
  if (def.gis < 0 || def.gis > 8) {
    Fail(error, "GIS" + m + " = " + std::to_string(def.gis) + " is not 0 to 8");
    return false;
  }
  // The manual lists 1 (one variable) and 4 (two); the original flies 2-3 with its
  // 1x1 solver and 5-8 with its 2x2 one (GTSM 1879-1890), and so do we.
  const int groups = def.gis <= 3 ? 1 : 2;
  if (def.crossrange_flag == 2 && groups < 2) {
    Fail(error,
         "CRGF" + m + " = 2 sets EC2" + m + ", but GIS" + m + " = 1 iterates on one end condition");
    return false;
  }
  const auto itt = BlockWhole(data1, "ITT1", block, error);
  if (!itt) return false;
  if (*itt < 1) {
    Fail(error, "ITT1" + m + " = " + std::to_string(*itt) + " allows no iteration");
    return false;
  }
  def.iteration_limit = *itt;

  for (int g = 1; g <= groups; ++g) {
    const std::string n = std::to_string(g);
    std::string why;
    const auto control = DecodeControlVariable(BlockValue(data1, "CVC" + n, block),
                                               BlockValue(data1, "CVN" + n, block), &why);
    if (!control) {
      Fail(error,
           "GIS block " + std::to_string(block) + ", CVC" + n + m + "/CVN" + n + m + ": " + why);
      return false;
    }
    ControlGroup group;
    group.variable = *control;
    group.increment = BlockValue(data1, "DCV" + n, block);
    group.minimum = BlockValue(data1, "CVL" + n, block);
    group.maximum = BlockValue(data1, "CVM" + n, block);
    if (!std::isfinite(group.increment) || !std::isfinite(group.minimum) ||
        !std::isfinite(group.maximum)) {
      Fail(error, "DCV" + n + m + ", CVL" + n + m + " or CVM" + n + m + " is not finite");
      return false;
    }
    if (group.minimum > group.maximum) {
      Fail(error, "CVL" + n + m + " = " + model::FormatNumber(group.minimum) + " exceeds CVM" + n +
                      m + " = " + model::FormatNumber(group.maximum));
      return false;
    }
    if (groups == 2 && group.increment == 0.0) {
      Fail(error, "DCV" + n + m + " = 0: the 2x2 iteration needs a nonzero difference step");
      return false;
    }
    def.controls.push_back(group);

    EndCondition end;
    const auto ecc = BlockWhole(data1, "ECC" + n, block, error);
    if (!ecc) return false;
    const auto ecn = BlockWhole(data1, "ECN" + n, block, error);
    if (!ecn) return false;
    end.code = *ecc;
    end.section = *ecn;
    end.required = BlockValue(data1, "EC" + n, block);
    end.tolerance = BlockValue(data1, "ECT" + n, block);
    if (!IsValidEndCode(end.code)) {
      Fail(error, "ECC" + n + m + " = " + std::to_string(end.code) + " names no output parameter");
      return false;
    }
    if (end.section < 1 || end.section > kMaxSection) {
      Fail(error, "ECN" + n + m + " = " + std::to_string(end.section) + " is outside 1..15");
      return false;
    }
    if (!std::isfinite(end.required) || !std::isfinite(end.tolerance) || end.tolerance < 0.0) {
      Fail(error, "EC" + n + m + " must be finite and ECT" + n + m + " finite and >= 0");
      return false;
    }
    def.end_conditions.push_back(end);
  }

  int first = kMaxSection + 1;
  int last_control = 0;
  for (const ControlGroup& group : def.controls) {
    first = std::min(first, group.variable.primary_section);
    last_control = std::max(last_control, group.variable.primary_section);
  }
  int first_end = kMaxSection + 1;
  int last = 0;
  for (const EndCondition& end : def.end_conditions) {
    first_end = std::min(first_end, end.section);
    last = std::max(last, end.section);
  }
  def.first_section = first;
  def.last_section = last;
  if (last_control > last) {
    Fail(error, "GIS block " + std::to_string(block) +
                    ": a primary control variable is in section " + std::to_string(last_control) +
                    ", after the last end-condition section " + std::to_string(last));
    return false;
  }
  if (first_end < std::max(first, 1)) {
    Fail(error, "GIS block " + std::to_string(block) + ": an end condition is in section " +
                    std::to_string(first_end) + ", before the first control section " +
                    std::to_string(first));
    return false;
  }
  return true;
}

}  // namespace

std::optional<GisBlockDefinition> GisBlockFrom(const model::ParameterSet& data1, int block,
                                               std::string* error) {
  GisBlockDefinition def;
  if (!FillGisBlock(data1, block, def, error)) return std::nullopt;
  return def;
}

bool GisBlockFrom(const model::ParameterSet& data1, int block, GisBlockDefinition* def,
                  std::string* error) {
  std::vector<ControlGroup> controls = std::move(def->controls);
  std::vector<EndCondition> end_conditions = std::move(def->end_conditions);
  controls.clear();
  end_conditions.clear();
  *def = GisBlockDefinition{};
  def->controls = std::move(controls);
  def->end_conditions = std::move(end_conditions);
  return FillGisBlock(data1, block, *def, error);
}

bool ValidateBlocks(std::span<const GisBlockDefinition> blocks, std::string* error) {
  // Ascent blocks 1-2 and return blocks 3-4 are flown by separate GTSM passes.
  auto flight = [](int block) { return block <= 2 ? 0 : 1; };
  for (size_t j = 0; j < blocks.size(); ++j) {
    const GisBlockDefinition& later = blocks[j];
    if (!later.active()) continue;
    for (size_t i = 0; i < blocks.size(); ++i) {
      const GisBlockDefinition& earlier = blocks[i];
      if (!earlier.active() || earlier.block >= later.block) continue;
      // Made only for a message: every pass validates its blocks.
      auto pair = [&] {
        return "GIS block " + std::to_string(later.block) + " and block " +
               std::to_string(earlier.block);
      };
      if (later.first_section == 0) {
        if (flight(earlier.block) == flight(later.block)) {
          return Fail(error, pair() + ": block " + std::to_string(later.block) +
                                 " restarts from the initial conditions (a non-section control)"
                                 " but block " +
                                 std::to_string(earlier.block) + " is flown before it");
        }
        continue;
      }
      if (later.first_section <= earlier.last_section) {
        return Fail(error, pair() + " overlap: block " + std::to_string(later.block) +
                               " starts at section " + std::to_string(later.first_section) +
                               ", block " + std::to_string(earlier.block) + " ends at section " +
                               std::to_string(earlier.last_section));
      }
    }
  }
  return true;
}

double EndConditionValue(int code, double t_s, double section_time_s, const OutputVector& z) {
  if (code < 0) return t_s;
  if (code == 0) return section_time_s;
  return z.at(code);
}

}  // namespace sssp::trajectory
