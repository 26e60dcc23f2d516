// The nominal model as a Python controller sees it (ctrlbench.NominalModel): the controller's own
// copy of the model the run gives it, never the true plant, with M(q), C(q, dq), C(q, dq) v, G(q)
// and P(q) returning new NumPy arrays.
#pragma once

#include <memory>

#include <pybind11/pybind11.h>

#include "core/run/catalogue.hpp"

namespace ctrlbench::python {

struct NominalModel {
  std::unique_ptr<RigidBodyModel> model;
};

void bind_nominal_model(pybind11::module_& module);

}  // namespace ctrlbench::python
