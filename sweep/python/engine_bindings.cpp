// The engine half of sssp._sssp: cases read and set by the manual's names,
// the synthesis and a flight with the GIL released, a list of cases on oneTBB.
// Every result is what `sssp run --json` and `sssp trajectory` compute for the
// same case: the same calls, the same default budgets.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/input/deck.h"
#include "engine/input/diagnostics.h"
#include "engine/input/json_case.h"
#include "engine/model/case_input.h"
#include "engine/model/validation.h"
#include "engine/synthesis/summary_metrics.h"
#include "engine/synthesis/synthesis.h"
#include "engine/trajectory/gis_flight.h"
#include "engine/trajectory/output_parameters.h"
#include "sweep/python/bindings.h"
#include "sweep/report/name_units.h"
#include "sweep/study/study.h"

namespace sssp::python {
namespace {

using input::Diagnostic;
using input::InputError;
using input::Severity;

// One case: the value a Python Case holds.
struct Case {
  model::CaseInput input;
};

InputError ParameterError(const std::string& parameter, const std::string& message) {
  return InputError({{Severity::kError, {"", 0, 0}, parameter, message}});
}

// The targets of "orbiter.C(103)" (or a range, "synthesis.IVACO(5..7)"), with
// the study variables' messages for a name the manual does not know.
std::vector<sweep::ParameterTarget> Targets(const std::string& name) {
  std::string error;
  std::optional<std::vector<sweep::ParameterTarget>> targets = sweep::ParseTargets(name, &error);
  if (!targets) throw ParameterError(name, error);
  return *targets;
}

py::object GetParameter(const Case& c, const std::string& name) {
  const std::vector<sweep::ParameterTarget> targets = Targets(name);
  auto value = [&](const sweep::ParameterTarget& t) {
    return model::ScopeSet(c.input, t.scope).Get(*t.spec, t.flat_index);
  };
  if (targets.size() == 1) return py::float_(value(targets.front()));
  py::list values;
  for (const sweep::ParameterTarget& t : targets) values.append(value(t));
  return values;
}

// Sets every element `name` targets to `value`, checked as the JSON case
// reader checks an input (a finite number, an element the user may set) and
// then as every reader checks a whole case (model::ValidateCase): the case
// is changed only when the result is a valid case.
void SetParameter(Case& c, const std::string& name, double value) {
  model::CaseInput changed = c.input;
  std::vector<Diagnostic> warnings;
  for (const sweep::ParameterTarget& t : Targets(name)) {
    const std::string element =
        std::string(model::ScopeName(t.scope)) + "." + t.spec->ElementName(t.flat_index);
    if (!std::isfinite(value)) throw ParameterError(element, "value is not a finite number");
    if (t.spec->name == "MULT")
      throw ParameterError(element, "MULT belongs to card decks: a Case is one case");
    if (t.spec->ElementUse(t.flat_index) == model::Use::kInternal)
      throw ParameterError(element, "not available to user");
    if (std::string advice = model::InputAdvice(*t.spec, t.flat_index, t.scope); !advice.empty())
      warnings.push_back({Severity::kWarning, {"", 0, 0}, element, advice});
    model::ScopeSet(changed, t.scope).Set(*t.spec, t.flat_index, value);
  }
  std::vector<Diagnostic> problems;
  for (const model::ValueProblem& p : model::ValidateCase(changed)) {
    problems.push_back(
        {Severity::kError,
         {"", 0, 0},
         std::string(model::ScopeName(p.scope)) + "." + p.spec->ElementName(p.flat_index),
         p.message});
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  c.input = std::move(changed);
  WarnAll(warnings);
}

// The title, checked as the JSON case reader checks one: it must fit the
// TITLES card's columns 2-60 (trailing blanks dropped, as a card reads).
void SetTitle(Case& c, std::string title) {
  constexpr std::size_t kTitleColumns = 59;
  while (!title.empty() && title.back() == ' ') title.pop_back();
  const bool printable =
      std::all_of(title.begin(), title.end(), [](char ch) { return ch >= ' ' && ch <= '~'; });
  if (title.size() > kTitleColumns || !printable || (!title.empty() && title[0] == '$')) {
    throw ParameterError("TITLES",
                         "the title must fit card columns 2-60: at most 59 printable ASCII "
                         "characters, not starting with $");
  }
  c.input.title = std::move(title);
}

std::vector<Case> Wrap(std::vector<model::CaseInput> inputs) {
  std::vector<Case> cases;
  cases.reserve(inputs.size());
  for (model::CaseInput& input : inputs) cases.push_back({std::move(input)});
  return cases;
}

std::vector<Case> ReadDeck(const std::filesystem::path& path) {
  input::Deck deck = input::ReadDeckFile(path);
  WarnAll(deck.warnings);
  return Wrap(std::move(deck.cases));
}

std::vector<Case> ReadCases(const std::filesystem::path& path) {
  std::vector<Diagnostic> warnings;
  std::vector<model::CaseInput> inputs = input::ReadCasesFile(path, &warnings);
  WarnAll(warnings);
  return Wrap(std::move(inputs));
}

Case ReadCaseOfFile(const std::filesystem::path& path, std::size_t number) {
  if (number < 1) throw ParameterError("", "case numbers start at 1");
  std::size_t count = 0;
  std::optional<model::CaseInput> input = input::ReadCaseOfFile(path, number, &count);
  if (!input) {
    throw InputError({{Severity::kError,
                       {path.string(), 0, 0},
                       "",
                       "the file holds " + std::to_string(count) + " case" +
                           (count == 1 ? "" : "s") + ", not case " + std::to_string(number)}});
  }
  return {std::move(*input)};
}

std::vector<Case> ReadJsonText(const std::string& text, const std::string& name) {
  input::JsonCases read = input::ReadJsonCases(text, name);
  WarnAll(read.warnings);
  return Wrap(std::move(read.cases));
}

// What one synthesis gives Python, computed without the GIL.
struct SynthesisSummary {
  std::string title;
  bool converged = false;
  std::string failure_code, message;
  std::vector<std::string> notes;
  std::vector<synthesis::PassRecord> passes;
  std::vector<synthesis::Metric> metrics;
  std::int64_t rhs_evaluations = 0, integration_steps = 0;
};

// `sssp run`'s synthesis of one case: the default budget, a cold start; the
// worker's workspace carried from its last case (no result depends on it).
SynthesisSummary RunSynthesis(const model::CaseInput& input) {
  thread_local synthesis::SynthesisWorkspace workspace;
  const synthesis::SynthesisResult r =
      synthesis::Synthesize(input, synthesis::SynthesisBudget{}, nullptr, &workspace);
  SynthesisSummary out;
  out.title = input.title;
  out.converged = r.succeeded();
  if (!r.succeeded()) {
    out.failure_code = synthesis::SynthesisFailureName(r.failure);
    out.message = r.message;
  }
  out.notes = r.notes;
  out.passes = r.passes;
  out.rhs_evaluations = r.rhs_evaluations;
  out.integration_steps = r.integration_steps;
  // As `sssp run --json`: a case that failed before a vehicle was sized has no metrics.
  if (!r.passes.empty() && r.orbiter.gross_weight_lb > 0.0) out.metrics = SummaryMetrics(r);
  return out;
}

py::dict ToPython(const SynthesisSummary& s) {
  py::dict out;
  out["title"] = s.title;
  out["status"] = s.converged ? "converged" : "failed";
  out["failure_code"] = s.failure_code;
  out["message"] = s.message;
  out["notes"] = s.notes;
  py::list passes;
  for (const synthesis::PassRecord& p : s.passes) {
    py::dict pass;
    pass["pass"] = p.pass;
    pass["mu_sized"] = p.mu_sized;
    pass["mu_flown"] = p.mu_flown;
    pass["tolerance"] = p.tolerance;
    pass["glow_lb"] = p.glow_lb;
    pass["sizings"] = p.sizings;
    pass["trajectories"] = p.trajectories;
    passes.append(std::move(pass));
  }
  out["passes"] = std::move(passes);
  py::dict metrics;
  for (const synthesis::Metric& m : s.metrics) metrics[py::str(m.name)] = m.value;
  out["metrics"] = std::move(metrics);
  out["rhs_evaluations"] = s.rhs_evaluations;
  out["integration_steps"] = s.integration_steps;
  return out;
}

py::dict Synthesize(const Case& c) {
  SynthesisSummary summary;
  {
    py::gil_scoped_release release;
    summary = RunSynthesis(c.input);
  }
  return ToPython(summary);
}

// Seconds per case of `repeats` syntheses of `c` run here, in C++, by the
// function synthesize calls: the native side of the overhead figure
// (scripts/bench, docs/performance.md), timed in the same process.
double TimeNativeSynthesis(const Case& c, int repeats) {
  py::gil_scoped_release release;
  const auto start = std::chrono::steady_clock::now();
  std::size_t metrics = 0;
  for (int i = 0; i < repeats; ++i) metrics += RunSynthesis(c.input).metrics.size();
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  if (metrics == 0 && repeats > 0) throw ParameterError("", "the case gave no metrics to time");
  return elapsed.count() / std::max(1, repeats);
}

// Every case on `threads` oneTBB workers (<= 0: every core), in the list's order.
py::list EvaluateMany(const std::vector<const Case*>& cases, int threads) {
  std::vector<SynthesisSummary> summaries(cases.size());
  {
    py::gil_scoped_release release;
    tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, cases.size(),
                        [&](std::size_t i) { summaries[i] = RunSynthesis(cases[i]->input); });
    });
  }
  py::list out;
  for (const SynthesisSummary& s : summaries) out.append(ToPython(s));
  return out;
}

