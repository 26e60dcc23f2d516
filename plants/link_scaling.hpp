// Per-link parameter uncertainty of an arm read from a model file: each link's mass, centre of
// mass (its position in the link frame) and rotational inertia (about the centre of mass) is
// multiplied by a factor, given explicitly and/or drawn from a seeded distribution.
//   mass factor    s_m: m -> s_m m and I_c -> s_m I_c (a denser link of the same shape)
//   com factor     s_c: c -> s_c c
//   inertia factor s_I: I_c -> s_I I_c
// Draws come from std::mt19937_64 turned into uniforms by hand (53 bits per double) and into
// normals by Box-Muller, so the same seed gives the same factors on every standard library.
// Link i takes three draws, (mass, com, inertia), in root-to-tip order, whatever the spreads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/params/parameter_binding.hpp"

namespace ctrlbench {

enum class SpreadDistribution { kUniform, kNormal };

/// \brief The link-scaling parameters of a plant read from a model file (one factor for all
/// links, or one per link, root to tip).
struct LinkScalingParameters {
  std::vector<double> mass_scale;
  std::vector<double> com_scale;
  std::vector<double> inertia_scale;
  double mass_spread;
  double com_spread;
  double inertia_spread;
  SpreadDistribution spread_distribution;
  std::uint64_t spread_seed;
};

struct LinkScaling {
  std::vector<double> mass;     ///< one factor per link
  std::vector<double> com;      ///< one factor per link
  std::vector<double> inertia;  ///< one factor per link
};

/// mass_scale, com_scale, inertia_scale, mass_spread, com_spread, inertia_spread,
/// spread_distribution and spread_seed: a plant's binding include()s them.
const ParameterBinding<LinkScalingParameters>& link_scaling_parameters();

/// \brief The factors for `link_names.size()` links. `role` ("true" or "nominal") names the
/// parameters in errors.
LinkScaling link_scaling(const LinkScalingParameters& params,
                         const std::vector<std::string>& link_names, const std::string& role);

}  // namespace ctrlbench
