#include "controllers/fuzzy_basis.hpp"

#include <algorithm>
#include <cmath>

namespace ctrlbench {

void FuzzyBasis::configure(const Vector& centres, double width, const Eigen::Vector3d& input_scale,
                           Eigen::Index input_count) {
  centres_ = centres;
  centres_squared_ = centres.array().square();
  inverse_two_sigma_squared_ = 1.0 / (2.0 * width * width);
  input_scale_ = input_scale;
  const Eigen::Index rules = centres.size();
  spacing_ = rules > 1 ? (centres[rules - 1] - centres[0]) / static_cast<double>(rules - 1) : 0.0;
  evenly_spaced_ = rules > 2 && spacing_ > 0.0;
  for (Eigen::Index l = 1; l < rules && evenly_spaced_; ++l) {
    const double expected = centres[0] + static_cast<double>(l) * spacing_;
    evenly_spaced_ = std::abs(centres[l] - expected) <= 1e-12 * (1.0 + std::abs(expected));
  }
  input_count_ = input_count;
  // exp(-E) must stay a normal number: E below 700.
  const double e =
      inverse_two_sigma_squared_ * static_cast<double>(input_count) * spacing_ * spacing_;
  evenly_spaced_ = evenly_spaced_ && e < 700.0;
  step_decay_ = std::exp(-e);
  scratch_ = Vector::Zero(rules);
}

double FuzzyBasis::evaluate_evenly_spaced(double weighted_sum, double* basis) const {
  const Eigen::Index rules = centres_.size();
  const double k = inverse_two_sigma_squared_;
  const auto n = static_cast<double>(input_count_);
  // The rule nearest the peak of the parabola 2 B c - N c^2, at c = B / N.
  double position = std::round((weighted_sum / n - centres_[0]) / spacing_);
  if (!(position >= 0.0)) position = 0.0;  // also NaN: then d, and the basis, are NaN
  const auto m = static_cast<Eigen::Index>(std::min(position, static_cast<double>(rules - 1)));
  const double d = 2.0 * k * spacing_ * (weighted_sum - n * centres_[m]);
  const double s = step_decay_;
  const double s2 = s * s;
  const double r = std::exp(d);  // inf or 0 only when m is an end rule, and then unused
  if (basis != nullptr) basis[m] = 1.0;
  double total = 1.0, total_squares = 1.0;
  double u = 1.0, factor = r * s;  // u_(m+1) / u_m
  for (Eigen::Index l = m + 1; l < rules; ++l, factor *= s2) {
    u *= factor;
    if (basis != nullptr) basis[l] = u;
    total += u;
    total_squares += u * u;
  }
  u = 1.0;
  factor = s / r;  // u_(m-1) / u_m
  for (Eigen::Index l = m - 1; l >= 0; --l, factor *= s2) {
    u *= factor;
    if (basis != nullptr) basis[l] = u;
    total += u;
    total_squares += u * u;
  }
  if (basis != nullptr) {
    const double scale = 1.0 / total;
    for (Eigen::Index l = 0; l < rules; ++l) basis[l] *= scale;
  }
  return total_squares / (total * total);
}

double FuzzyBasis::squared_norm(double weighted_sum, Eigen::Index input_count) const {
  if (evenly_spaced_ && input_count == input_count_) {
    return evaluate_evenly_spaced(weighted_sum, nullptr);
  }
  return evaluate(weighted_sum, input_count, scratch_);
}

double FuzzyBasis::evaluate(const ConstVectorRef& q, const ConstVectorRef& dq,
                            const ConstVectorRef& e, VectorRef basis) const {
  const double b =
      input_scale_[0] * q.sum() + input_scale_[1] * dq.sum() + input_scale_[2] * e.sum();
  return evaluate(b, q.size() + dq.size() + e.size(), basis);
}

double FuzzyBasis::evaluate(double weighted_sum, Eigen::Index input_count, VectorRef basis) const {
  const Eigen::Index rules = centres_.size();
  const double n = static_cast<double>(input_count);
  if (evenly_spaced_ && input_count == input_count_) {
    return evaluate_evenly_spaced(weighted_sum, basis.data());
  }
  double largest = -INFINITY;
  for (Eigen::Index l = 0; l < rules; ++l) {  // log firing strengths, less the common A
    basis[l] =
        (2.0 * weighted_sum * centres_[l] - n * centres_squared_[l]) * inverse_two_sigma_squared_;
    largest = std::max(largest, basis[l]);
  }
  double total = 0.0, total_squares = 0.0;
  for (Eigen::Index l = 0; l < rules; ++l) {  // log-sum-exp: the largest term is exp(0) = 1
    const double strength = std::exp(basis[l] - largest);
    basis[l] = strength;
    total += strength;
    total_squares += strength * strength;
  }
  basis *= 1.0 / total;
  return total_squares / (total * total);  // S^T S
}

}  // namespace ctrlbench
