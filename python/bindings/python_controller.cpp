#include "python/bindings/python_controller.hpp"

#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <pybind11/numpy.h>

#include "python/bindings/interruptible.hpp"
#include "python/bindings/nominal_model.hpp"

namespace py = pybind11;

namespace ctrlbench::python {

namespace {

/// Drops a Python reference from code that may hold no GIL (a worker thread ending a run) or run
/// after the interpreter has gone (the registry's static destructor): there is then nothing left
/// to free it, and the reference is let go.
void release(py::object& object) {
  if (!object) return;
  if (Py_IsInitialized() == 0) {
    object.release();
    return;
  }
  const py::gil_scoped_acquire gil;
  object = py::object();
}

/// A simulation worker thread has no Python thread state. pybind11 would make one each time it
/// takes the GIL and destroy it after, which costs more than a Python update; this makes one on
/// the thread's first update and keeps it (without the GIL) until the thread ends.
class PythonThreadState {
 public:
  PythonThreadState() : gil_state_(PyGILState_Ensure()), thread_state_(PyEval_SaveThread()) {}
  ~PythonThreadState() {
    if (Py_IsInitialized() == 0) return;
    PyEval_RestoreThread(thread_state_);
    PyGILState_Release(gil_state_);
  }
  PythonThreadState(const PythonThreadState&) = delete;
  PythonThreadState& operator=(const PythonThreadState&) = delete;

 private:
  PyGILState_STATE gil_state_;
  PyThreadState* thread_state_;
};

/// Called without the GIL, before taking it in an update.
void keep_thread_state() { static thread_local const PythonThreadState state; }

py::array_t<double> to_numpy(const ConstVectorRef& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

/// The traceback of the Python exception being handled, as Python prints it.
std::string traceback_text(py::error_already_set& error) {
  try {
    const py::object lines =
        py::module_::import("traceback")
            .attr("format_exception")(error.type(), error.value(), error.trace());
    return py::str("").attr("join")(lines).cast<std::string>();
  } catch (const py::error_already_set&) {
    return error.what();
  }
}

/// Copies a value Python returned into `out`, which has the size the law must produce.
void copy_result(const py::handle& value, VectorRef out, const std::string& controller,
                 const char* what) {
  const auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!array) {
    PyErr_Clear();
    throw std::runtime_error(
        fmt::format("controller '{}': compute() returned a {} that is no "
                    "array of numbers; expected {} numbers",
                    controller, what, out.size()));
  }
  if (array.ndim() > 1) {
    // A 1-tuple (u,) reads as an array of shape (1, n): its size alone would look right.
    std::vector<long> shape(array.shape(), array.shape() + array.ndim());
    throw std::runtime_error(fmt::format(
        "controller '{}': compute() returned a {} of shape ({}); expected a flat array of {} "
        "numbers (return u, or the pair (u, state_derivative))",
        controller, what, fmt::join(shape, ", "), out.size()));
  }
  if (array.size() != out.size()) {
    throw std::runtime_error(
        fmt::format("controller '{}': compute() returned a {} of {} "
                    "entries; expected {}",
                    controller, what, array.size(), out.size()));
  }
  std::copy(array.data(), array.data() + array.size(), out.data());
}

class PythonController final : public Controller {
 public:
  explicit PythonController(std::shared_ptr<const PythonControllerType> type)
      : type_(std::move(type)) {}

  ~PythonController() override {
    release(compute_);
    release(signals_);
    release(reference_type_);
    release(instance_);
  }
  PythonController(const PythonController&) = delete;
  PythonController& operator=(const PythonController&) = delete;

  std::string name() const override { return type_->name; }
  const ParameterSchema& schema() const override { return type_->schema; }

  void configure(const nlohmann::json& params, const RigidBodyModel& nominal) override {
    configure(params, nominal, ControllerDesign{});
  }

  void configure(const nlohmann::json& params, const RigidBodyModel& nominal,
                 const ControllerDesign& design) override {
    const py::gil_scoped_acquire gil;
    try {
      py::object instance = type_->python_class();
      const py::object loads = py::module_::import("json").attr("loads");
      instance.attr("torque_limit") = design.torque_limit.size() > 0
                                          ? py::object(to_numpy(design.torque_limit))
                                          : py::object(py::none());
      instance.attr("configure")(loads(params.dump()), NominalModel{nominal.clone()});
      adopt(std::move(instance), nominal.dof());
    } catch (py::error_already_set& error) {
      throw std::runtime_error(fmt::format("controller '{}': configure() raised:\n{}", type_->name,
                                           traceback_text(error)));
    }
  }

  Eigen::Index state_size() const override {
    return static_cast<Eigen::Index>(state_names_.size());
  }

  void initial_state(VectorRef state) const override { state = initial_state_; }

