#include "controllers/terminal_sliding_mode.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/math/sig.hpp"

namespace ctrlbench {

const ParameterBinding<TerminalSlidingModeController>& TerminalSlidingModeController::parameters() {
  using Self = TerminalSlidingModeController;
  static const auto kParameters =
      ParameterBinding<Self>()
          .integer("p", &Self::p_, 5, Range::at_least(1),
                   "odd numerator of the exponent p/q, q < p < 2q")
          .integer("q", &Self::q_, 3, Range::at_least(1), "odd denominator of the exponent p/q")
          .number("beta", &Self::beta_, 2.0, Range::greater_than(0.0), "", "surface gain beta")
          .joint_vector("k", &Self::k_, 2.0, Range::at_least(0.0), "rad/s^2", "switching gain K")
          .number("phi", &Self::phi_, 0.02, Range::greater_than(0.0), "rad",
                  "boundary-layer width");
  return kParameters;
}

const ParameterSchema& TerminalSlidingModeController::schema() const {
  return parameters().schema();
}

void TerminalSlidingModeController::configure(const nlohmann::json& params,
                                              const RigidBodyModel& nominal) {
  parameters().assign(params, *this);
  if (p_ % 2 == 0) throw InputError("", "p", fmt::format("p = {} must be odd", p_));
  if (q_ % 2 == 0) throw InputError("", "q", fmt::format("q = {} must be odd", q_));
  if (!(q_ < p_ && p_ < 2 * q_)) {
    throw InputError("", "p",
                     fmt::format("p/q = {}/{} is out of range; allowed: 1 < p/q < 2", p_, q_));
  }
  ratio_ = static_cast<double>(p_) / static_cast<double>(q_);
  nominal_.configure(nominal);
  for (Vector* v : {&de_, &s_, &acceleration_}) *v = Vector::Zero(nominal.dof());
}

void TerminalSlidingModeController::sliding_variable(const ControllerInput& in) const {
  de_ = in.dq - in.reference.dqd;
  for (Eigen::Index i = 0; i < de_.size(); ++i) {
    s_[i] = in.q[i] - in.reference.qd[i] + sig(de_[i], ratio_) / beta_;
  }
}

void TerminalSlidingModeController::compute(const ControllerInput& in,
                                            ControllerOutput& out) const {
  sliding_variable(in);
  for (Eigen::Index i = 0; i < de_.size(); ++i) {
    acceleration_[i] = in.reference.ddqd[i] - beta_ / ratio_ * sig(de_[i], 2.0 - ratio_) -
                       k_[i] * sat(s_[i] / phi_);
  }
  nominal_.inverse_dynamics(in.q, in.dq, acceleration_, out.torque);
}

SettlingBound TerminalSlidingModeController::declared_bound() const {
  return {
      SettlingBound::Kind::kDependsOnInitialState, std::nullopt,
      fmt::format("Feng, Yu and Man 2002: t_s = t_r + p/(p-q) beta^(-q/p) |e(t_r)|^(1-q/p) "
                  "= t_r + {:.4g} |e(t_r)|^{:.4g}: finite, growing with the initial error",
                  ratio_ / (ratio_ - 1.0) * std::pow(beta_, -1.0 / ratio_), 1.0 - 1.0 / ratio_)};
}

std::vector<std::string> TerminalSlidingModeController::signal_names() const {
  return indexed_names("s", s_.size());
}

void TerminalSlidingModeController::signals(const ControllerInput& in, VectorRef values) const {
  sliding_variable(in);
  values = s_;
}

}  // namespace ctrlbench

CTRLBENCH_REGISTER_CONTROLLER(ctrlbench::TerminalSlidingModeController, "ntsmc",
                              "nonsingular terminal sliding mode (Feng, Yu and Man 2002)")
