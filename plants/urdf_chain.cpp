#include "plants/urdf_chain.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>

#include <console_bridge/console.h>
#include <fmt/format.h>
#include <urdf_parser/urdf_parser.h>
#include <Eigen/Eigenvalues>
#include <kdl/chaindynparam.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>

#include "core/error.hpp"
#include "core/files/text_file.hpp"
#include "core/support/printable_text.hpp"
#include "plants/physical_link_check.hpp"

namespace ctrlbench {
namespace {

/// urdfdom reports why a file does not parse through console_bridge, which prints to stderr.
/// This handler keeps the first errors of the calling thread instead, for the InputError, and
/// drops the rest: ctrlbench's own messages are the only output. An error matters even when
/// urdfdom returns a model: for a mass "nan" it logs "not a float" and keeps the link with the
/// elements it could read.
class UrdfdomMessages final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    constexpr int kKept = 3;  // the first is the cause; the next say where
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR || kept_ >= kKept) return;
    errors() += (errors().empty() ? "" : "; ") + text;
    ++kept_;
  }
  static std::string& errors() {
    thread_local std::string text;
    return text;
  }
  static void clear() {
    errors().clear();
    kept_ = 0;
  }

 private:
  static thread_local int kept_;
};

thread_local int UrdfdomMessages::kept_ = 0;

void capture_urdfdom_messages() {
  static UrdfdomMessages handler;
  static const bool kInstalled = [] {
    console_bridge::useOutputHandler(&handler);
    return true;
  }();
  (void)kInstalled;
  UrdfdomMessages::clear();
}

bool finite(const urdf::Pose& pose) {
  return Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z).allFinite() &&
         Eigen::Vector4d(pose.rotation.x, pose.rotation.y, pose.rotation.z, pose.rotation.w)
             .allFinite();
}

/// The checks of one segment's link and joint, before KDL sees them.
void require_physical(const urdf::Link& link, const urdf::Joint& joint, const std::string& file) {
  if (!finite(joint.parent_to_joint_origin_transform)) {
    throw InputError(
        file, "",
        fmt::format("joint '{}': <origin> has a value that is not a finite number", joint.name));
  }
  if (joint.type != urdf::Joint::FIXED) {
    require_usable_axis(file, joint.name,
                        Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z));
  }
  if (joint.limits && joint.type != urdf::Joint::FIXED) {
    const urdf::JointLimits& l = *joint.limits;
    if (!std::isfinite(l.effort) || l.effort < 0.0 || std::isnan(l.lower) || std::isnan(l.upper) ||
        l.lower > l.upper) {
      throw InputError(
          file, "",
          fmt::format("joint '{}': <limit effort=\"{}\" lower=\"{}\" upper=\"{}\"> "
                      "is not usable; allowed: a finite effort >= 0 and lower <= upper",
                      joint.name, format_number(l.effort), format_number(l.lower),
                      format_number(l.upper)));
    }
  }
  if (!link.inertial) return;
  const urdf::Inertial& i = *link.inertial;
  if (!finite(i.origin)) {
    throw InputError(file, "",
                     fmt::format("link '{}': <inertial> <origin> has a value that is not a finite "
                                 "number",
                                 link.name));
  }
  Eigen::Matrix3d inertia;
  inertia << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
  require_physical_inertia(file, link.name, i.mass, inertia);
}

KDL::Frame to_kdl(const urdf::Pose& pose) {
  return KDL::Frame(
      KDL::Rotation::Quaternion(pose.rotation.x, pose.rotation.y, pose.rotation.z, pose.rotation.w),
      KDL::Vector(pose.position.x, pose.position.y, pose.position.z));
}

/// URDF gives the inertia about the centre of mass in the <inertial> frame; KDL wants it about
/// the centre of mass in the link frame: rotate it by the <inertial> origin's rotation.
LinkInertia to_link_inertia(const urdf::Inertial& inertial) {
  const KDL::Frame origin = to_kdl(inertial.origin);
  const KDL::RotationalInertia in_inertial_frame(inertial.ixx, inertial.iyy, inertial.izz,
                                                 inertial.ixy, inertial.ixz, inertial.iyz);
  // A RigidBodyInertia with its centre at the origin rotates as the rotational inertia does.
  const KDL::RigidBodyInertia rotated =
      origin.M * KDL::RigidBodyInertia(0.0, KDL::Vector::Zero(), in_inertial_frame);
  return {inertial.mass, origin.p, rotated.getRotationalInertia()};
}

