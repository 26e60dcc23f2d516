// Loading plugins from the command line, and `ctrlbench check-plugin`: a conformance check a
// plugin author runs before anyone benchmarks the controller. Each controller the library
// provides is configured with its defaults on the paper's nominal arm, cloned, evaluated at
// states around the paper's reference, watched for heap allocations in its update, and run in a
// short closed loop on the paper's arm.
#include <cmath>
#include <memory>
#include <ostream>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "app/app.hpp"
#include "app/command_line.hpp"
#include "app/commands.hpp"
#include "core/run/catalogue.hpp"
#include "core/run/run_api.hpp"

namespace ctrlbench::cli {
namespace {

class Checklist {
 public:
  explicit Checklist(std::ostream& out) : out_(out) {}
  bool check(const std::string& what, bool ok, const std::string& detail = {}) {
    fmt::print(out_, "  [{}] {}{}\n", ok ? "pass" : "FAIL", what,
               detail.empty() ? std::string() : ": " + detail);
    // Line by line: should a later check crash the process, the lines before it are not lost in
    // a pipe's buffer.
    out_.flush();
    failures_ += ok ? 0 : 1;
    return ok;
  }
  int failures() const { return failures_; }

 private:
  std::ostream& out_;
  int failures_ = 0;
};

/// The error, state and state-derivative buffers of one compute() call, filled with NaN so an
/// entry the controller does not write shows up.
struct Evaluation {
  Vector torque, state_derivative;
  explicit Evaluation(Eigen::Index states)
      : torque(Vector::Constant(2, std::nan(""))),
        state_derivative(Vector::Constant(states, std::nan(""))) {}
};

void evaluate(const Controller& c, double t, const Vector& q, const Vector& dq,
              const ReferenceSample& ref, const Vector& xc, Evaluation& e) {
  const ControllerInput in{t, q, dq, ref, xc};
  ControllerOutput out{e.torque, e.state_derivative};
  c.compute(in, out);
}

/// Runs `check`; an exception it lets out (compute() must not throw) is a failed check.
template <typename Check>
void guarded(Checklist& list, const std::string& what, Check&& check) {
  try {
    check();
  } catch (const std::exception& error) {
    list.check(what, false, fmt::format("threw: {}", error.what()));
  } catch (...) {
    list.check(what, false, "threw an exception that is not a std::exception");
  }
}

void check_controller(const std::string& name, const RigidBodyModel& nominal, Checklist& list) {
  std::unique_ptr<Controller> controller;
  try {
    controller = ControllerRegistry::instance().create(name);
    controller->configure(controller->schema().resolve(nullptr, "params", 2), nominal);
    list.check("configure with the default parameters on the paper's nominal arm", true);
  } catch (const std::exception& e) {
    list.check("configure with the default parameters on the paper's nominal arm", false, e.what());
    return;
  }
  const Eigen::Index m = controller->state_size();
  list.check("declared internal state",
             m >= 0 && static_cast<Eigen::Index>(controller->state_names().size()) == m,
             fmt::format("{} states, {} names", m, controller->state_names().size()));
  const std::string names_problem = column_names_problem(*controller);
  list.check("state and signal names are labels (columns of the CSV)", names_problem.empty(),
             names_problem);
  Vector xc = Vector::Zero(m);
  controller->initial_state(xc);

  auto reference = ReferenceRegistry::instance().create("paper");
  reference->configure(nlohmann::json::object(), 2);
  ReferenceSample ref(2);
  // States around the reference: errors of both signs, exactly zero, and large.
  const double offsets[][4] = {{0.5, -0.3, 0.2, 0.0},
                               {-0.2, 0.4, -1.0, 0.5},
                               {0.0, 0.0, 0.0, 0.0},
                               {2.0, -2.0, 3.0, -3.0},
                               {1e-6, -1e-6, 0.0, 0.0}};
  const std::string finite_check =
      "compute() writes a finite torque (2 joints) and state derivative at 5 states";
  guarded(list, finite_check, [&] {
    bool finite = true;
    std::string where;
    Evaluation e(m);
    for (std::size_t k = 0; k < std::size(offsets); ++k) {
      const double t = 0.5 * static_cast<double>(k);
      reference->evaluate(t, ref);
      const Vector q = ref.qd + Eigen::Vector2d(offsets[k][0], offsets[k][1]);
      const Vector dq = ref.dqd + Eigen::Vector2d(offsets[k][2], offsets[k][3]);
      e = Evaluation(m);
      evaluate(*controller, t, q, dq, ref, xc, e);
      if (!e.torque.allFinite() || !e.state_derivative.allFinite()) {
        finite = false;
        where = fmt::format("at t = {}, e = ({}, {})", t, offsets[k][0], offsets[k][1]);
      }
    }
    list.check(finite_check, finite, where);
  });

  reference->evaluate(1.0, ref);
  const Vector q = ref.qd + Eigen::Vector2d(0.3, -0.2), dq = ref.dqd;
  const std::string clone_check = "clone() computes what the original computes";
  guarded(list, clone_check, [&] {
    const auto copy = controller->clone();
    Evaluation a(m), b(m);
    evaluate(*controller, 1.0, q, dq, ref, xc, a);
    evaluate(*copy, 1.0, q, dq, ref, xc, b);
    list.check(clone_check, copy->name() == controller->name() && a.torque == b.torque &&
                                a.state_derivative == b.state_derivative);
  });

  const std::string allocation_check = "compute() makes no heap allocation (200 calls)";
  guarded(list, allocation_check, [&] {
    Evaluation a(m);
    std::size_t allocations = 0;
    {
      AllocationCounter counter;
      for (int k = 0; k < 200; ++k) evaluate(*controller, 1.0, q, dq, ref, xc, a);
      allocations = counter.count();
    }
    list.check(allocation_check, allocations == 0,
               allocations == 0 ? "" : fmt::format("{} allocations", allocations));
  });

  nlohmann::json document = nlohmann::json::parse(R"({
    "runs": [{"id": "check", "disturbance": {"type": "paper"},
              "initial_state": {"q": [1.0, 1.0], "dq": [0.1, 0.1]}, "horizon": 2}]})");
  document["runs"][0]["controller"] = {{"type", name}};
  try {
    const Suite suite = parse_suite(document, "check-plugin");
    const RunResult result = execute_run(suite.runs.front());
    list.check("a 2 s closed-loop run of the paper's scenario finishes without diverging",
               result.status == RunStatus::kOk,
               result.status == RunStatus::kOk      ? ""
               : result.status == RunStatus::kError ? result.error
                                                    : result.outcome.reason);
  } catch (const std::exception& ex) {
    list.check("a 2 s closed-loop run of the paper's scenario finishes without diverging", false,
               ex.what());
  }
}

}  // namespace

