// The study half of sssp._sssp: a study run into a results database as
// `sssp study run` runs it (resumable; Ctrl-C stops it as the CLI's SIGINT
// does: no case starts after it, every finished one is committed, the study
// is marked interrupted), and a stored study read back a chunk of cases at a
// time through the store's one reader (sweep/store/study_reader.h).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <streambuf>
#include <string>
#include <thread>
#include <vector>

#include "engine/input/diagnostics.h"
#include "engine/version/build_info.h"
#include "sweep/analysis/best.h"
#include "sweep/analysis/constraint.h"
#include "sweep/python/bindings.h"
#include "sweep/runner/study_runner.h"
#include "sweep/store/results_store.h"
#include "sweep/store/study_reader.h"
#include "sweep/study/study.h"

namespace sssp::python {
namespace {

// Whole lines written by the runner's progress, kept until the Python
// thread hands them on (it alone may call Python).
class LineQueue final : public std::streambuf {
 public:
  std::deque<std::string> Take() {
    std::lock_guard lock(mutex_);
    return std::exchange(lines_, {});
  }
  void Push(std::string line) {
    std::lock_guard lock(mutex_);
    lines_.push_back(std::move(line));
  }

 protected:
  int_type overflow(int_type c) override {
    if (c == traits_type::eof()) return traits_type::not_eof(c);
    std::lock_guard lock(mutex_);
    if (c == '\n' || c == '\r') {
      if (!partial_.empty()) lines_.push_back(std::exchange(partial_, {}));
    } else {
      partial_.push_back(static_cast<char>(c));
    }
    return c;
  }

