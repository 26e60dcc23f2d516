#include "python/bindings/nominal_model.hpp"

#include <fmt/format.h>
#include <pybind11/eigen.h>

namespace py = pybind11;

namespace ctrlbench::python {

namespace {

/// A joint-space vector argument, checked against the model's dof.
void require_dof(const NominalModel& model, const Vector& v, const char* name) {
  if (v.size() != model.model->dof()) {
    throw py::value_error(fmt::format("{} has {} entries; the model has {} joints", name, v.size(),
                                      model.model->dof()));
  }
}

}  // namespace

void bind_nominal_model(py::module_& module) {
  py::class_<NominalModel>(module, "NominalModel",
                           "The nominal model a controller is configured with (never the true "
                           "plant). Every method returns a new array.")
      .def_property_readonly("dof", [](const NominalModel& m) { return m.model->dof(); })
      .def(
          "mass_matrix",
          [](const NominalModel& m, const Vector& q) {
            require_dof(m, q, "q");
            Matrix mass(m.model->dof(), m.model->dof());
            m.model->mass_matrix(q, mass);
            return mass;
          },
          py::arg("q"), "M(q) [kg m^2], dof x dof")
      .def(
          "coriolis_matrix",
          [](const NominalModel& m, const Vector& q, const Vector& dq) {
            require_dof(m, q, "q");
            require_dof(m, dq, "dq");
            Matrix coriolis(m.model->dof(), m.model->dof());
            m.model->coriolis_matrix(q, dq, coriolis);
            return coriolis;
          },
          py::arg("q"), py::arg("dq"), "C(q, dq) in the Christoffel form, dof x dof")
      .def(
          "coriolis_product",
          [](const NominalModel& m, const Vector& q, const Vector& dq, const Vector& v) {
            require_dof(m, q, "q");
            require_dof(m, dq, "dq");
            require_dof(m, v, "v");
            Vector out(m.model->dof());
            m.model->coriolis_product(q, dq, v, out);
            return out;
          },
          py::arg("q"), py::arg("dq"), py::arg("v"), "C(q, dq) v [N m]")
      .def(
          "gravity",
          [](const NominalModel& m, const Vector& q) {
            require_dof(m, q, "q");
            Vector gravity(m.model->dof());
            m.model->gravity(q, gravity);
            return gravity;
          },
          py::arg("q"), "G(q) [N m]")
      .def(
          "potential_energy",
          [](const NominalModel& m, const Vector& q) {
            require_dof(m, q, "q");
            return m.model->potential_energy(q);
          },
          py::arg("q"), "P(q) [J], with G = dP/dq");
}

}  // namespace ctrlbench::python