int load_plugins_command(const std::vector<std::string>& plugins, std::ostream& err) {
  for (const auto& plugin : plugins) {
    try {
      load_plugin(plugin);
    } catch (const InputError& error) {
      fmt::print(err, "error: {}\n", error.what());
      return kInvalidInput;
    }
  }
  return kSuccess;
}

int check_plugin_command(const std::string& plugin, std::ostream& out, std::ostream& err) {
  const LoadedPlugin* loaded = nullptr;
  try {
    loaded = &load_plugin(plugin);
  } catch (const InputError& error) {
    fmt::print(err, "error: {}\n", error.what());
    return kInvalidInput;
  }
  fmt::print(out, "{} (sha256 {}): {} controller{}\n", loaded->file.string(), loaded->sha256,
             loaded->controllers.size(), loaded->controllers.size() == 1 ? "" : "s");
  fmt::print(out, "built: build type '{}', flags '{}', {}\n", loaded->build_type,
             loaded->build_flags, loaded->optimized ? "optimised" : "NOT optimised");
  if (!loaded->optimized) {
    // A warning, not a failure: the controller is correct, only its timings mislead.
    fmt::print(out,
               "  [warn] compiled without optimisation: an update costs many times what it costs "
               "optimised, so timings and long sweeps mislead; rebuild with "
               "-DCMAKE_BUILD_TYPE=Release (or no build type: ctrlbench_add_controller_plugin "
               "then builds at -O2)\n");
  }
  const auto arm = PlantRegistry::instance().create("two-link-arm");
  const PlantModels models = arm->build(arm->schema(ModelRole::kTruth).resolve(nullptr, "", 0),
                                        arm->schema(ModelRole::kNominal).resolve(nullptr, "", 0));
  Checklist list(out);
  for (const auto& name : loaded->controllers) {
    fmt::print(out, "{}:\n", name);
    out.flush();
    guarded(list, "the checks of '" + name + "' ran to their end",
            [&] { check_controller(name, *models.nominal, list); });
  }
  fmt::print(out, "{}\n",
             list.failures() == 0 ? "all checks passed"
                                  : fmt::format("{} check(s) failed", list.failures()));
  return list.failures() == 0 ? kSuccess : kRunFailed;
}

void register_check_plugin_command(CommandLine& line) {
  auto plugin = std::make_shared<std::string>();
  CLI::App& check =
      line.add("check-plugin",
               "check that every controller of a plugin is well-behaved (configure, clone, "
               "finite torque, no allocation in the update, a closed-loop run)",
               [plugin, &line] { return check_plugin_command(*plugin, line.out, line.err); });
  check.add_option("plugin", *plugin, "the plugin .so file (or a name in CTRLBENCH_PLUGIN_PATH)")
      ->required();
}

}  // namespace ctrlbench::cli