 private:
  std::mutex mutex_;
  std::string partial_;
  std::deque<std::string> lines_;
};

struct RunStudyOptions {
  int threads = 0;
  bool extend = false, rerun = false;
  std::string warm_start;  ///< "", "off" or "base"
  double progress_seconds = 10.0;
};

std::string Plural(std::int64_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

// Hands the queued progress lines to `progress` (a callable taking a line).
void Forward(LineQueue& lines, const py::object& progress) {
  for (std::string& line : lines.Take()) {
    if (!progress.is_none()) progress(line);
  }
}

// The study file, with the warm start the caller asked for ("" keeps the file's).
sweep::Study ReadStudyToRun(const std::filesystem::path& file, const RunStudyOptions& run_options) {
  sweep::Study study = sweep::ReadStudyFile(file);
  if (run_options.warm_start.empty()) return study;
  const std::optional<sweep::WarmStartMode> mode =
      sweep::ParseWarmStartMode(run_options.warm_start);
  if (!mode) {
    throw input::InputError(
        {{input::Severity::kError,
          {file.string(), 0, 0},
          "warm_start",
          "expected \"off\" or \"base\", not \"" + run_options.warm_start + "\""}});
  }
  sweep::SetWarmStart(&study, *mode);
  return study;
}

// The runner's options: progress lines into `progress` (never a terminal's
// rewritten line), stopped by `stop`.
sweep::RunOptions RunnerOptions(const sweep::Study& study, const RunStudyOptions& run_options,
                                std::ostream* progress, std::atomic<bool>* stop) {
  sweep::RunOptions options;
  options.threads = run_options.threads;
  options.mode = study.mode;
  options.budget = study.budget;
  options.progress = progress;
  options.progress_is_terminal = false;
  options.progress_seconds = run_options.progress_seconds;
  options.stop = stop;
  return options;
}

sweep::RegisterOptions RegistrationOptions(const RunStudyOptions& run_options) {
  sweep::RegisterOptions registration;
  registration.extend = run_options.extend;
  registration.rerun = run_options.rerun;
  registration.engine_version = std::string(GetBuildInfo().version);
  return registration;
}

// What the runner's thread leaves for the Python thread, all of it set
// before `finished` is.
struct BackgroundRun {
  sweep::StudyRunOutcome run;
  std::optional<sweep::StudyReport> report;
  std::exception_ptr failure;
  std::mutex mutex;
  std::condition_variable finished_changed;
  bool finished = false;

  // Waits up to `period` for the end of the run, without the GIL; true once it ended.
  bool WaitWithoutGil(std::chrono::milliseconds period) {
    py::gil_scoped_release release;
    std::unique_lock lock(mutex);
    return finished_changed.wait_for(lock, period, [&] { return finished; });
  }
};

// The body of the runner's thread: registration, then every pending case,
// then the study's counts; any exception is kept for the Python thread.
void RunInStore(const sweep::Study& study, const std::filesystem::path& db,
                const sweep::RegisterOptions& registration, const sweep::RunOptions& options,
                LineQueue& lines, BackgroundRun& out) {
  try {
    sweep::ResultsStore store(db);
    if (!store.open_note().empty()) lines.Push(store.open_note());
    out.run = sweep::RunStudyInStore(
        study, store, registration, options,
        [&](const sweep::RegisterResult& registered, std::int64_t to_run) {
          lines.Push("study " + study.name + ": " + Plural(registered.total_cases, "case") + ", " +
                     std::to_string(registered.total_cases - to_run) + " already stored, " +
                     std::to_string(to_run) + " to run");
        });
    if (out.run.registered.outcome != sweep::Registration::kRefused)
      out.report = store.Report(study.name);
  } catch (...) {
    out.failure = std::current_exception();
  }
  std::lock_guard lock(out.mutex);
  out.finished = true;
  out.finished_changed.notify_all();
}

// Waits for the run to end, taking the GIL back every tenth of a second to
// hand on progress and to let Python see a signal. A KeyboardInterrupt
// (Ctrl-C), or an exception the progress callback raised, sets `stop` as
// the CLI's first SIGINT does, and is returned to be raised once the run ended.
std::optional<py::error_already_set> AwaitRun(BackgroundRun& background, LineQueue& lines,
                                              const py::object& progress, std::atomic<bool>& stop) {
  std::optional<py::error_already_set> interrupt;
  for (;;) {
    const bool done = background.WaitWithoutGil(std::chrono::milliseconds(100));
    if (!interrupt && PyErr_CheckSignals() != 0) {
      interrupt.emplace();  // takes the KeyboardInterrupt Python raised
      stop = true;
    }
    if (!interrupt) {
      try {
        Forward(lines, progress);
      } catch (py::error_already_set& e) {
        interrupt.emplace(std::move(e));  // the callback raised: stop as for a signal
        stop = true;
      }
    }
    if (done) return interrupt;
  }
}

// A refused registration is bad input (InputError naming the study file); a
// database fault during the run a StoreError saying what was committed.
void ThrowRunFailures(const std::filesystem::path& file, const std::filesystem::path& db,
                      const sweep::StudyRunOutcome& run) {
  if (run.registered.outcome == sweep::Registration::kRefused) {
    throw input::InputError(
        {{input::Severity::kError, {file.string(), 0, 0}, "", run.registered.message}});
  }
  const sweep::RunSummary& summary = run.summary;
  if (!summary.store_error.empty()) {
    throw sweep::StoreError(db.string() + ": " + summary.store_error + "; " +
                            std::to_string(summary.evaluated) + " cases of this run are committed");
  }
}

// run_study's summary (sssp.run_study documents the keys).
py::dict RunSummaryDict(const sweep::Study& study, const BackgroundRun& background) {
  const sweep::StudyRunOutcome& run = background.run;
  const sweep::RunSummary& summary = run.summary;
  py::dict out;
  out["study"] = study.name;
  out["total_cases"] = run.registered.total_cases;
  out["to_run"] = run.to_run;
  out["evaluated"] = summary.evaluated;
  out["converged"] = summary.converged;
  out["failed"] = summary.failed;
  out["failures"] = summary.failures;
  out["already_stored"] = summary.already_stored;
  out["interrupted"] = summary.interrupted;
  out["complete"] = run.complete;
  out["wall_s"] = summary.wall_s;
  out["warm_start_note"] = run.warm_start_note;
  out["registration_note"] = run.registered.note;
  out["pending"] = background.report ? background.report->pending : std::int64_t{-1};
  return out;
}

// `sssp study run STUDY --db DB`: registration, then every pending case, on a
// thread of its own while this (the Python) thread waits without the GIL
// (AwaitRun). A KeyboardInterrupt (Ctrl-C) stops the run as the CLI's first
// SIGINT does; the run is then raised as sssp.Interrupted.
py::dict RunStudy(const std::filesystem::path& file, const std::filesystem::path& db,
                  const RunStudyOptions& run_options, const py::object& progress) {
  const sweep::Study study = ReadStudyToRun(file, run_options);
  LineQueue lines;
  std::ostream progress_stream(&lines);
  std::atomic<bool> stop{false};
  const sweep::RunOptions options = RunnerOptions(study, run_options, &progress_stream, &stop);
  const sweep::RegisterOptions registration = RegistrationOptions(run_options);
  BackgroundRun background;
  std::thread runner([&] { RunInStore(study, db, registration, options, lines, background); });
  std::optional<py::error_already_set> interrupt = AwaitRun(background, lines, progress, stop);
  runner.join();
  if (background.failure) std::rethrow_exception(background.failure);
  if (!interrupt) Forward(lines, progress);
  ThrowRunFailures(file, db, background.run);
  py::dict out = RunSummaryDict(study, background);
  // A stop the callback or a signal asked for is the caller's error, raised
  // as sssp.Interrupted with what was stored; one a callback raised for its
  // own reasons passes through as it was.
  if (interrupt) {
    if (interrupt->matches(PyExc_KeyboardInterrupt)) {
      py::module_::import("sssp._errors").attr("raise_interrupted")(out);
    }
    throw std::move(*interrupt);
  }
  return out;
}

std::vector<std::string> StudyNames(const std::filesystem::path& db) {
  return OpenForReading(db)->StudyNames();
}

std::string ResolveName(const std::filesystem::path& db, const std::string& name) {
  auto store = OpenForReading(db);
  std::string error;
  const std::string resolved = sweep::ResolveStudyName(*store, name, &error);
  if (resolved.empty()) throw py::key_error(db.string() + ": " + error);
  return resolved;
}

// One stored study's cases, read a chunk at a time: a read-only connection
// and the reader's cursor over the study's table. Each chunk is columns
// (NumPy arrays and lists), which the package turns into a DataFrame.
class StudyCursor {
 public:
  StudyCursor(const std::filesystem::path& db, const std::string& name,
              const std::vector<std::string>& variables, const std::vector<std::string>& metrics)
      : store_(OpenForReading(db)) {
    sweep::StudySelection selection;
    selection.variables = variables;
    selection.metrics = metrics;
    std::string error;
    reader_ = sweep::StudyReader::Open(*store_, name, selection, &error);
    if (!reader_) throw py::key_error(db.string() + ": " + error);
  }

  py::dict Header() const {
    const sweep::StudyHeader& h = reader_->header();
    py::dict out;
    out["study_id"] = h.study_id;
    out["name"] = h.name;
    out["mode"] = h.mode;
    out["status"] = h.status;
    out["design_type"] = h.design_type;
    out["variables"] = h.read_variables;
    out["metrics"] = h.read_metrics;
    out["all_variables"] = h.variables;
    out["all_metrics"] = h.metrics;
    out["levels"] = h.levels;
    out["base_values"] = h.base_values;
    return out;
  }

  // Up to `count` further cases as columns; None after the last.
  py::object Next(std::int64_t count) {
    const sweep::StudyHeader& h = reader_->header();
    const std::size_t n_variables = h.read_variables.size(), n_metrics = h.read_metrics.size();
    constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();
    std::vector<std::int64_t> case_index;
    std::vector<std::string> identity, role, role_variable, status, failure_code;
    std::vector<double> variables, metrics;
    {
      py::gil_scoped_release release;
      while (!at_end_ && static_cast<std::int64_t>(case_index.size()) < count) {
        // Asked again after its end, the reader's statement would start over.
        if (!reader_->Next(case_)) {
          at_end_ = true;
          break;
        }
        case_index.push_back(case_.case_index);
        identity.push_back(case_.identity);
        role.emplace_back(sweep::RoleText(case_.role));
        role_variable.push_back(case_.role_variable);
        status.emplace_back(sweep::StatusText(case_.status));
        failure_code.push_back(case_.failure_code);
        for (std::size_t k = 0; k < n_variables; ++k) {
          variables.push_back(k < case_.variable_values.size() && case_.variable_values[k]
                                  ? *case_.variable_values[k]
                                  : kMissing);
        }
        for (std::size_t k = 0; k < n_metrics; ++k) {
          metrics.push_back(k < case_.metric_values.size() && case_.metric_values[k]
                                ? *case_.metric_values[k]
                                : kMissing);
        }
      }
    }
    if (case_index.empty()) return py::none();
    const py::ssize_t rows = static_cast<py::ssize_t>(case_index.size());
    py::dict out;
    out["case_index"] = py::array_t<std::int64_t>(rows, case_index.data());
    out["identity"] = identity;
    out["role"] = role;
    out["role_variable"] = role_variable;
    out["status"] = status;
    out["failure_code"] = failure_code;
    py::array_t<double> variable_array({rows, static_cast<py::ssize_t>(n_variables)});
    std::copy(variables.begin(), variables.end(), variable_array.mutable_data());
    py::array_t<double> metric_array({rows, static_cast<py::ssize_t>(n_metrics)});
    std::copy(metrics.begin(), metrics.end(), metric_array.mutable_data());
    out["variables"] = std::move(variable_array);
    out["metrics"] = std::move(metric_array);
    return out;
  }

 private:
  std::unique_ptr<sweep::ResultsStore> store_;
  std::optional<sweep::StudyReader> reader_;  ///< holds a statement on store_: declared after it
  sweep::StoredCase case_;
  bool at_end_ = false;
};

// `sssp best --metric M [--constraint C ...] -n N`: the best feasible designs
// by one metric, as columns; an unknown metric or a bad constraint is a
// ValueError naming it.
py::dict FindBest(const std::filesystem::path& db, const std::string& name,
                  const std::string& metric, bool maximize,
                  const std::vector<std::string>& constraint_texts, int count) {
  std::vector<sweep::MetricConstraint> constraints;
  for (const std::string& text : constraint_texts) {
    std::string error;
    std::optional<sweep::MetricConstraint> constraint = sweep::ParseConstraint(text, &error);
    if (!constraint) throw py::value_error(text + ": " + error);
    constraints.push_back(std::move(*constraint));
  }
  auto store = OpenForReading(db);
  sweep::StudySelection selection;
  selection.metrics = sweep::DesignMetrics({metric}, constraints);
  std::string error;
  std::optional<sweep::StudyReader> reader =
      sweep::StudyReader::Open(*store, name, selection, &error);
  if (!reader) throw py::value_error(db.string() + ": " + error);
  std::optional<sweep::DesignTable> table;
  {
    py::gil_scoped_release release;
    table = sweep::FindBest(*reader, metric,
                            maximize ? sweep::Sense::kMaximize : sweep::Sense::kMinimize,
                            constraints, count, &error);
  }
  if (!table) throw py::value_error(db.string() + ": " + error);
  py::dict out;
  out["variables"] = table->variables;
  out["objectives"] = table->objectives;
  std::vector<std::string> constraint_columns;
  for (const sweep::MetricConstraint& c : table->constraints) constraint_columns.push_back(c.text);
  out["constraints"] = constraint_columns;
  py::dict counts;
  counts["cases"] = table->counts.cases;
  counts["converged"] = table->counts.converged;
  counts["failed"] = table->counts.failed;
  counts["pending"] = table->counts.pending;
  counts["feasible"] = table->counts.feasible;
  out["counts"] = counts;
  py::list rows;
  for (const sweep::RankedDesign& d : table->rows) {
    rows.append(py::make_tuple(d.case_index, d.identity, std::string(sweep::StatusText(d.status)),
                               d.variables, d.objectives, d.margins));
  }
  out["rows"] = rows;
  return out;
}

}  // namespace

void BindStudies(py::module_& module) {
  module.def("find_best", &FindBest, py::arg("db"), py::arg("name"), py::arg("metric"),
             py::arg("maximize"), py::arg("constraints"), py::arg("count"));
  py::class_<RunStudyOptions>(module, "RunStudyOptions")
      .def(py::init<>())
      .def_readwrite("threads", &RunStudyOptions::threads)
      .def_readwrite("extend", &RunStudyOptions::extend)
      .def_readwrite("rerun", &RunStudyOptions::rerun)
      .def_readwrite("warm_start", &RunStudyOptions::warm_start)
      .def_readwrite("progress_seconds", &RunStudyOptions::progress_seconds);
  module.def("run_study", &RunStudy, py::arg("path"), py::arg("db"), py::arg("options"),
             py::arg("progress"));
  module.def("study_names", &StudyNames, py::arg("db"));
  module.def("resolve_study_name", &ResolveName, py::arg("db"), py::arg("name"));
  py::class_<StudyCursor>(module, "StudyCursor")
      .def(py::init<const std::filesystem::path&, const std::string&,
                    const std::vector<std::string>&, const std::vector<std::string>&>(),
           py::arg("db"), py::arg("name"), py::arg("variables"), py::arg("metrics"))
      .def("header", &StudyCursor::Header)
      .def("next", &StudyCursor::Next, py::arg("count"));
}

}  // namespace sssp::python
