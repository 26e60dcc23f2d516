// The true plant: forward dynamics of the true rigid-body model with scratch buffers sized once, so
// evaluating it inside an ODE right-hand side allocates nothing. It may carry joint friction and
// pick up a payload at a given time; neither is ever visible to a controller.
#pragma once

#include <memory>
#include <optional>

#include <Eigen/Cholesky>

#include "core/model/joint_friction.hpp"
#include "core/model/lane_dynamics.hpp"
#include "core/model/physics_engine.hpp"
#include "core/model/rigid_body_model.hpp"

namespace ctrlbench {

class Plant {
 public:
  explicit Plant(std::unique_ptr<RigidBodyModel> truth);
  /// A plant whose joints also have friction (true plant only).
  Plant(std::unique_ptr<RigidBodyModel> truth, std::optional<JointFriction> friction);
  /// A plant that from `payload_time` on follows `with_payload` (the same arm carrying a load).
  /// Throws std::invalid_argument unless both models are stepped by an engine, or neither.
  Plant(std::unique_ptr<RigidBodyModel> truth, std::optional<JointFriction> friction,
        std::unique_ptr<RigidBodyModel> with_payload, double payload_time);
  Plant(const Plant& other);
  Plant& operator=(const Plant&) = delete;

  Eigen::Index dof() const { return model_->dof(); }
  /// The model in force at time t.
  const RigidBodyModel& model(double t = 0.0) const {
    return payload_model_ && t >= payload_time_ ? *payload_model_ : *model_;
  }

  /// \brief ddq = M(q)^-1 (tau - f(dq) - C(q,dq) dq - G(q)), f the joint friction, solved by a
  /// Cholesky factorisation of M (M is symmetric positive definite, so LL^T is the cheapest stable
  /// choice). `tau` is the total generalised force acting on the joints (actuator torque plus
  /// disturbance). A model with a direct method (a closed form, a physics engine) computes ddq
  /// itself from tau - f(dq). When the model's solver fails, ddq is NaN and the failure is
  /// returned: the caller ends the run. Allocation-free.
  SolverStatus forward_dynamics(double t, const ConstVectorRef& q, const ConstVectorRef& dq,
                                const ConstVectorRef& tau, VectorRef ddq) const;

  bool has_friction() const { return friction_.has_value(); }

  /// \brief Whether a physics engine steps the true model (engine_step may then be called).
  bool has_engine() const { return engine_ != nullptr; }

  /// \brief The engine's own timestep, 0 when the plant is integrated by the simulator.
  double engine_timestep() const { return engine_ != nullptr ? engine_->timestep() : 0.0; }

  /// \brief One engine step with tau held (minus the friction), q and dq updated in place.
  /// Requires has_engine().
  void engine_step(double t, VectorRef q, VectorRef dq, const ConstVectorRef& tau) const;

  /// \brief Kinetic plus potential energy at time t, dq^T M dq / 2 + P(q).
  double total_energy(const ConstVectorRef& q, const ConstVectorRef& dq, double t = 0.0) const;

  /// \brief The true model as one that integrates in lanes (core/model/lane_dynamics.hpp), or
  /// null: a model without lanes, an engine, or a payload that changes the model mid-run.
  const LaneCapableModel* lane_model() const;

  /// tau - f(dq), what the joints receive once friction has taken its part: the torque
  /// forward_dynamics() hands the model. Allocation-free; valid until the next call.
  const Vector& net_torque(const ConstVectorRef& dq, const ConstVectorRef& tau) const;

 private:
  std::unique_ptr<RigidBodyModel> model_;
  std::optional<JointFriction> friction_;
  std::unique_ptr<RigidBodyModel> payload_model_;
  double payload_time_ = 0.0;
  // Asked once here, so that a run knows before it starts which path each model takes.
  DirectMethods direct_, payload_direct_;
  const PhysicsEngine* engine_;          ///< model_'s, or nullptr
  const PhysicsEngine* payload_engine_;  ///< payload_model_'s, or nullptr
  // Scratch, sized in the constructor; forward_dynamics is const but not reentrant, so each run
  // owns its Plant.
  mutable Matrix mass_;
  mutable Vector coriolis_;
  mutable Vector gravity_;
  mutable Vector friction_torque_;
  mutable Vector net_torque_;
  Vector zero_;          ///< a zero acceleration
  mutable Vector bias_;  ///< C dq + G
  mutable Eigen::LLT<Matrix> cholesky_;
};

}  // namespace ctrlbench
