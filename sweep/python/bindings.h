// The pieces of the extension module sssp._sssp (docs/python.md): the engine
// (cases, the synthesis, a flight) and the studies (running one into a
// results database, reading one back a chunk at a time). The Python package
// sssp (sweep/python/sssp) wraps what these return in its own classes.
#pragma once

#include <pybind11/pybind11.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "engine/input/diagnostics.h"
#include "sweep/store/results_store.h"

namespace sssp::python {

namespace py = pybind11;

/// Binds Case, read_*, synthesize, fly, evaluate_many and the parameter look-ups.
void BindEngine(py::module_& module);
/// Binds run_study, study_names and StudyCursor.
void BindStudies(py::module_& module);
/// Binds sensitivity_json and trade_json (`sssp sensitivity`, `sssp trade`).
void BindAnalysis(py::module_& module);

/// Each diagnostic as the tuple sssp._errors.Diagnostic takes: (severity,
/// file, line, column, parameter, message, text), text being Format()'s line.
py::list DiagnosticTuples(const std::vector<input::Diagnostic>& diagnostics);

/// Issues each warning as a Python sssp.InputWarning (warnings.warn), so that
/// a notebook shows it and `warnings.simplefilter("error")` can refuse it.
void WarnAll(const std::vector<input::Diagnostic>& warnings);

/// A results database opened for reading; what opening it did that its user
/// should hear of (a schema 1 conversion: ResultsStore::open_note) is issued
/// as a Python UserWarning, as the CLI prints it.
std::unique_ptr<sweep::ResultsStore> OpenForReading(const std::filesystem::path& db);

/// The unit of a study column or case parameter: the unit its name ends in
/// ("glow_lb" -> "lb", "staging_q_psf" -> "psf"), else the manual unit of the
/// parameter it names ("orbiter.C(103)" -> "lb") or that its built-in alias
/// stands for; "-" for a dimensionless one, "" when none is known.
std::string UnitOf(const std::string& name);

}  // namespace sssp::python
