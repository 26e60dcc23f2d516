#include <ostream>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "app/app.hpp"
#include "app/commands.hpp"
#include "core/io/nearest_name.hpp"
#include "core/run/catalogue.hpp"

namespace ctrlbench::cli {
namespace {

template <typename Product>
void print_entries(std::ostream& out) {
  const auto& registry = Registry<Product>::instance();
  for (const auto& name : registry.names()) {
    const auto* entry = registry.find(name);
    fmt::print(out, "{:<20} {:<10} {}\n", name, entry->origin, entry->summary);
  }
}

}  // namespace

int list_command(const std::string& kind, std::ostream& out, std::ostream&) {
  if (kind == "controllers") print_entries<Controller>(out);
  if (kind == "plants") print_entries<PlantBuilder>(out);
  if (kind == "references") print_entries<ReferenceTrajectory>(out);
  if (kind == "disturbances") print_entries<Disturbance>(out);
  return kSuccess;
}

int describe_command(const std::string& name, bool as_json, std::ostream& out, std::ostream& err) {
  const auto& registry = ControllerRegistry::instance();
  const auto controller = registry.create(name);
  if (!controller) {
    fmt::print(err, "error: unknown controller '{}'{}; known: {}{}\n", name,
               did_you_mean(name, registry.names()), join_names(registry.names()),
               kUnknownControllerHint);
    return kInvalidInput;
  }
  const nlohmann::json parameters = controller->schema().describe();
  // The bound and the internal states depend on the gains: show them for the defaults, on the
  // paper's arm.
  const auto plant = PlantRegistry::instance().create("two-link-arm");
  const PlantModels models =
      plant->build(plant->schema(ModelRole::kTruth).resolve(nullptr, "", 0),
                   plant->schema(ModelRole::kNominal).resolve(nullptr, "", 0));
  controller->configure(controller->schema().resolve(nullptr, "", 2), *models.nominal);
  const SettlingBound bound = controller->declared_bound();
  if (as_json) {
    nlohmann::json doc = {{"name", name},
                          {"summary", registry.find(name)->summary},
                          {"origin", registry.find(name)->origin},
                          {"declared_bound_with_defaults", bound},
                          {"internal_states", controller->state_names()},
                          {"parameters", parameters}};
    fmt::print(out, "{}\n", doc.dump(2));
    return kSuccess;
  }
  fmt::print(out, "{}: {}\norigin: {}\n\n", name, registry.find(name)->summary,
             registry.find(name)->origin);
  fmt::print(out, "declared settling bound (defaults): {}{}\n",
             SettlingBound::kind_name(bound.kind),
             bound.seconds ? fmt::format(", {} s", *bound.seconds) : std::string());
  if (!bound.statement.empty()) fmt::print(out, "  {}\n", bound.statement);
  fmt::print(out, "internal states: {}\n\nparameters:\n",
             controller->state_names().empty() ? std::string("none")
                                               : join_names(controller->state_names()));
  // The same facts as --json: every member of a parameter's description, the known ones in a
  // readable order, any other as "key: value".
  for (const auto& p : parameters) {
    std::string head = p.at("name").get<std::string>() + "  " + p.at("type").get<std::string>();
    if (p.contains("length")) {
      const auto& length = p.at("length");
      head += length == "dof" ? ", one per joint (or one number for all)"
                              : fmt::format(", {} entries", length.dump());
    }
    if (p.contains("unit") && !p.at("unit").get<std::string>().empty()) {
      head += fmt::format("  [{}]", p.at("unit").get<std::string>());
    }
    fmt::print(out, "  {}\n", head);
    std::string facts = "default " + p.at("default").dump();
    if (p.contains("range")) facts += "; " + p.at("range").get<std::string>();
    if (p.contains("choices")) {
      facts += "; allowed: " + join_names(p.at("choices").get<std::vector<std::string>>());
    }
    fmt::print(out, "      {}\n", facts);
    for (const auto& [key, value] : p.items()) {
      if (key == "name" || key == "type" || key == "length" || key == "unit" || key == "default" ||
          key == "range" || key == "choices" || key == "description") {
        continue;
      }
      fmt::print(out, "      {}: {}\n", key,
                 value.is_string() ? value.get<std::string>() : value.dump());
    }
    fmt::print(out, "      {}\n", p.at("description").get<std::string>());
  }
  return kSuccess;
}

int schema_command(std::ostream& out) {
  fmt::print(out, "{}\n", suite_json_schema().dump(2));
  return kSuccess;
}

}  // namespace ctrlbench::cli
