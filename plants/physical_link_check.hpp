// Physical validity of a link's inertial parameters and a joint's axis, as a model file gives
// them. Without it a NaN, infinite or negative mass or inertia, or a zero axis, only shows up
// later as a singular inertia matrix ("joint ... moves no mass or inertia") or, worse, as a run
// that completes with a physically impossible body (negative inertia hidden by armature).
#pragma once

#include <string>

#include <Eigen/Core>

namespace ctrlbench {

/// The heaviest link accepted [kg], and the largest principal moment [kg m^2]: far above any
/// manipulator, far below where the dynamics lose all precision (1e308 overflows in M(q)).
inline constexpr double kMaxLinkMass = 1e6;
inline constexpr double kMaxLinkInertia = 1e6;

/// \brief Throws InputError(file, "", "link 'NAME': ...") naming the broken condition unless
/// the mass is finite and in [0, kMaxLinkMass], the inertia tensor about the centre of mass is
/// finite and symmetric positive semi-definite with principal moments at most kMaxLinkInertia,
/// and, when no moment is zero, the moments satisfy the triangle inequalities (each at most the
/// sum of the other two). A tensor with a zero moment (a point mass, a rod, or only the moment
/// about the joint axis, as some published arm models give) is accepted.
void require_physical_inertia(const std::string& file, const std::string& link, double mass,
                              const Eigen::Matrix3d& inertia);

/// \brief Throws InputError(file, "", "joint 'NAME': ...") unless `axis` is finite and long
/// enough to be normalised.
void require_usable_axis(const std::string& file, const std::string& joint,
                         const Eigen::Vector3d& axis);

}  // namespace ctrlbench
