// Output-parameter table: the parts that need no compile-time evaluation.
// The table itself is constexpr in output_parameters.h.
#include "engine/trajectory/output_parameters.h"

#include <array>
#include <stdexcept>
#include <string>

namespace sssp::trajectory {

namespace {

constexpr std::array<std::string_view, 19> kUnits = {
    "s",        "ft",       "ft/s",   "ft/s^2",     "deg",       "deg/s", "lb",
    "lb/s",     "psf",      "psia",   "log10(psf)", "g",         "none",  "n.mi.",
    "ft^2/s^2", "km^2/s^2", "ft^2/s", "lb/ft",      "lb/(ft*s)",
};

[[noreturn]] void ThrowOutOfRange(int code) {
  throw std::out_of_range("output parameter code " + std::to_string(code) + " is outside " +
                          std::to_string(kFirstOutputCode) + ".." +
                          std::to_string(kLastOutputCode));
}

}  // namespace

std::string_view OutputGroupName(OutputGroup group) {
  switch (group) {
    case OutputGroup::kTime:
      return "time";
    case OutputGroup::kState:
      return "state";
    case OutputGroup::kAlways:
      return "always";
    case OutputGroup::kNotModelled:
      return "not_modelled";
    case OutputGroup::kCrossRange:
      return "cross_range";
    case OutputGroup::kRadarLaunch:
      return "radar_launch";
    case OutputGroup::kRadarTarget:
      return "radar_target";
    case OutputGroup::kLandingSite:
      return "landing_site";
    case OutputGroup::kVectorComponents:
      return "vector_components";
    case OutputGroup::kVectorGravity:
      return "vector_gravity";
    case OutputGroup::kOrbitalElements:
      return "orbital_elements";
    case OutputGroup::kImpact:
      return "impact";
    case OutputGroup::kOrbitTargeting:
      return "orbit_targeting";
  }
  return "unknown";
}

std::span<const std::string_view> OutputUnits() { return kUnits; }

double& OutputVector::at(int code) {
  if (!Holds(code)) ThrowOutOfRange(code);
  return (*this)[code];
}

double OutputVector::at(int code) const {
  if (!Holds(code)) ThrowOutOfRange(code);
  return (*this)[code];
}

double OutputVector::EndValue(int code) const {
  if (code < 0) return (*this)[kFirstOutputCode];
  return at(code);
}

}  // namespace sssp::trajectory
