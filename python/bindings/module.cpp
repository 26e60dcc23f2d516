// ctrlbench._ctrlbench: the C++ half of the Python package ctrlbench (python/ctrlbench/). Input
// errors become ctrlbench.SuiteError with the message and its parts as attributes.
#include <pybind11/pybind11.h>

#include "core/error.hpp"
#include "core/report/build_info.hpp"
#include "python/bindings/bindings.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_ctrlbench, module) {
  module.doc() = "The C++ half of the ctrlbench package: import ctrlbench, not this module.";
  module.attr("version") = ctrlbench::build_info::version();
  module.attr("git_commit") = ctrlbench::build_info::git_commit();

  py::register_exception_translator([](std::exception_ptr pending) {
    try {
      if (pending) std::rethrow_exception(pending);
    } catch (const ctrlbench::InputError& error) {
      const py::object suite_error = py::module_::import("ctrlbench._errors").attr("SuiteError");
      const py::object line = error.line() > 0 ? py::object(py::int_(error.line())) : py::none();
      const py::object instance =
          suite_error(error.what(), error.file(), line, error.json_path(), error.detail());
      PyErr_SetObject(suite_error.ptr(), instance.ptr());
    }
  });

  ctrlbench::python::bind_run_handle(module);
  ctrlbench::python::bind_suites(module);
  ctrlbench::python::bind_catalogue(module);
}
