#include "plants/serial_chain/serial_chain.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>
#include <kdl/frames.hpp>
#include <kdl/segment.hpp>

namespace ctrlbench {
namespace {

using spatial::Matrix3;
using spatial::Vector3;

Vector3 to_eigen(const KDL::Vector& v) { return {v.x(), v.y(), v.z()}; }

Matrix3 to_eigen(const KDL::Rotation& r) {
  Matrix3 m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m(i, j) = r(i, j);
  }
  return m;
}

/// A pose (orientation R, origin p) of a frame in another's coordinates.
struct Pose {
  Matrix3 rotation = Matrix3::Identity();
  Vector3 origin = Vector3::Zero();

  Pose then(const Pose& child) const {
    return {rotation * child.rotation, origin + rotation * child.origin};
  }
};

Pose to_pose(const KDL::Frame& f) { return {to_eigen(f.M), to_eigen(f.p)}; }

/// The segment's inertia as KDL holds it: about the tip frame's origin, in tip coordinates.
spatial::Inertia tip_inertia(const KDL::Segment& segment) {
  const KDL::RigidBodyInertia& inertia = segment.getInertia();
  const KDL::RotationalInertia about_origin = inertia.getRotationalInertia();
  Matrix3 rotational;
  for (int j = 0; j < 3; ++j) {
    KDL::Vector unit = KDL::Vector::Zero();
    unit(j) = 1.0;
    rotational.col(j) = to_eigen(about_origin * unit);
  }
  return {inertia.getMass(), inertia.getMass() * to_eigen(inertia.getCOG()), rotational};
}

bool is_revolute(KDL::Joint::JointType type) {
  return type == KDL::Joint::RotAxis || type == KDL::Joint::RotX || type == KDL::Joint::RotY ||
         type == KDL::Joint::RotZ;
}

}  // namespace

bool SerialChain::supports(const KDL::Chain& chain) {
  for (unsigned int s = 0; s < chain.getNrOfSegments(); ++s) {
    const KDL::Joint::JointType type = chain.getSegment(s).getJoint().getType();
    if (type != KDL::Joint::None && !is_revolute(type)) return false;
  }
  return true;
}

SerialChain::SerialChain(const KDL::Chain& chain, const Eigen::Vector3d& gravity,
                         const Vector& armature)
    : gravity_(gravity) {
  if (armature.size() != static_cast<Eigen::Index>(chain.getNrOfJoints())) {
    throw std::invalid_argument("a serial chain needs one armature per moving joint");
  }
  base_acceleration_ << Vector3::Zero(), -gravity;
  // `prefix`: the current segment's base frame in the frame of the last moving joint (the root
  // frame before the first one).
  Pose prefix;
  for (unsigned int s = 0; s < chain.getNrOfSegments(); ++s) {
    const KDL::Segment& segment = chain.getSegment(s);
    const KDL::Joint& kdl_joint = segment.getJoint();
    const Pose tip_at_zero = to_pose(segment.pose(0.0));
    if (kdl_joint.getType() == KDL::Joint::None) {
      const Pose tip = prefix.then(tip_at_zero);
      if (!joints_.empty()) {
        joints_.back().body += tip_inertia(segment).expressed_in_parent(tip.rotation, tip.origin);
      }
      prefix = tip;
      continue;
    }
    if (!is_revolute(kdl_joint.getType())) {
      throw std::invalid_argument("joint '" + kdl_joint.getName() +
                                  "' is prismatic: the recursive dynamics take revolute joints");
    }
    const Vector3 origin = to_eigen(kdl_joint.JointOrigin());
    const Vector3 axis = to_eigen(kdl_joint.JointAxis()).normalized();
    // The joint frame at q = 0 sits at the joint origin, turned from the segment base's
    // orientation by a rotation that takes z to the axis.
    const Matrix3 z_to_axis =
        Eigen::Quaterniond::FromTwoVectors(Vector3::UnitZ(), axis).toRotationMatrix();
    const Pose joint_frame = prefix.then(Pose{z_to_axis, origin});
    const Pose tip_in_joint{z_to_axis.transpose() * tip_at_zero.rotation,
                            z_to_axis.transpose() * (tip_at_zero.origin - origin)};
    // KDL turns the tip about the line (origin, axis) of the base frame: check that reading at
    // one angle, so that a joint with a scale or an offset is refused, not misread.
    constexpr double kCheckAngle = 0.7;
    const Pose turned =
        Pose{z_to_axis, origin}
            .then(Pose{spatial::axis_rotation(Vector3::UnitZ(), std::sin(kCheckAngle),
                                              std::cos(kCheckAngle)),
                       Vector3::Zero()})
            .then(tip_in_joint);
    const Pose kdl_turned = to_pose(segment.pose(kCheckAngle));
    if (!(turned.rotation - kdl_turned.rotation).isZero(1e-12) ||
        !(turned.origin - kdl_turned.origin).isZero(1e-12 * (1.0 + turned.origin.norm()))) {
      throw std::invalid_argument("joint '" + kdl_joint.getName() +
                                  "' is not a plain rotation about its axis (a scale or offset)");
    }
    SerialChainJoint joint;
    joint.parent_rotation_transpose = joint_frame.rotation.transpose();
    joint.parent_origin = joint_frame.origin;
    joint.body =
        tip_inertia(segment).expressed_in_parent(tip_in_joint.rotation, tip_in_joint.origin);
    joint.armature = armature[static_cast<Eigen::Index>(joints_.size())];
    joints_.push_back(joint);
    prefix = tip_in_joint;
  }
  for (SerialChainJoint& joint : joints_) joint.body_matrix = joint.body.matrix();
}

}  // namespace ctrlbench
