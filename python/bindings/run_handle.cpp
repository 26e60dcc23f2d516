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
  handle->entry = run_entry(handle->spec, handle->result, false).dump();
  return handle;
}

namespace {

/// A read-only array over `rows` x `columns` row-major doubles at `data`, owned by `owner`: no
/// copy, and the owner lives as long as the array.
py::array view(const double* data, Eigen::Index rows, Eigen::Index columns,
               const py::handle& owner) {
  const auto r = static_cast<py::ssize_t>(rows);
  const auto c = static_cast<py::ssize_t>(columns);
  const auto item = static_cast<py::ssize_t>(sizeof(double));
  py::array array(py::dtype::of<double>(), {r, c}, {c * item, item}, data, owner);
  array.attr("setflags")(py::arg("write") = false);
  return array;
}

/// One of the log's matrices, or None for a run without a log (it could not be built).
template <typename Select>
py::object log_view(const py::object& self, Select select) {
  const auto& handle = self.cast<const RunHandle&>();
  if (!handle.result.log) return py::none();
  const auto matrix = select(*handle.result.log);
  return view(matrix.data(), matrix.rows(), matrix.cols(), self);
}

}  // namespace

void bind_run_handle(py::module_& module) {
  using Log = TrajectoryLog;
  py::class_<RunHandle, std::shared_ptr<RunHandle>>(module, "RunHandle")
      .def_property_readonly("id", [](const RunHandle& h) { return h.result.id; })
      .def_property_readonly("entry", [](const RunHandle& h) { return h.entry; })
      .def_property_readonly("resolved",
                             [](const RunHandle& h) { return h.spec.resolved_json().dump(); })
      .def_property_readonly("wall_seconds",
                             [](const RunHandle& h) { return h.result.wall_seconds; })
      .def_property_readonly("has_log", [](const RunHandle& h) { return h.result.log.has_value(); })
      .def_property_readonly("t",
                             [](const py::object& self) -> py::object {
                               const auto& handle = self.cast<const RunHandle&>();
                               if (!handle.result.log) return py::none();
                               const std::vector<double>& t = handle.result.log->time();
                               py::array array(
                                   py::dtype::of<double>(), {static_cast<py::ssize_t>(t.size())},
                                   {static_cast<py::ssize_t>(sizeof(double))}, t.data(), self);
                               array.attr("setflags")(py::arg("write") = false);
                               return array;
                             })
      .def_property_readonly(
          "q", [](const py::object& s) { return log_view(s, [](const Log& l) { return l.q(); }); })
      .def_property_readonly(
          "dq",
          [](const py::object& s) { return log_view(s, [](const Log& l) { return l.dq(); }); })
      .def_property_readonly(
          "qd",
          [](const py::object& s) { return log_view(s, [](const Log& l) { return l.qd(); }); })
      .def_property_readonly(
          "dqd",
          [](const py::object& s) { return log_view(s, [](const Log& l) { return l.dqd(); }); })
      .def_property_readonly(
          "u",
          [](const py::object& s) { return log_view(s, [](const Log& l) { return l.torque(); }); })
      .def_property_readonly("u_cmd",
                             [](const py::object& s) {
                               return log_view(s,
                                               [](const Log& l) { return l.commanded_torque(); });
                             })
      .def_property_readonly("states",
                             [](const py::object& s) {
                               return log_view(s,
                                               [](const Log& l) { return l.controller_state(); });
                             })
      .def_property_readonly(
          "signals",
          [](const py::object& s) { return log_view(s, [](const Log& l) { return l.signals(); }); })
      .def_property_readonly("e",
                             [](const RunHandle& h) -> py::object {
                               // e = q - qd is not stored: a new array (a copy by nature).
                               if (!h.result.log) return py::none();
                               const TrajectoryLog::RowMatrix e = h.result.log->error();
                               py::array_t<double> out({e.rows(), e.cols()});
                               std::copy(e.data(), e.data() + e.size(), out.mutable_data());
                               return out;
                             })
      .def_property_readonly("state_names", [](const RunHandle& h) { return h.result.state_names; })
      .def_property_readonly("signal_names",
                             [](const RunHandle& h) { return h.result.signal_names; });
}

}  // namespace ctrlbench::python
