#include "core/sim/lockstep_loop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace ctrlbench {

bool takes_lane(const SimulationSettings& settings, const ClosedLoopSystem& system) {
  return settings.mode == SimulationMode::kSampledData &&
         settings.integrator == IntegratorType::kRk4 && system.plant().lane_model() != nullptr;
}

namespace {

using ConstMap = Eigen::Map<const Vector>;

/// A lane's RK4 stages over [q; dq] (the controller state is frozen: its derivative is 0),
/// sized once: k1..k4 and the stage state.
struct Stages {
  explicit Stages(std::size_t size) : k1(size), k2(size), k3(size), k4(size), x(size) {}
  std::vector<double> k1, k2, k3, k4, x;
};

class LockstepGroup {
 public:
  LockstepGroup(std::span<const LockstepLane> lanes, const SimulationSettings& settings,
                std::vector<int> active)
      : lanes_(lanes), settings_(settings), active_(std::move(active)) {
    n_ = lanes_[static_cast<std::size_t>(active_.front())].system->dof();
    for (std::size_t k = 0; k < lanes_.size(); ++k) {
      stages_.emplace_back(static_cast<std::size_t>(2 * n_));
    }
    evaluated_.assign(lanes_.size(), std::numeric_limits<double>::quiet_NaN());
    const auto entries = static_cast<std::size_t>(n_ * kMaxLanes);
    q_.assign(entries, 0.0);
    dq_.assign(entries, 0.0);
    tau_.assign(entries, 0.0);
    ddq_.assign(entries, 0.0);
  }

  /// The lane dynamics of the active lanes, or null when their plants are of different kinds.
  bool build_dynamics() {
    std::vector<const RigidBodyModel*> models;
    for (const int k : active_) models.push_back(&lane(k).system->plant().model());
    dynamics_ = lane(active_.front()).system->plant().lane_model()->lane_dynamics(models);
    return dynamics_ != nullptr && dynamics_->dof() == n_;
  }

  /// Every active lane to its end, outcomes[k] for lane k.
  void run(std::vector<SimulationOutcome>& outcomes) {
    while (!active_.empty()) {
      const SampledDataLoop& first = *lane(active_.front()).loop;
      const double t_begin = first.time(), t_end = first.next_event_time();
      for (const int k : active_) {
        if (lane(k).loop->time() != t_begin || lane(k).loop->next_event_time() != t_end) {
          throw std::logic_error("runs of one lockstep group do not share their event times");
        }
      }
      integrate(t_begin, t_end, outcomes);
      for (const int k : active_) {
        if (auto end = lane(k).loop->end_interval()) retire(k, std::move(*end), outcomes);
      }
      compact();
    }
  }

 private:
  const LockstepLane& lane(int k) const { return lanes_[static_cast<std::size_t>(k)]; }
  Stages& stages(int k) { return stages_[static_cast<std::size_t>(k)]; }

  void retire(int k, SimulationOutcome outcome, std::vector<SimulationOutcome>& outcomes) {
    outcomes[static_cast<std::size_t>(k)] = std::move(outcome);
    retired_.push_back(k);
  }

  /// Removes the retired lanes; the rest get lane dynamics of their own.
  void compact() {
    if (retired_.empty()) return;
    std::erase_if(active_, [&](int k) {
      return std::find(retired_.begin(), retired_.end(), k) != retired_.end();
    });
    retired_.clear();
    if (!active_.empty() && !build_dynamics()) {
      throw std::logic_error("the lane dynamics of a lockstep group's remaining runs failed");
    }
  }

