// The analysis half of sssp._sssp: `sssp sensitivity` and `sssp trade` over
// a stored study, computed by the functions the CLI calls and returned as the
// JSON the CLI prints with --format json, which the package reads into
// DataFrames (sweep/python/sssp/_study.py). Going through that one JSON
// writer keeps the columns, the filters and the null of a missing value the
// CLI's own. The database is opened read-only: nothing is stored back (as
// `sssp sensitivity --no-store`). A name the study lacks, a value that is no
// level or a bad option is a ValueError with the CLI's message.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sweep/analysis/results_reader.h"
#include "sweep/analysis/sampled_sensitivity.h"
#include "sweep/analysis/sensitivity.h"
#include "sweep/analysis/trade.h"
#include "sweep/python/bindings.h"
#include "sweep/store/case_status.h"
#include "sweep/store/results_store.h"
#include "sweep/store/study_reader.h"

namespace sssp::python {
namespace {

// What `sssp sensitivity` takes besides the database and the study.
struct SensitivityRequest {
  std::vector<std::string> metrics;    ///< --metric: shown metrics, all when empty
  std::vector<std::string> constrain;  ///< --constrain: ratios at these ("all"); glow_lb when empty
  double tolerance = 0.05;             ///< --tolerance
  int bootstrap = 1000;                ///< --bootstrap (saltelli)
  double confidence = 0.95;            ///< --confidence (saltelli)
  std::uint64_t bootstrap_seed = 1;    ///< --bootstrap-seed (saltelli)
};

// The CLI prints "DB: error: MESSAGE"; Python's message is "DB: MESSAGE".
py::value_error Refusal(const std::filesystem::path& db, const std::string& error) {
  return py::value_error(db.string() + ": " + error);
}

// A read-only connection and the header of the study `name`; a KeyError
// (as sssp.Database.study raises) when there is no such study.
std::pair<std::unique_ptr<sweep::ResultsStore>, sweep::StudyHeader> OpenStudyHeader(
    const std::filesystem::path& db, const std::string& name) {
  auto store = OpenForReading(db);
  std::string error;
  std::optional<sweep::StudyHeader> header = sweep::StudyReader::ReadHeader(*store, name, &error);
  if (!header) throw py::key_error(db.string() + ": " + error);
  return {std::move(store), std::move(*header)};
}

// The cases `sssp sensitivity` reads: a one-at-a-time study's base, minus
// and plus cases; every case of a sampled design (saltelli's carry roles
// of their own).
sweep::StoredStudy LoadForSensitivity(const std::filesystem::path& db, sweep::ResultsStore& store,
                                      const sweep::StudyHeader& header) {
  sweep::StudySelection selection;
  if (!sweep::IsSampledDesign(header.design_type))
    selection.roles = {sweep::CaseRole::kBase, sweep::CaseRole::kMinus, sweep::CaseRole::kPlus};
  std::string error;
  std::optional<sweep::StoredStudy> study;
  {
    py::gil_scoped_release release;
    study = sweep::LoadStudy(store, header.name, &error, selection);
  }
  if (!study) throw Refusal(db, error);
  return std::move(*study);
}

std::string SampledSensitivityJson(const std::filesystem::path& db, const sweep::StoredStudy& study,
                                   const SensitivityRequest& request) {
  sweep::SobolOptions options;
  options.bootstrap = request.bootstrap;
  options.confidence = request.confidence;
  options.seed = request.bootstrap_seed;
  std::string error;
  if (!options.IsValid(&error)) throw py::value_error(error);
  std::optional<sweep::SampledSensitivityTable> table;
  {
    py::gil_scoped_release release;
    table = sweep::ComputeSampledSensitivities(study, options, &error);
  }
  if (!table) throw Refusal(db, error);
  return sweep::FormatSampledJson(*table, request.metrics);
}

std::string OneAtATimeSensitivityJson(const std::filesystem::path& db,
                                      const sweep::StoredStudy& study,
                                      const SensitivityRequest& request) {
  sweep::SensitivityOptions options;
  options.tolerance = request.tolerance;
  std::string error;
  if (!options.IsValid(&error)) throw py::value_error(error);
  std::optional<sweep::SensitivityTable> table;
  {
    py::gil_scoped_release release;
    table = sweep::ComputeSensitivities(study, options, &error);
  }
  if (!table) throw Refusal(db, error);
  sweep::SensitivityFilter filter{request.metrics, request.constrain};
  if (filter.constrained.empty()) filter.constrained = {"glow_lb"};
  return sweep::FormatSensitivityJson(*table, filter);
}

// `sssp sensitivity --db DB --study NAME --no-store --format json`.
std::string SensitivityJson(const std::filesystem::path& db, const std::string& name,
                            const SensitivityRequest& request) {
  auto [store, header] = OpenStudyHeader(db, name);
  const sweep::StoredStudy study = LoadForSensitivity(db, *store, header);
  for (const std::string& m : request.metrics) {
    if (std::find(study.metrics.begin(), study.metrics.end(), m) == study.metrics.end())
      throw Refusal(db, "study '" + study.name + "' has no metric '" + m + "'");
  }
  if (sweep::IsSampledDesign(study.design_type)) return SampledSensitivityJson(db, study, request);
  return OneAtATimeSensitivityJson(db, study, request);
}

// `sssp trade --db DB --study NAME --x X --y Y --metric M --at VAR=VALUE ...
// --format json`.
std::string TradeJson(const std::filesystem::path& db, const std::string& name,
                      const std::string& x, const std::string& y, const std::string& metric,
                      const std::vector<std::string>& at) {
  auto [store, header] = OpenStudyHeader(db, name);
  std::string error;
  const std::optional<std::vector<sweep::SliceLevel>> slice =
      sweep::ResolveSlice(header, x, y, at, &error);
  if (!slice) throw Refusal(db, error);
  sweep::StudySelection selection;
  selection.variables = {x, y};
  if (x == y) selection.variables.pop_back();
  for (const sweep::SliceLevel& s : *slice) selection.variables.push_back(s.variable);
  selection.metrics = {metric};
  std::optional<sweep::StudyReader> reader =
      sweep::StudyReader::Open(*store, header.name, selection, &error);
  if (!reader) throw Refusal(db, error);
  std::optional<sweep::TradeTable> table;
  {
    py::gil_scoped_release release;
    table = sweep::PivotTrade(*reader, x, y, metric, *slice, &error);
  }
  if (!table) throw Refusal(db, error);
  return sweep::FormatTradeJson(*table);
}

}  // namespace

void BindAnalysis(py::module_& module) {
  py::class_<SensitivityRequest>(module, "SensitivityRequest")
      .def(py::init<>())
      .def_readwrite("metrics", &SensitivityRequest::metrics)
      .def_readwrite("constrain", &SensitivityRequest::constrain)
      .def_readwrite("tolerance", &SensitivityRequest::tolerance)
      .def_readwrite("bootstrap", &SensitivityRequest::bootstrap)
      .def_readwrite("confidence", &SensitivityRequest::confidence)
      .def_readwrite("bootstrap_seed", &SensitivityRequest::bootstrap_seed);
  module.def("sensitivity_json", &SensitivityJson, py::arg("db"), py::arg("name"),
             py::arg("request"));
  module.def("trade_json", &TradeJson, py::arg("db"), py::arg("name"), py::arg("x"), py::arg("y"),
             py::arg("metric"), py::arg("at"));
}

}  // namespace sssp::python
