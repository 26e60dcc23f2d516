#include "core/model/payload.hpp"

#include "core/params/parameter_binding.hpp"

namespace ctrlbench {
namespace {

const ParameterBinding<Payload>& payload_parameters() {
  static const auto kParameters =
      ParameterBinding<Payload>()
          .number("mass", &Payload::mass, 1.0, Range::greater_than(0.0), "kg", "payload mass")
          .number_list("com", &Payload::com, {0.0, 0.0, 0.0}, Range::any(), 3, "m",
                       "payload centre of mass in the frame of the arm's last link")
          .number_list("inertia", &Payload::inertia, {0.0, 0.0, 0.0}, Range::at_least(0.0), 3,
                       "kg m^2",
                       "principal moments of inertia about the payload's centre of mass, along "
                       "the last link's axes")
          .number("time", &Payload::time, 0.0, Range::at_least(0.0), "s",
                  "time at which the true arm picks the payload up");
  return kParameters;
}

}  // namespace

const ParameterSchema& Payload::schema() { return payload_parameters().schema(); }

Payload Payload::from_json(const nlohmann::json& params) {
  return payload_parameters().values(params);
}

}  // namespace ctrlbench