  /// The fixed steps of one event interval, as Integrator::advance_rk4 takes them.
  void integrate(double t_begin, double t_end, std::vector<SimulationOutcome>& outcomes) {
    const auto count = std::max<long long>(1, std::llround((t_end - t_begin) / settings_.dt));
    const double h = (t_end - t_begin) / static_cast<double>(count);
    for (long long step = 0; step < count && !active_.empty(); ++step) {
      const double t = t_begin + static_cast<double>(step) * h;
      for (const int k : active_) lane(k).loop->integrator().step_begins(lane(k).loop->state());
      rk4_step(t, h);
      for (const int k : active_) {
        SampledDataLoop& loop = *lane(k).loop;
        if (auto failure = loop.integrator().step_ended(loop.state(), t, t + h)) {
          retire(k, loop.fail(std::move(*failure)), outcomes);
        }
      }
      compact();
    }
  }

  /// derivative(k) = f(state(k), t) over [q; dq] for every active lane: q' = dq, and dq' from
  /// the lane dynamics (ClosedLoopSystem::operator() in sampled-data mode).
  template <typename StateOf, typename DerivativeOf>
  void evaluate(double t, StateOf&& state, DerivativeOf&& derivative) {
    const auto n = static_cast<std::size_t>(n_);
    const auto lanes = static_cast<std::size_t>(kMaxLanes);
    for (std::size_t slot = 0; slot < active_.size(); ++slot) {
      const int k = active_[slot];
      const double* x = state(k);
      const ClosedLoopSystem& system = *lane(k).system;
      for (std::size_t i = 0; i < n; ++i) {
        q_[i * lanes + slot] = x[i];
        dq_[i * lanes + slot] = x[n + i];
      }
      // The delivered held torque plus the disturbance, less the friction. A shared
      // disturbance is the other lane's value at t, evaluated just before (its lane comes
      // first): a cache hit, the numbers this lane would compute.
      const int source = lane(k).disturbance_of;
      const bool shared = source >= 0 && evaluated_[static_cast<std::size_t>(source)] == t;
      evaluated_[static_cast<std::size_t>(k)] = t;
      const Vector* disturbance = nullptr;
      if (system.disturbance_depends_on_state()) {
        disturbance = &system.disturbance_at(t, ConstMap(x, n_), ConstMap(x + n_, n_));
      } else {
        disturbance =
            shared ? &lane(source).system->disturbance_of_time(t) : &system.disturbance_of_time(t);
      }
      if (system.plant_has_friction()) {
        const Vector& tau = system.sampled_joint_torque(ConstMap(x + n_, n_), *disturbance);
        for (std::size_t i = 0; i < n; ++i) {
          tau_[i * lanes + slot] = tau[static_cast<Eigen::Index>(i)];
        }
      } else {
        system.count_right_hand_side();
        const double* delivered = system.actuator().delivered().data();
        const double* d = disturbance->data();
        for (std::size_t i = 0; i < n; ++i) tau_[i * lanes + slot] = delivered[i] + d[i];
      }
    }
    dynamics_->forward_dynamics(static_cast<int>(active_.size()), q_.data(), dq_.data(),
                                tau_.data(), ddq_.data());
    for (std::size_t slot = 0; slot < active_.size(); ++slot) {
      const int k = active_[slot];
      const double* x = state(k);
      double* dxdt = derivative(k);
      for (std::size_t i = 0; i < n; ++i) {
        dxdt[i] = x[n + i];
        dxdt[n + i] = ddq_[i * lanes + slot];
      }
    }
  }

