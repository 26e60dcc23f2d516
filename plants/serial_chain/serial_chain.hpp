// A serial chain of revolute joints as the recursive algorithms see it (the "model" of a
// model/workspace pair, as Pinocchio separates them): for each moving joint, the fixed transform
// from its parent joint's frame, its axis, the inertia of the body it moves and its rotor
// inertia. It is built once from the KDL::Chain the URDF reader makes (plants/urdf_chain.hpp),
// with the same link parameters, scaling and payload as the KDL model, and never changes.
//
// Frames: joint i's frame has its origin on the joint axis (KDL's joint origin) and its z axis
// along the joint axis; at q_i it is turned about z by q_i, so the motion subspace is
// S_i = [e_z; 0] in its own coordinates (Featherstone, 4.2), and the algorithms' projections on
// S_i are single entries. A fixed joint
// is folded into its parent: its transform joins the next joint's fixed transform, and its link's
// inertia joins the parent's body (links before the first moving joint hang from the fixed base
// and do not move). Prismatic joints are not supported: such a chain keeps the KDL model.
#pragma once

#include <vector>

#include <kdl/chain.hpp>

#include "core/types.hpp"
#include "plants/serial_chain/spatial_algebra.hpp"

namespace ctrlbench {

struct SerialChainJoint {
  /// Orientation R and origin p of this joint's frame at q_i = 0 in the parent joint's frame (the
  /// root frame for the first joint). The transform at q_i is then
  /// E = Rot_z(q_i)^T R^T, r = p (spatial::Transform).
  spatial::Matrix3 parent_rotation_transpose;
  spatial::Vector3 parent_origin;
  spatial::Inertia body;  ///< the moving body (and its folded fixed links) about this frame
  spatial::Matrix6 body_matrix = spatial::Matrix6::Zero();  ///< body.matrix(), formed once
  double armature = 0.0;  ///< rotor inertia [kg m^2], added to M_ii
};

class SerialChain {
 public:
  /// \param chain     root to tip; revolute (RotAxis, RotX/Y/Z) and fixed joints only
  /// \param gravity   gravitational acceleration in the root frame [m/s^2]
  /// \param armature  one rotor inertia per moving joint [kg m^2]
  /// \throws std::invalid_argument for a prismatic joint, a scaled or offset joint, or an
  ///         armature of the wrong length
  SerialChain(const KDL::Chain& chain, const Eigen::Vector3d& gravity, const Vector& armature);

  /// Whether the recursive algorithms can take `chain` (revolute and fixed joints only).
  static bool supports(const KDL::Chain& chain);

  Eigen::Index dof() const { return static_cast<Eigen::Index>(joints_.size()); }
  const std::vector<SerialChainJoint>& joints() const { return joints_; }
  const SerialChainJoint& joint(Eigen::Index i) const {
    return joints_[static_cast<std::size_t>(i)];
  }
  /// The base's spatial acceleration that stands for gravity: [0; -g] (Featherstone, 5.3).
  const spatial::Vector6& base_acceleration() const { return base_acceleration_; }
  const Eigen::Vector3d& gravity() const { return gravity_; }

 private:
  std::vector<SerialChainJoint> joints_;
  Eigen::Vector3d gravity_;
  spatial::Vector6 base_acceleration_;
};

}  // namespace ctrlbench
