// Sums of sinusoids d_j(t) = sum_k a_k sin(omega_k t + phase_k) on chosen joints, and the paper's
// disturbance as a preset of it (Section 4):
//   d1 = 0.5 sin(200 pi t) + 0.2 sin(t),  d2 = 0.5 sin(200 pi t) + 0.2 cos(2t)   [N m].
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/json/json_path.hpp"
#include "core/math/vector_math.hpp"
#include "core/params/parameter_binding.hpp"
#include "core/scenario/disturbance.hpp"
#include "core/scenario/dof_check.hpp"

namespace ctrlbench {
namespace {

struct SinusoidTerm {
  Eigen::Index joint;  // 0-based
  double amplitude;
  double omega;  // rad/s
  double phase;
};

// Terms of the same frequency and phase on several joints share one sine per evaluation (the
// paper's 100 Hz term acts on both joints), and the sines are taken two per call
// (core/math/vector_math.hpp).
class SinusoidSum : public Disturbance {
 public:
  bool depends_on_state() const override { return false; }

  void evaluate(double t, const ConstVectorRef&, const ConstVectorRef&,
                VectorRef out) const override {
    const Eigen::Index dof = amplitudes_.rows();
    const auto count = static_cast<Eigen::Index>(waves_.size());
    for (Eigen::Index k = 0; k < count; ++k) {
      wave_values_[k] =
          waves_[static_cast<std::size_t>(k)].omega * t + waves_[static_cast<std::size_t>(k)].phase;
    }
    vector_math::sin_each(wave_values_.data(), wave_values_.data(), count);
    out.setZero();
    for (Eigen::Index k = 0; k < count; ++k) {
      const double* amplitude = amplitudes_.col(k).data();
      for (Eigen::Index j = 0; j < dof; ++j) out[j] += wave_values_[k] * amplitude[j];
    }
  }

 protected:
  void set_terms(const std::vector<SinusoidTerm>& terms, Eigen::Index dof) {
    waves_.clear();
    std::vector<Eigen::Index> wave_of_term;
    for (const auto& term : terms) {
      std::size_t k = 0;
      while (k < waves_.size() &&
             (waves_[k].omega != term.omega || waves_[k].phase != term.phase)) {
        ++k;
      }
      if (k == waves_.size()) waves_.push_back({term.omega, term.phase});
      wave_of_term.push_back(static_cast<Eigen::Index>(k));
    }
    amplitudes_ = Matrix::Zero(dof, static_cast<Eigen::Index>(waves_.size()));
    wave_values_ = Vector::Zero(static_cast<Eigen::Index>(waves_.size()));
    for (std::size_t i = 0; i < terms.size(); ++i) {
      amplitudes_(terms[i].joint, wave_of_term[i]) += terms[i].amplitude;
    }
  }

 private:
  struct Wave {
    double omega;
    double phase;
  };
  std::vector<Wave> waves_;
  Matrix amplitudes_;           ///< joint x wave
  mutable Vector wave_values_;  ///< scratch: the phase, then the sine, of each wave
};

class SinusoidDisturbance final : public SinusoidSum {
 public:
  const ParameterSchema& schema() const override { return parameters().schema(); }

  void configure(const nlohmann::json& params, Eigen::Index dof) override {
    parameters().assign(params, *this);
    std::vector<SinusoidTerm> parsed;
    for (std::size_t k = 0; k < terms_.size(); ++k) {
      const TermParameters& term = terms_[k];
      const Eigen::Index joint =
          joint_index(term.joint, dof, member_path(element_path("terms", k), "joint"));
      parsed.push_back(
          {joint, term.amplitude, 2.0 * std::numbers::pi * term.frequency, term.phase});
    }
    set_terms(parsed, dof);
  }

 private:
  /// One term as given: a 1-based joint and the frequency in Hz.
  struct TermParameters {
    long long joint;
    double amplitude;
    double frequency;
    double phase;
  };

  static const ParameterBinding<SinusoidDisturbance>& parameters() {
    using Term = TermParameters;
    static const auto kParameters = ParameterBinding<SinusoidDisturbance>().object_list(
        "terms", &SinusoidDisturbance::terms_, nlohmann::json::array(),
        ParameterBinding<Term>()
            .integer("joint", &Term::joint, 1, Range::at_least(1),
                     "joint the term acts on, 1-based")
            .number("amplitude", &Term::amplitude, 0.0, Range::any(), "N m", "amplitude")
            .number("frequency", &Term::frequency, 0.0, Range::at_least(0.0), "Hz", "frequency")
            .number("phase", &Term::phase, 0.0, Range::any(), "rad",
                    "phase; pi/2 turns the sine into a cosine"),
        "the sinusoids; each is amplitude sin(2 pi frequency t + phase) on one joint");
    return kParameters;
  }

  std::vector<TermParameters> terms_;
};

class PaperDisturbance final : public SinusoidSum {
 public:
  const ParameterSchema& schema() const override { return parameters().schema(); }

  void configure(const nlohmann::json& params, Eigen::Index dof) override {
    require_dof("the 'paper' disturbance", 2, dof);
    constexpr double kPi = std::numbers::pi;
    // A bare configure({}) (the plugin check, tests) gets the paper's amplitudes: the schema
    // fills "scale" in, and resolving resolved parameters again leaves them as they are.
    parameters().assign(parameters().schema().resolve(params, "", 2), *this);
    const double k = scale_;
    set_terms({{0, 0.5 * k, 200.0 * kPi, 0.0},
               {0, 0.2 * k, 1.0, 0.0},
               {1, 0.5 * k, 200.0 * kPi, 0.0},
               {1, 0.2 * k, 2.0, kPi / 2.0}},  // 0.2 cos(2t) = 0.2 sin(2t + pi/2)
              dof);
  }

 private:
  static const ParameterBinding<PaperDisturbance>& parameters() {
    static const auto kParameters = ParameterBinding<PaperDisturbance>().number(
        "scale", &PaperDisturbance::scale_, 1.0, Range::at_least(0.0), "",
        "factor on every amplitude (1: the paper's; 2: twice as strong)");
    return kParameters;
  }

  double scale_ = 0.0;
};

}  // namespace
}  // namespace ctrlbench

CTRLBENCH_REGISTER_DISTURBANCE(ctrlbench::SinusoidDisturbance, "sinusoids",
                               "sum of sinusoids, each on one joint")
CTRLBENCH_REGISTER_DISTURBANCE(ctrlbench::PaperDisturbance, "paper",
                               "Section 4 of the APTBC paper: 100 Hz plus slow terms (2 DOF)")
