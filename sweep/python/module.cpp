// sssp._sssp: the extension module under the Python package sssp
// (docs/python.md). C++ exceptions become the package's own Python
// exceptions here, with what a caller needs to act on them as attributes.
#include <pybind11/pybind11.h>

#include <exception>
#include <string>

#include "engine/input/diagnostics.h"
#include "engine/version/build_info.h"
#include "sweep/python/bindings.h"
#include "sweep/store/sqlite.h"

namespace sssp::python {
namespace {

// Raises sssp._errors.<name>(*args): the classes live in Python so that they
// pickle, print and subclass as Python users expect.
void RaisePython(const char* name, const py::tuple& args) {
  const py::object type = py::module_::import("sssp._errors").attr(name);
  const py::object error = type(*args);
  PyErr_SetObject(type.ptr(), error.ptr());
}

void TranslateErrors(std::exception_ptr thrown) {
  try {
    if (thrown) std::rethrow_exception(thrown);
  } catch (const input::InputError& e) {
    RaisePython("InputError", py::make_tuple(DiagnosticTuples(e.errors())));
  } catch (const sweep::StoreError& e) {
    RaisePython("StoreError", py::make_tuple(e.what(), e.extended_code()));
  }
}

}  // namespace

py::list DiagnosticTuples(const std::vector<input::Diagnostic>& diagnostics) {
  py::list out;
  for (const input::Diagnostic& d : diagnostics) {
    out.append(py::make_tuple(d.severity == input::Severity::kError ? "error" : "warning",
                              d.position.file, d.position.line, d.position.column, d.parameter,
                              d.message, d.Format()));
  }
  return out;
}

void WarnAll(const std::vector<input::Diagnostic>& warnings) {
  if (warnings.empty()) return;
  py::module_::import("sssp._errors").attr("warn_all")(DiagnosticTuples(warnings));
}

std::unique_ptr<sweep::ResultsStore> OpenForReading(const std::filesystem::path& db) {
  std::unique_ptr<sweep::ResultsStore> store = sweep::ResultsStore::OpenReadOnly(db);
  if (!store->open_note().empty()) py::module_::import("warnings").attr("warn")(store->open_note());
  return store;
}

}  // namespace sssp::python

PYBIND11_MODULE(_sssp, module) {
  namespace py = pybind11;
  module.doc() = "The SSSP engine and results database (the C++ half of the sssp package)";
  py::register_exception_translator(&sssp::python::TranslateErrors);
  const sssp::BuildInfo& build = sssp::GetBuildInfo();
  module.attr("version") = std::string(build.version);
  module.attr("commit") = std::string(build.commit);
  module.attr("build_type") = std::string(build.build_type);
  module.attr("compiler") = std::string(build.compiler);
  module.attr("build_description") = sssp::DescribeBuild();
  sssp::python::BindEngine(module);
  sssp::python::BindStudies(module);
  sssp::python::BindAnalysis(module);
}
