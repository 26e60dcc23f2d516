#include "plants/physical_link_check.hpp"

#include <cmath>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>

#include "core/error.hpp"
#include "core/params/range.hpp"

namespace ctrlbench {

void require_physical_inertia(const std::string& file, const std::string& link, double mass,
                              const Eigen::Matrix3d& inertia) {
  const auto refuse = [&](const std::string& problem) {
    throw InputError(file, "", fmt::format("link '{}': {}", link, problem));
  };
  if (!std::isfinite(mass) || mass < 0.0 || mass > kMaxLinkMass) {
    refuse(
        fmt::format("<inertial> mass = {} is not physical; allowed: a finite mass from 0 to "
                    "{:g} kg",
                    format_number(mass), kMaxLinkMass));
  }
  if (!inertia.allFinite()) {
    refuse(
        "<inertia> has a value that is not a finite number; allowed: finite ixx, ixy, ixz, "
        "iyy, iyz, izz");
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(inertia, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d moments = eigen.eigenvalues();  // ascending
  // Relative tolerance: the URDF's digits, not the physics, decide equality.
  const double scale = std::max(moments.cwiseAbs().maxCoeff(), 1e-300);
  const double tolerance = 1e-9 * scale;
  const std::string given = fmt::format("principal moments ({:.6g}, {:.6g}, {:.6g}) kg m^2",
                                        moments[0], moments[1], moments[2]);
  if (moments[0] < -tolerance) {
    refuse(
        fmt::format("the inertia tensor is not positive semi-definite: {}; allowed: moments "
                    ">= 0",
                    given));
  }
  if (moments[2] > kMaxLinkInertia) {
    refuse(
        fmt::format("the inertia tensor is not physical: {}; allowed: moments of at most "
                    "{:g} kg m^2",
                    given, kMaxLinkInertia));
  }
  // Each moment is at most the sum of the other two (for the largest, that is the only check).
  // Checked for a full tensor: one with a zero moment is a point mass, a rod, or a model that
  // gives only the moment about the joint axis (the shipped Puma 560's link 1: (0, 0, 0.35)),
  // which moves correctly about that axis.
  if (moments[0] > tolerance && moments[2] > moments[0] + moments[1] + tolerance) {
    refuse(
        fmt::format("the inertia tensor breaks the triangle inequality: {}; allowed: each "
                    "moment at most the sum of the other two",
                    given));
  }
}

void require_usable_axis(const std::string& file, const std::string& joint,
                         const Eigen::Vector3d& axis) {
  if (!axis.allFinite() || !(axis.norm() > 1e-9)) {
    throw InputError(file, "",
                     fmt::format("joint '{}': <axis xyz=\"{} {} {}\"> cannot be normalised; "
                                 "allowed: a finite, non-zero axis",
                                 joint, format_number(axis.x()), format_number(axis.y()),
                                 format_number(axis.z())));
  }
}

}  // namespace ctrlbench
