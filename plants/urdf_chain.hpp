// A serial chain read from a URDF file with urdfdom and turned into a KDL::Chain directly (no
// kdl_parser, which pulls in ROS 1). Each child link becomes one segment: the joint sits at the
// joint origin in the parent frame, the segment's tip frame is the child link frame, and the
// link's inertia is expressed in that tip frame, as KDL requires.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <kdl/chain.hpp>
#include <kdl/rotationalinertia.hpp>

#include "core/model/payload.hpp"
#include "plants/link_scaling.hpp"

namespace ctrlbench {

/// A link's inertial parameters as the URDF gives them, in the link frame.
struct LinkInertia {
  double mass = 0.0;
  KDL::Vector com;                ///< centre of mass in the link frame [m]
  KDL::RotationalInertia at_com;  ///< about the centre of mass, link-frame axes [kg m^2]
};

struct UrdfChain {
  KDL::Chain chain;                     ///< with the inertias as given
  std::vector<std::string> link_names;  ///< one per segment, root to tip
  std::vector<LinkInertia> links;       ///< one per segment, root to tip
  std::string robot_name;
  std::vector<std::string> joint_names;          ///< the moving joints, root to tip
  std::vector<double> effort_limit;              ///< URDF <limit effort>, 0 where absent [N m]
  std::vector<double> lower_limit, upper_limit;  ///< [rad]; -inf/inf where absent
};

/// \brief Reads `file` and builds the chain from the root link to the single leaf. Throws
/// InputError naming the file for a missing or malformed file, a branching (non-serial) tree,
/// or a joint type a serial arm cannot have (floating, planar).
UrdfChain load_urdf_chain(const std::filesystem::path& file);

/// \brief The same from the URDF's text; `file` names it in messages (and for the fuzzer).
UrdfChain parse_urdf_chain(const std::string& xml, const std::string& file);

/// \brief The chain with each link's inertial parameters scaled (one factor per link in each
/// list of `scaling`) and, if given, `payload` fixed to the last link.
KDL::Chain scaled_chain(const UrdfChain& loaded, const LinkScaling& scaling,
                        const Payload* payload = nullptr);

}  // namespace ctrlbench
