// A controller written in Python (a subclass of ctrlbench.Controller, python/ctrlbench/
// _controller.py) behind the C++ Controller interface, so that every run, suite, sweep and timing
// uses it like a built-in. Its registry entry has origin "python".
//
// compute() takes the GIL, copies q, dq, the reference and the state into new NumPy arrays (a
// Python object may keep them), calls the object's compute and copies the torque and the state
// derivative back. That is not real-time safe, and is not meant to be: it is a prototype's path.
// An exception raised in Python becomes a std::runtime_error carrying the traceback text, which
// the closed loop turns into an "error" run (core/sim/closed_loop_system.cpp); the other runs go
// on.
#pragma once

#include <memory>
#include <string>

#include <pybind11/pybind11.h>

#include "core/run/catalogue.hpp"

namespace ctrlbench::python {

/// What every instance of one registered Python controller shares: its name, its parameter
/// schema and the Python class. Hidden, as pybind11's own types are: it holds one.
struct [[gnu::visibility("hidden")]] PythonControllerType {
  std::string name;
  std::string summary;
  ParameterSchema schema;
  pybind11::object python_class;

  PythonControllerType(std::string name, std::string summary, ParameterSchema schema,
                       pybind11::object python_class);
  ~PythonControllerType();
  PythonControllerType(const PythonControllerType&) = delete;
  PythonControllerType& operator=(const PythonControllerType&) = delete;
};

/// \brief Registers `type` under its name, origin "python". A name a built-in or a plugin holds
/// is refused (std::invalid_argument); a Python controller's name is replaced (a notebook cell run
/// again).
void register_python_controller(std::shared_ptr<const PythonControllerType> type);

/// Removes every Python controller from the registry (at interpreter exit, while Python objects
/// can still be released).
void forget_python_controllers();

}  // namespace ctrlbench::python