  /// One classical RK4 step of every active lane, in place, as odeint's runge_kutta4 takes it
  /// (explicit_generic_rk: x_tmp = 1 x + a1 h k1 + ..., the zero coefficients included, and
  /// x = 1 x + b1 h k1 + ... + b4 h k4, summed left to right), so the bytes are odeint's. The
  /// controller state's derivative is 0: odeint's sums leave it x + 0, which is x except that
  /// -0 becomes +0, and that is what it gets here.
  void rk4_step(double t, double h) {
    constexpr double a = 1.0 / 2.0, zero = 0.0, one = 1.0;
    constexpr double b1 = 1.0 / 6.0, b2 = 1.0 / 3.0, b3 = 1.0 / 3.0, b4 = 1.0 / 6.0;
    const double ah = a * h, zh = zero * h, oh = one * h;
    const double b1h = b1 * h, b2h = b2 * h, b3h = b3 * h, b4h = b4 * h;
    const auto size = static_cast<std::size_t>(2 * n_);
    const auto state = [&](int k) -> const double* { return lane(k).loop->state().data(); };
    const auto stage = [&](int k) -> const double* { return stages(k).x.data(); };
    evaluate(t, state, [&](int k) { return stages(k).k1.data(); });
    for (const int k : active_) {
      Stages& s = stages(k);
      const double* x = state(k);
      for (std::size_t i = 0; i < size; ++i) s.x[i] = 1.0 * x[i] + ah * s.k1[i];
    }
    evaluate(t + a * h, stage, [&](int k) { return stages(k).k2.data(); });
    for (const int k : active_) {
      Stages& s = stages(k);
      const double* x = state(k);
      for (std::size_t i = 0; i < size; ++i) s.x[i] = 1.0 * x[i] + zh * s.k1[i] + ah * s.k2[i];
    }
    evaluate(t + a * h, stage, [&](int k) { return stages(k).k3.data(); });
    for (const int k : active_) {
      Stages& s = stages(k);
      const double* x = state(k);
      for (std::size_t i = 0; i < size; ++i) {
        s.x[i] = 1.0 * x[i] + zh * s.k1[i] + zh * s.k2[i] + oh * s.k3[i];
      }
    }
    evaluate(t + one * h, stage, [&](int k) { return stages(k).k4.data(); });
    for (const int k : active_) {
      Stages& s = stages(k);
      OdeState& x = lane(k).loop->state();
      for (std::size_t i = 0; i < size; ++i) {
        x[i] = 1.0 * x[i] + b1h * s.k1[i] + b2h * s.k2[i] + b3h * s.k3[i] + b4h * s.k4[i];
      }
      for (std::size_t i = size; i < x.size(); ++i) x[i] = x[i] + 0.0;
    }
  }

  std::span<const LockstepLane> lanes_;
  const SimulationSettings& settings_;
  std::vector<int> active_;
  std::vector<int> retired_;
  Eigen::Index n_ = 0;
  std::vector<Stages> stages_;
  std::vector<double> q_, dq_, tau_, ddq_;  ///< joint-major lane arrays
  std::vector<double> evaluated_;           ///< each lane's last right-hand side time
  std::unique_ptr<LaneDynamics> dynamics_;
};

}  // namespace

std::vector<SimulationOutcome> run_in_lockstep(std::span<const LockstepLane> lanes,
                                               const SimulationSettings& settings) {
  if (lanes.size() > static_cast<std::size_t>(kMaxLanes)) {
    throw std::invalid_argument("a lockstep group holds at most kMaxLanes runs");
  }
  std::vector<SimulationOutcome> outcomes(lanes.size());
  std::vector<int> active;
  for (std::size_t k = 0; k < lanes.size(); ++k) {
    const LockstepLane& lane = lanes[k];
    if (auto end = lane.loop->begin(*lane.initial_state, lane.stop_requested, lane.watch,
                                    static_cast<int>(lanes.size()))) {
      outcomes[k] = std::move(*end);
    } else {
      active.push_back(static_cast<int>(k));
    }
  }
  if (active.empty()) return outcomes;
  LockstepGroup group(lanes, settings, active);
  if (group.build_dynamics()) {
    group.run(outcomes);
    return outcomes;
  }
  // Plants of different kinds: each run in a lane of its own (the same bytes as in any group).
  for (const int k : active) {
    LockstepGroup alone(lanes, settings, {k});
    if (!alone.build_dynamics()) throw std::logic_error("a run that takes a lane has no lanes");
    alone.run(outcomes);
  }
  return outcomes;
}

}  // namespace ctrlbench
