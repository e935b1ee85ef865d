#include "sweep/distributed/outcome_wire.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

namespace sssp::sweep {
namespace {

nlohmann::json EncodeNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return value;  // nlohmann writes the shortest text that reads back exactly
}

double DecodeNumber(const nlohmann::json& j) {
  if (j.is_number()) return j.get<double>();
  if (j.is_string()) {
    const std::string& s = j.get_ref<const std::string&>();
    if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
  }
  throw WireError("a metric value is neither a number nor \"nan\", \"inf\", \"-inf\": " + j.dump());
}

// One case of a chunk: index, role, role variable, then the values.
constexpr size_t kPlacementHeaderBytes = sizeof(std::int64_t) + 2 * sizeof(std::int32_t);

template <typename T>
void Append(std::string* bytes, T value) {
  const size_t at = bytes->size();
  bytes->resize(at + sizeof value);
  std::memcpy(bytes->data() + at, &value, sizeof value);
}

template <typename T>
T Take(std::string_view bytes, size_t* at) {
  T value;
  std::memcpy(&value, bytes.data() + *at, sizeof value);
  *at += sizeof value;
  return value;
}

}  // namespace

std::string EncodeChunk(const std::vector<CasePlacement>& cases) {
  std::string bytes;
  if (!cases.empty())
    bytes.reserve(cases.size() * (kPlacementHeaderBytes + cases[0].values.size() * sizeof(double)));
  for (const CasePlacement& c : cases) {
    Append<std::int64_t>(&bytes, c.index);
    Append<std::int32_t>(&bytes, static_cast<std::int32_t>(c.role));
    Append<std::int32_t>(&bytes, c.role_variable);
    for (double v : c.values) Append<double>(&bytes, v);
  }
  return bytes;
}

std::vector<CasePlacement> DecodeChunk(std::string_view bytes, size_t variables) {
  const size_t per_case = kPlacementHeaderBytes + variables * sizeof(double);
  if (bytes.size() % per_case != 0) {
    throw WireError("chunk: " + std::to_string(bytes.size()) +
                    " bytes are no whole number of cases of " + std::to_string(per_case));
  }
  std::vector<CasePlacement> cases(bytes.size() / per_case);
  size_t at = 0;
  for (CasePlacement& c : cases) {
    c.index = Take<std::int64_t>(bytes, &at);
    const auto role = Take<std::int32_t>(bytes, &at);
    c.role = static_cast<CaseRole>(role);  // a scoped enum holds any int; checked next
    if (c.role != CaseRole::kNone && RoleText(c.role).empty()) {
      throw WireError("chunk: case " + std::to_string(c.index) + " has no role " +
                      std::to_string(role));
    }
    c.role_variable = Take<std::int32_t>(bytes, &at);
    c.values.resize(variables);
    for (double& v : c.values) v = Take<double>(bytes, &at);
  }
  return cases;
}

std::string EncodeReport(const WorkerReport& report) {
  nlohmann::json all = nlohmann::json::array();
  for (const CaseOutcome& o : report.outcomes) {
    nlohmann::json metrics = nlohmann::json::array();
    for (const auto& m : o.result.metrics) metrics.push_back({m.name, EncodeNumber(m.value)});
    all.push_back({{"case_index", o.case_index},
                   {"failure_code", o.result.failure_code},
                   {"message", o.result.message},
                   {"iterations", o.result.iterations},
                   {"rhs_evaluations", o.result.rhs_evaluations},
                   {"integration_steps", o.result.integration_steps},
                   {"wall_s", EncodeNumber(o.wall_s)},
                   {"notes", o.result.notes},
                   {"metrics", metrics}});
  }
  return nlohmann::json{{"wants_chunk", report.wants_chunk},
                        {"stopping", report.stopping},
                        {"done", report.done},
                        {"threads", report.threads},
                        {"outcomes", all}}
      .dump();
}

WorkerReport DecodeReport(std::string_view text) {
  WorkerReport report;
  try {
    const nlohmann::json message = nlohmann::json::parse(text);
    report.wants_chunk = message.at("wants_chunk").get<bool>();
    report.stopping = message.at("stopping").get<bool>();
    report.done = message.at("done").get<bool>();
    report.threads = message.at("threads").get<int>();
    const nlohmann::json& all = message.at("outcomes");
    if (!all.is_array()) throw WireError("report: outcomes is not a JSON array");
    for (const auto& j : all) {
      CaseOutcome o;
      o.case_index = j.at("case_index").get<std::int64_t>();
      o.result.failure_code = j.at("failure_code").get<std::string>();
      o.result.message = j.at("message").get<std::string>();
      o.result.iterations = j.at("iterations").get<int>();
      o.result.rhs_evaluations = j.at("rhs_evaluations").get<std::int64_t>();
      o.result.integration_steps = j.at("integration_steps").get<std::int64_t>();
      o.wall_s = DecodeNumber(j.at("wall_s"));
      o.result.notes = j.at("notes").get<std::vector<std::string>>();
      for (const auto& m : j.at("metrics")) {
        if (!m.is_array() || m.size() != 2)
          throw WireError("report: a metric is not [name, value]");
        o.result.metrics.push_back({m.at(0).get<std::string>(), DecodeNumber(m.at(1))});
      }
      report.outcomes.push_back(std::move(o));
    }
  } catch (const nlohmann::json::exception& e) {
    throw WireError(std::string("report: ") + e.what());
  }
  return report;
}

}  // namespace sssp::sweep