  void compute(const ControllerInput& in, ControllerOutput& out) const override {
    // Ctrl-C stops at the next update, not at the next log instant: a slow Python update
    // between two log instants would otherwise hold the interrupt for seconds.
    if (interrupt_requested()) throw std::runtime_error("interrupted by a signal");
    keep_thread_state();
    const py::gil_scoped_acquire gil;
    try {
      const py::object result =
          compute_(in.t, to_numpy(in.q), to_numpy(in.dq), reference(in), to_numpy(in.state));
      // (u, state_derivative), or u alone for a law without internal states.
      const bool pair = py::isinstance<py::tuple>(result) && py::len(result) == 2 &&
                        !py::isinstance<py::float_>(result[py::int_(0)]) &&
                        !py::isinstance<py::int_>(result[py::int_(0)]);
      copy_result(pair ? py::object(result[py::int_(0)]) : result, out.torque, type_->name,
                  "torque");
      if (pair && !result[py::int_(1)].is_none()) {
        copy_result(result[py::int_(1)], out.state_derivative, type_->name, "state derivative");
      } else if (out.state_derivative.size() > 0) {
        throw std::runtime_error(
            fmt::format("controller '{}': compute() returned no state derivative; it has {} states",
                        type_->name, out.state_derivative.size()));
      }
    } catch (py::error_already_set& error) {
      throw std::runtime_error(traceback_text(error));
    }
  }

  std::unique_ptr<Controller> clone() const override {
    const py::gil_scoped_acquire gil;
    auto copy = std::make_unique<PythonController>(type_);
    try {
      copy->adopt(py::module_::import("copy").attr("deepcopy")(instance_), dof_);
    } catch (py::error_already_set& error) {
      throw std::runtime_error(fmt::format("controller '{}': copying it raised:\n{}", type_->name,
                                           traceback_text(error)));
    }
    return copy;
  }

  std::vector<std::string> signal_names() const override { return signal_names_; }

  void signals(const ControllerInput& in, VectorRef values) const override {
    if (values.size() == 0) return;
    keep_thread_state();
    const py::gil_scoped_acquire gil;
    try {
      copy_result(
          signals_(in.t, to_numpy(in.q), to_numpy(in.dq), reference(in), to_numpy(in.state)),
          values, type_->name, "signal vector");
    } catch (py::error_already_set& error) {
      throw std::runtime_error(traceback_text(error));
    }
  }

  std::vector<std::string> state_names() const override { return state_names_; }

 private:
  /// Takes a configured Python object: its methods, its state names and initial state.
  void adopt(py::object instance, Eigen::Index dof) {
    dof_ = dof;
    state_names_ = instance.attr("state_names").cast<std::vector<std::string>>();
    signal_names_ = instance.attr("signal_names").cast<std::vector<std::string>>();
    initial_state_ = Vector::Zero(static_cast<Eigen::Index>(state_names_.size()));
    copy_result(instance.attr("initial_state")(), initial_state_, type_->name, "initial state");
    compute_ = instance.attr("compute");
    signals_ = instance.attr("signals");
    reference_type_ = py::module_::import("ctrlbench._controller").attr("Reference");
    instance_ = std::move(instance);
  }

  py::object reference(const ControllerInput& in) const {
    return reference_type_(to_numpy(in.reference.qd), to_numpy(in.reference.dqd),
                           to_numpy(in.reference.ddqd));
  }

  std::shared_ptr<const PythonControllerType> type_;
  py::object instance_, compute_, signals_, reference_type_;
  Eigen::Index dof_ = 0;
  std::vector<std::string> state_names_, signal_names_;
  Vector initial_state_;
};

}  // namespace

PythonControllerType::PythonControllerType(std::string name_, std::string summary_,
                                           ParameterSchema schema_, py::object python_class_)
    : name(std::move(name_)),
      summary(std::move(summary_)),
      schema(std::move(schema_)),
      python_class(std::move(python_class_)) {}

PythonControllerType::~PythonControllerType() { release(python_class); }

void register_python_controller(std::shared_ptr<const PythonControllerType> type) {
  if (work_in_flight()) {
    throw std::runtime_error(fmt::format(
        "cannot register controller '{}' while runs are executing: register it first", type->name));
  }
  auto& registry = ControllerRegistry::instance();
  if (const auto* existing = registry.find(type->name);
      existing != nullptr && existing->origin != kPythonOrigin) {
    throw std::invalid_argument(
        fmt::format("controller name '{}' is taken by a {} controller{}; choose another name",
                    type->name, existing->origin == "built-in" ? "built-in" : "plugin",
                    existing->origin == "built-in" ? "" : " from " + existing->origin));
  }
  const std::string name = type->name;
  const std::string summary = type->summary;
  registry.replace({name, summary, kPythonOrigin, [type = std::move(type)] {
                      return std::unique_ptr<Controller>(new PythonController(type));
                    }});
}

void forget_python_controllers() {
  auto& registry = ControllerRegistry::instance();
  for (const std::string& name : registry.names()) {
    if (registry.find(name)->origin == kPythonOrigin) registry.remove(name);
  }
}

}  // namespace ctrlbench::python
