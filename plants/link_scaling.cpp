#include "plants/link_scaling.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include <fmt/format.h>

#include "core/error.hpp"

namespace ctrlbench {
namespace {

/// A uniform double in [0, 1) from the top 53 bits of one engine output.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// A standard normal truncated to +-3 by rejection (Box-Muller, cosine branch).
double truncated_normal(std::mt19937_64& rng) {
  for (;;) {
    const double u1 = 1.0 - uniform01(rng);  // in (0, 1]: log(u1) is finite
    const double u2 = uniform01(rng);
    const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
    if (std::abs(z) <= 3.0) return z;
  }
}

constexpr NameTable<SpreadDistribution, 2> kSpreadDistributionNames{
    {{SpreadDistribution::kUniform, "uniform"}, {SpreadDistribution::kNormal, "normal"}}};

/// One factor per link from `values` (one for all links, or one per link); `key` names the
/// parameter in the error.
std::vector<double> per_link(const std::vector<double>& values, const char* key,
                             const std::vector<std::string>& link_names, const std::string& role) {
  const std::size_t n = link_names.size();
  if (values.size() == 1) return std::vector<double>(n, values[0]);
  if (values.size() == n) return values;
  std::string names;
  for (const auto& name : link_names) names += (names.empty() ? "" : ", ") + name;
  throw InputError(
      "", fmt::format("{}.{}", role, key),
      fmt::format("expected 1 or {} numbers, one per link ({}), got {}", n, names, values.size()));
}

}  // namespace

const ParameterBinding<LinkScalingParameters>& link_scaling_parameters() {
  using P = LinkScalingParameters;
  static const auto kParameters =
      ParameterBinding<P>()
          .number_list(
              "mass_scale", &P::mass_scale, {1.0}, Range::greater_than(0.0), 0, "",
              "factor on each link's mass and rotational inertia (one for all links, or one "
              "per link, root to tip)")
          .number_list("com_scale", &P::com_scale, {1.0}, Range::at_least(0.0), 0, "",
                       "factor on each link's centre-of-mass position in its link frame")
          .number_list("inertia_scale", &P::inertia_scale, {1.0}, Range::greater_than(0.0), 0, "",
                       "factor on each link's rotational inertia about its centre of mass")
          .number(
              "mass_spread", &P::mass_spread, 0.0, Range::closed(0.0, 0.3), "",
              "random factor on each link's mass: uniform in [1-s, 1+s], or normal with standard "
              "deviation s truncated at 3 s; multiplies mass_scale")
          .number("com_spread", &P::com_spread, 0.0, Range::closed(0.0, 0.3), "",
                  "random factor on each link's centre-of-mass position, as mass_spread")
          .number("inertia_spread", &P::inertia_spread, 0.0, Range::closed(0.0, 0.3), "",
                  "random factor on each link's rotational inertia, as mass_spread")
          .choice("spread_distribution", &P::spread_distribution, kSpreadDistributionNames,
                  SpreadDistribution::kUniform, "distribution of the random factors")
          .integer("spread_seed", &P::spread_seed, 0, Range::at_least(0.0),
                   "seed of the random factors (std::mt19937_64)");
  return kParameters;
}

LinkScaling link_scaling(const LinkScalingParameters& params,
                         const std::vector<std::string>& link_names, const std::string& role) {
  LinkScaling out{per_link(params.mass_scale, "mass_scale", link_names, role),
                  per_link(params.com_scale, "com_scale", link_names, role),
                  per_link(params.inertia_scale, "inertia_scale", link_names, role)};
  const double spread[3] = {params.mass_spread, params.com_spread, params.inertia_spread};
  if (spread[0] == 0.0 && spread[1] == 0.0 && spread[2] == 0.0) return out;
  const bool normal = params.spread_distribution == SpreadDistribution::kNormal;
  std::mt19937_64 rng(params.spread_seed);
  std::vector<double>* factors[3] = {&out.mass, &out.com, &out.inertia};
  for (std::size_t i = 0; i < link_names.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      const double unit = normal ? truncated_normal(rng) : 2.0 * uniform01(rng) - 1.0;
      (*factors[k])[i] *= 1.0 + spread[k] * unit;
    }
  }
  return out;
}

}  // namespace ctrlbench