// Every printed point of a flight: its section, kind and every output parameter.
class HistoryRecorder final : public trajectory::FlightRecorder {
 public:
  void Record(Point point, int section, double, const trajectory::State&,
              const trajectory::FlightModel& model) override {
    sections.push_back(section);
    points.push_back(static_cast<std::int8_t>(point));
    for (const auto& p : trajectory::AllOutputParameters()) values.push_back(model.Output(p.code));
  }
  std::vector<std::int32_t> sections;
  std::vector<std::int8_t> points;
  std::vector<double> values;  ///< row-major: a row per point, a column per output parameter
};

// "iteration limit" -> "iteration_limit", as case evaluation names GIS failures.
std::string SnakeCase(std::string_view words) {
  std::string code(words);
  std::replace_if(
      code.begin(), code.end(), [](char c) { return c == ' ' || c == '-'; }, '_');
  return code;
}

// `sssp trajectory`: $DATA1 flown as given with its GIS blocks, the 1x1
// solver from the original's fallback slope (100).
py::dict Fly(const Case& c) {
  HistoryRecorder history;
  trajectory::IteratedFlightResult run;
  {
    py::gil_scoped_release release;
    const int fsec = static_cast<int>(c.input.synthesis.Get("FSEC") + 0.1);
    run = trajectory::FlyWithIteration(c.input.trajectory, fsec, trajectory::FlightBudget{}, 100.0,
                                       &history);
  }
  const trajectory::TrajectoryResult& flight = run.flight;
  std::string failure_code, message;
  const std::string input_error = !run.input_error.empty() ? run.input_error : flight.input_error;
  if (!input_error.empty()) {
    failure_code = "invalid_input";
    message = input_error;
  }
  py::list blocks;
  for (const trajectory::GisBlockOutcome& block : run.blocks) {
    py::dict b;
    b["block"] = block.block;
    b["result"] = std::string(trajectory::ToString(block.result));
    b["trajectories"] = block.trajectories;
    b["message"] = block.message;
    blocks.append(std::move(b));
    if (block.result != trajectory::GisStepType::kConverged && failure_code.empty()) {
      failure_code = "gis_" + SnakeCase(trajectory::ToString(block.result));
      message = "GIS block " + std::to_string(block.block) + ": " + block.message;
    }
  }
  if (!flight.succeeded() && failure_code.empty()) {
    failure_code = std::string("flight_") + trajectory::FlightFailureName(flight.failure);
    message = flight.message;
  }
  py::dict out;
  out["title"] = c.input.title;
  out["status"] = failure_code.empty() ? "converged" : "failed";
  out["failure_code"] = failure_code;
  out["message"] = message;
  out["blocks"] = std::move(blocks);
  out["sections_flown"] = flight.sections.size();
  out["t_end_s"] = flight.t_end_s;
  out["max_q_psf"] = flight.max_q_psf;
  out["integration_steps"] = flight.steps;
  out["rhs_evaluations"] = flight.derivative_evaluations;
  const auto outputs = trajectory::AllOutputParameters();
  const py::ssize_t rows = static_cast<py::ssize_t>(history.sections.size());
  const py::ssize_t columns = static_cast<py::ssize_t>(outputs.size());
  py::array_t<double> values({rows, columns});
  std::copy(history.values.begin(), history.values.end(), values.mutable_data());
  out["values"] = std::move(values);
  out["sections"] = py::array_t<std::int32_t>(rows, history.sections.data());
  out["points"] = py::array_t<std::int8_t>(rows, history.points.data());
  return out;
}

