// A serial chain's dynamics as a RigidBodyModel, by the recursive algorithms of
// serial_chain_algorithms.hpp: inverse dynamics by RNEA, C(q,dq) v by its one-pass polar form,
// M(q) by CRBA, and the forward dynamics by the articulated-body algorithm. The chain length is a
// template parameter up to kMaxFixedDof joints (fixed-size workspaces), any length beyond. The
// const chain is shared between clones; each model owns its workspace, sized once.
#pragma once

#include <memory>

#include "core/model/rigid_body_model.hpp"
#include "plants/serial_chain/serial_chain.hpp"

namespace ctrlbench {

/// Up to this many joints the workspace has fixed-size arrays.
inline constexpr Eigen::Index kMaxFixedDof = 12;

/// The model of `chain`, with a fixed-size workspace when chain->dof() <= kMaxFixedDof.
std::unique_ptr<RigidBodyModel> make_serial_chain_model(std::shared_ptr<const SerialChain> chain);

}  // namespace ctrlbench
