#include "plants/serial_chain/serial_chain_model.hpp"

#include <utility>

#include "core/model/coriolis_columns.hpp"
#include "plants/serial_chain/serial_chain_algorithms.hpp"

namespace ctrlbench {
namespace {

template <int N>
class SerialChainModel final : public RigidBodyModel {
 public:
  explicit SerialChainModel(std::shared_ptr<const SerialChain> chain)
      : chain_(std::move(chain)), ws_(chain_->dof()), zero_(Vector::Zero(chain_->dof())) {}

  Eigen::Index dof() const override { return chain_->dof(); }

  void mass_matrix(const ConstVectorRef& q, MatrixRef mass) const override {
    crba(*chain_, ws_, q.data(), mass);
  }

  void coriolis_matrix(const ConstVectorRef& q, const ConstVectorRef& dq,
                       MatrixRef coriolis) const override {
    coriolis_matrix_by_columns(*this, q, dq, coriolis);
  }

  void coriolis_product(const ConstVectorRef& q, const ConstVectorRef& dq, const ConstVectorRef& v,
                        VectorRef out) const override {
    if (v.data() == dq.data()) {  // C(q,dq) dq: RNEA's pass without gravity or acceleration
      rnea(*chain_, ws_, q.data(), dq.data(), zero_.data(), out.data(), false);
      return;
    }
    rnea_with_reference_velocity(*chain_, ws_, q.data(), dq.data(), v.data(), zero_.data(),
                                 out.data(), false);
  }

  void gravity(const ConstVectorRef& q, VectorRef gravity) const override {
    rnea(*chain_, ws_, q.data(), zero_.data(), zero_.data(), gravity.data());
  }

  double potential_energy(const ConstVectorRef& q) const override {
    return ctrlbench::potential_energy(*chain_, ws_, q.data());
  }

  std::unique_ptr<RigidBodyModel> clone() const override {
    return std::make_unique<SerialChainModel>(chain_);
  }

  DirectMethods direct_methods() const override {
    return {.inverse_dynamics = true,
            .forward_dynamics = true,
            .inverse_dynamics_with_reference_velocity = true};
  }

  SolverStatus inverse_dynamics_with_reference_velocity(const ConstVectorRef& q,
                                                        const ConstVectorRef& dq,
                                                        const ConstVectorRef& a,
                                                        const ConstVectorRef& v,
                                                        VectorRef tau) const override {
    ctrlbench::rnea_with_reference_velocity(*chain_, ws_, q.data(), dq.data(), v.data(), a.data(),
                                            tau.data());
    return {};
  }

  SolverStatus inverse_dynamics(const ConstVectorRef& q, const ConstVectorRef& dq,
                                const ConstVectorRef& a, VectorRef tau) const override {
    rnea(*chain_, ws_, q.data(), dq.data(), a.data(), tau.data());
    return {};
  }

  SolverStatus forward_dynamics(const ConstVectorRef& q, const ConstVectorRef& dq,
                                const ConstVectorRef& tau, VectorRef ddq) const override {
    aba(*chain_, ws_, q.data(), dq.data(), tau.data(), ddq.data());
    return {};
  }

 private:
  std::shared_ptr<const SerialChain> chain_;
  mutable SerialChainWorkspace<N> ws_;
  Vector zero_;  ///< dq = 0 or a = 0
};

template <int N>
std::unique_ptr<RigidBodyModel> model_of_length(std::shared_ptr<const SerialChain> chain) {
  if constexpr (N > kMaxFixedDof) {
    return std::make_unique<SerialChainModel<Eigen::Dynamic>>(std::move(chain));
  } else {
    if (chain->dof() == N) return std::make_unique<SerialChainModel<N>>(std::move(chain));
    return model_of_length<N + 1>(std::move(chain));
  }
}

}  // namespace

std::unique_ptr<RigidBodyModel> make_serial_chain_model(std::shared_ptr<const SerialChain> chain) {
  return model_of_length<1>(std::move(chain));
}

}  // namespace ctrlbench
