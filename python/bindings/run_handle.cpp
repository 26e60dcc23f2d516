#include "python/bindings/run_handle.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "python/bindings/bindings.hpp"

namespace py = pybind11;

namespace ctrlbench::python {

std::shared_ptr<RunHandle> make_run_handle(const RunSpec& spec, RunResult&& result) {
  auto handle = std::make_shared<RunHandle>();
  handle->spec = spec;
  handle->result = std::move(result);
  handle->entry = run_entry(handle->spec, handle->result, false);
  return handle;
}

namespace {

/// A read-only array of `shape` over the row-major doubles at `data`, owned by `owner`: no copy,
/// and the owner lives as long as the array.
py::array read_only_view(const double* data, const std::vector<py::ssize_t>& shape,
                         const py::handle& owner) {
  std::vector<py::ssize_t> strides(shape.size(), static_cast<py::ssize_t>(sizeof(double)));
  for (std::size_t d = shape.size() - 1; d > 0; --d) strides[d - 1] = strides[d] * shape[d];
  py::array array(py::dtype::of<double>(), shape, strides, data, owner);
  array.attr("setflags")(py::arg("write") = false);
  return array;
}

/// The logged matrices, one row per sample, by their names in Python.
using LogMatrix = TrajectoryLog::ConstView (TrajectoryLog::*)() const;
const std::pair<const char*, LogMatrix> kLogMatrices[] = {
    {"q", &TrajectoryLog::q},
    {"dq", &TrajectoryLog::dq},
    {"qd", &TrajectoryLog::qd},
    {"dqd", &TrajectoryLog::dqd},
    {"u", &TrajectoryLog::torque},
    {"u_cmd", &TrajectoryLog::commanded_torque},
    {"states", &TrajectoryLog::controller_state},
    {"signals", &TrajectoryLog::signals}};

}  // namespace

void bind_run_handle(py::module_& module) {
  auto run_handle =
      py::class_<RunHandle, std::shared_ptr<RunHandle>>(module, "RunHandle")
          .def_property_readonly("id", [](const RunHandle& h) { return h.result.id; })
          .def_property_readonly("entry", [](const RunHandle& h) { return h.entry.dump(); })
          .def_property_readonly("resolved",
                                 [](const RunHandle& h) { return h.spec.resolved_json().dump(); })
          .def_property_readonly("state_names",
                                 [](const RunHandle& h) { return h.result.state_names; })
          .def_property_readonly("signal_names",
                                 [](const RunHandle& h) { return h.result.signal_names; })
          .def_property_readonly("t", [](const py::object& self) -> py::object {
            const auto& handle = self.cast<const RunHandle&>();
            if (!handle.result.log) return py::none();  // the run could not be built
            const std::vector<double>& t = handle.result.log->time();
            return read_only_view(t.data(), {static_cast<py::ssize_t>(t.size())}, self);
          });
  for (const auto& [name, matrix] : kLogMatrices) {
    run_handle.def_property_readonly(name, [matrix = matrix](const py::object& self) -> py::object {
      const auto& handle = self.cast<const RunHandle&>();
      if (!handle.result.log) return py::none();
      const TrajectoryLog::ConstView view = (*handle.result.log.*matrix)();
      return read_only_view(view.data(), {view.rows(), view.cols()}, self);
    });
  }
  // e = q - qd is not stored: a new array (a copy by nature).
  run_handle.def_property_readonly("e", [](const RunHandle& h) -> py::object {
    if (!h.result.log) return py::none();
    const TrajectoryLog::RowMatrix e = h.result.log->error();
    py::array_t<double> out({e.rows(), e.cols()});
    std::copy(e.data(), e.data() + e.size(), out.mutable_data());
    return out;
  });
}

}  // namespace ctrlbench::python