// Every output parameter of a flight: (code, name, unit, description).
py::list OutputParameters() {
  py::list out;
  for (const auto& p : trajectory::AllOutputParameters()) {
    out.append(py::make_tuple(p.code, std::string(p.name), std::string(p.unit),
                              std::string(p.description)));
  }
  return out;
}

// The manual unit of a parameter element, "" where the table gives none
// that reads as a unit ("see element"), "-" for a dimensionless one.
std::string ManualUnit(const sweep::ParameterTarget& target) {
  std::string_view unit = target.spec->unit;
  if (const model::ElementNote* note = target.spec->Note(target.flat_index);
      note != nullptr && !note->unit.empty())
    unit = note->unit;
  if (unit == "none") return "-";
  if (unit.find(' ') != std::string_view::npos) return "";
  return std::string(unit);
}

}  // namespace

std::string UnitOf(const std::string& name) {
  if (name.find('.') != std::string::npos) {
    std::string error;
    const auto targets = sweep::ParseTargets(name, &error);
    return targets && !targets->empty() ? ManualUnit(targets->front()) : "";
  }
  return sweep::UnitOfName(name);
}

void BindEngine(py::module_& module) {
  py::class_<Case>(module, "Case",
                   "One SSSP case: title, print flags and the four NAMELIST blocks; "
                   "case['orbiter.C(103)'] reads and sets a parameter by the manual's name")
      .def(py::init<>(), "A case with every parameter at its compiled value")
      .def_property(
          "title", [](const Case& c) { return c.input.title; }, &SetTitle)
      .def("__getitem__", &GetParameter, py::arg("name"))
      .def("__setitem__", &SetParameter, py::arg("name"), py::arg("value"))
      .def(
          "to_json", [](const Case& c) { return input::CaseToJson(c.input).dump(2); },
          "The case as a JSON case (schemas/case.schema.json): the values that differ from the "
          "compiled ones")
      .def(
          "to_deck", [](const Case& c) { return input::WriteDeck({c.input}); },
          "The case as a card deck")
      .def("copy", [](const Case& c) { return Case{c.input}; })
      .def("__copy__", [](const Case& c) { return Case{c.input}; })
      .def("__deepcopy__", [](const Case& c, py::dict) { return Case{c.input}; })
      .def("__eq__", [](const Case& a, const Case& b) { return a.input == b.input; })
      .def("__repr__", [](const Case& c) { return "<sssp.Case '" + c.input.title + "'>"; });
  module.def("read_deck", &ReadDeck, py::arg("path"));
  module.def("read_cases", &ReadCases, py::arg("path"));
  module.def("read_case_of_file", &ReadCaseOfFile, py::arg("path"), py::arg("number"));
  module.def("read_json_text", &ReadJsonText, py::arg("text"), py::arg("name"));
  module.def("synthesize", &Synthesize, py::arg("case"));
  module.def("evaluate_many", &EvaluateMany, py::arg("cases"), py::arg("threads"));
  module.def("fly", &Fly, py::arg("case"));
  module.def("_time_native_synthesis", &TimeNativeSynthesis, py::arg("case"), py::arg("repeats"));
  module.def("output_parameters", &OutputParameters);
  module.def("unit_of", &UnitOf, py::arg("name"));
}

}  // namespace sssp::python
