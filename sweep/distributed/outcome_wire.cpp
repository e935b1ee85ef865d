#include "sweep/distributed/outcome_wire.h"

#include <cmath>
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
  throw WireError("a metric value is neither a number nor \"nan\", \"inf\", \"-inf\": " +
                  j.dump());
}

}  // namespace

std::string EncodeReport(const WorkerReport& report) {
  nlohmann::json all = nlohmann::json::array();
  for (const CaseOutcome& o : report.outcomes) {
    nlohmann::json metrics = nlohmann::json::array();
    for (const auto& m : o.result.metrics) metrics.push_back({m.name, EncodeNumber(m.value)});
    all.push_back({{"identity", o.identity},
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
      o.identity = j.at("identity").get<std::string>();
      o.result.failure_code = j.at("failure_code").get<std::string>();
      o.result.message = j.at("message").get<std::string>();
      o.result.iterations = j.at("iterations").get<int>();
      o.result.rhs_evaluations = j.at("rhs_evaluations").get<std::int64_t>();
      o.result.integration_steps = j.at("integration_steps").get<std::int64_t>();
      o.wall_s = DecodeNumber(j.at("wall_s"));
      o.result.notes = j.at("notes").get<std::vector<std::string>>();
      for (const auto& m : j.at("metrics")) {
        if (!m.is_array() || m.size() != 2) throw WireError("report: a metric is not [name, value]");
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