KDL::RigidBodyInertia to_kdl(const LinkInertia& link, double mass_factor, double com_factor,
                             double inertia_factor) {
  return KDL::RigidBodyInertia(mass_factor * link.mass, com_factor * link.com,
                               (mass_factor * inertia_factor) * link.at_com);
}

KDL::Joint to_kdl(const urdf::Joint& joint, const std::string& file) {
  const KDL::Frame parent_to_joint = to_kdl(joint.parent_to_joint_origin_transform);
  const KDL::Vector axis(joint.axis.x, joint.axis.y, joint.axis.z);
  switch (joint.type) {
    case urdf::Joint::FIXED:
      return KDL::Joint(joint.name, KDL::Joint::None);
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      return KDL::Joint(joint.name, parent_to_joint.p, parent_to_joint.M * axis,
                        KDL::Joint::RotAxis);
    case urdf::Joint::PRISMATIC:
      return KDL::Joint(joint.name, parent_to_joint.p, parent_to_joint.M * axis,
                        KDL::Joint::TransAxis);
    default:
      throw InputError(file, "",
                       fmt::format("joint '{}' is floating or planar; a serial arm has revolute, "
                                   "continuous, prismatic or fixed joints",
                                   joint.name));
  }
}

/// A joint that moves no mass and no inertia (zero-mass links at the end of the chain) makes
/// M(q) singular: forward dynamics would divide by zero, and a run would only diverge. Checked at
/// q = 0; the smallest eigenvalue must be above 1e-12 of the largest.
void require_positive_definite_inertia(const UrdfChain& loaded, const std::filesystem::path& file) {
  const unsigned n = loaded.chain.getNrOfJoints();
  KDL::ChainDynParam dynamics(loaded.chain, KDL::Vector(0.0, 0.0, -9.81));
  KDL::JntArray q(n);
  KDL::JntSpaceInertiaMatrix mass(n);
  dynamics.JntToMass(q, mass);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(mass.data);
  const Eigen::VectorXd& values = eigen.eigenvalues();
  if (!(values.minCoeff() > 1e-12 * std::max(1.0, values.maxCoeff()))) {
    Eigen::Index weakest = 0;
    eigen.eigenvectors().col(0).cwiseAbs().maxCoeff(&weakest);
    throw InputError(
        file.string(), "",
        fmt::format("the inertia matrix is singular (smallest eigenvalue {:.3g} at "
                    "q = 0): joint '{}' moves no mass or inertia; give its links a "
                    "mass or an inertia",
                    values.minCoeff(), loaded.joint_names[static_cast<std::size_t>(weakest)]));
  }
}

/// The 1-based line of a byte offset, for an InputError.
int line_of(const std::string& xml, std::size_t offset) {
  const auto line =
      1 + std::count(xml.begin(), xml.begin() + static_cast<std::ptrdiff_t>(offset), '\n');
  return static_cast<int>(std::min<std::ptrdiff_t>(line, INT_MAX));
}

/// urdfdom 3.0 (Debian 12) hands text from the file to console_bridge as a printf format in
/// some of its error messages (upstream fixed it later: ros/urdfdom pull request 243). A "%s" or
/// "%n" in an attribute urdfdom cannot read would then make vsnprintf read or write through
/// pointers the caller never passed. So no '%' may reach urdfdom: not as a byte, and not as a
/// numeric character reference, which the XML parser decodes before urdfdom sees the text (any
/// "&#" is refused, since a reference with enough digits can wrap around to 37). The chain
/// needs neither; a mesh path with %-escapes is written unescaped.
void refuse_printf_directives(const std::string& xml, const std::string& file) {
  const std::size_t percent = xml.find('%');
  const std::size_t reference = xml.find("&#");
  const std::size_t first = std::min(percent, reference);
  if (first == std::string::npos) return;
  throw InputError(
      file, "",
      fmt::format("{} at byte {}: a URDF may not hold '%' or a numeric character reference "
                  "('&#...;'), because the URDF parser (urdfdom 3.0) would read '%' in its "
                  "error messages as a printf directive",
                  first == percent ? "'%'" : "a numeric character reference", first),
      line_of(xml, first));
}

}  // namespace

UrdfChain load_urdf_chain(const std::filesystem::path& file) {
  return parse_urdf_chain(read_text_file(file, FileKind::kModel), file.string());
}

UrdfChain parse_urdf_chain(const std::string& xml, const std::string& file) {
  if (const auto offset = first_invalid_utf8(xml)) {
    throw InputError(
        file, "", fmt::format("not valid UTF-8 at byte {}: a URDF is XML text in UTF-8", *offset),
        line_of(xml, *offset));
  }
  refuse_printf_directives(xml, file);
  capture_urdfdom_messages();
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  const std::string& why = UrdfdomMessages::errors();
  if (!model || !model->getRoot() || !why.empty()) {
    throw InputError(file, "",
                     why.empty() ? std::string("not a valid URDF (urdfdom could not parse it)")
                                 : fmt::format("not a valid URDF: {}", why));
  }
  UrdfChain out;
  out.robot_name = model->getName();
  urdf::LinkConstSharedPtr link = model->getRoot();
  while (!link->child_links.empty()) {
    if (link->child_links.size() > 1) {
      std::string children;
      for (const auto& child : link->child_links)
        children += (children.empty() ? "" : ", ") + child->name;
      throw InputError(file, "",
                       fmt::format("link '{}' has {} children ({}): not a serial chain", link->name,
                                   link->child_links.size(), children));
    }
    const urdf::LinkConstSharedPtr child = link->child_links.front();
    const urdf::Joint& joint = *child->parent_joint;
    require_physical(*child, joint, file);
    const LinkInertia inertia =
        child->inertial ? to_link_inertia(*child->inertial)
                        : LinkInertia{0.0, KDL::Vector::Zero(), KDL::RotationalInertia::Zero()};
    out.chain.addSegment(KDL::Segment(child->name, to_kdl(joint, file),
                                      to_kdl(joint.parent_to_joint_origin_transform),
                                      to_kdl(inertia, 1.0, 1.0, 1.0)));
    out.link_names.push_back(child->name);
    out.links.push_back(inertia);
    if (joint.type != urdf::Joint::FIXED) {
      out.joint_names.push_back(joint.name);
      const bool limited = joint.limits && joint.type != urdf::Joint::CONTINUOUS;
      out.effort_limit.push_back(joint.limits ? joint.limits->effort : 0.0);
      out.lower_limit.push_back(limited ? joint.limits->lower
                                        : -std::numeric_limits<double>::infinity());
      out.upper_limit.push_back(limited ? joint.limits->upper
                                        : std::numeric_limits<double>::infinity());
    }
    link = child;
  }
  // Every link must hang from the root: a joint cycle, or a second tree, leaves some aside.
  for (const auto& [name, other] : model->links_) {
    if (other != model->getRoot() &&
        std::find(out.link_names.begin(), out.link_names.end(), name) == out.link_names.end()) {
      throw InputError(file, "",
                       fmt::format("link '{}' is not reached from the root link '{}' (the joints "
                                   "form a cycle, or a second tree); allowed: one serial chain "
                                   "from the root",
                                   name, model->getRoot()->name));
    }
  }
  if (out.joint_names.empty()) {
    throw InputError(file, "", "the URDF has no moving joint");
  }
  require_positive_definite_inertia(out, file);
  return out;
}

KDL::Chain scaled_chain(const UrdfChain& loaded, const LinkScaling& scaling,
                        const Payload* payload) {
  KDL::Chain chain = loaded.chain;
  for (std::size_t i = 0; i < loaded.links.size(); ++i) {
    chain.segments[i].setInertia(
        to_kdl(loaded.links[i], scaling.mass[i], scaling.com[i], scaling.inertia[i]));
  }
  if (payload != nullptr) {
    KDL::Segment& last = chain.segments.back();
    const KDL::RotationalInertia at_com(payload->inertia.x(), payload->inertia.y(),
                                        payload->inertia.z(), 0.0, 0.0, 0.0);
    const KDL::Vector com(payload->com.x(), payload->com.y(), payload->com.z());
    last.setInertia(last.getInertia() + KDL::RigidBodyInertia(payload->mass, com, at_com));
  }
  return chain;
}

}  // namespace ctrlbench
