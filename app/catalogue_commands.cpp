#include <memory>
#include <ostream>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "app/app.hpp"
#include "app/command_line.hpp"
#include "app/commands.hpp"
#include "core/run/catalogue.hpp"
#include "core/support/nearest_name.hpp"
#include "reports/controller_description.hpp"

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
  nlohmann::json doc;
  try {
    doc = controller_description(name);
  } catch (const InputError& error) {
    fmt::print(err, "error: {}\n", error.detail());
    return kInvalidInput;
  }
  if (as_json) {
    fmt::print(out, "{}\n", doc.dump(2));
    return kSuccess;
  }
  const nlohmann::json& parameters = doc.at("parameters");
  const nlohmann::json& bound = doc.at("declared_bound_with_defaults");
  const auto state_names = doc.at("internal_states").get<std::vector<std::string>>();
  fmt::print(out, "{}: {}\norigin: {}\n\n", name, doc.at("summary").get<std::string>(),
             doc.at("origin").get<std::string>());
  fmt::print(out, "declared settling bound (defaults): {}{}\n", bound.at("kind").get<std::string>(),
             bound.at("seconds").is_null()
                 ? std::string()
                 : fmt::format(", {} s", bound.at("seconds").get<double>()));
  if (const auto statement = bound.at("statement").get<std::string>(); !statement.empty()) {
    fmt::print(out, "  {}\n", statement);
  }
  fmt::print(out, "internal states: {}\n\nparameters:\n",
             state_names.empty() ? std::string("none") : join_names(state_names));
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
  fmt::print(out, "{}\n",
             suite_json_schema(tuning_settings::tuning_json_schema(),
                               falsify_settings::falsify_json_schema())
                 .dump(2));
  return kSuccess;
}

void register_catalogue_commands(CommandLine& line) {
  auto kind = std::make_shared<std::string>("controllers");
  CLI::App& list = line.add("list", "list registered components",
                            [kind, &line] { return list_command(*kind, line.out, line.err); });
  list.add_option("kind", *kind, "controllers, plants, references or disturbances")
      ->check(CLI::IsMember({"controllers", "plants", "references", "disturbances"}));
  line.accept_plugins(list);

  CLI::App& schema = line.add("schema",
                              "print the JSON Schema of suite files (docs/suite.schema.json), "
                              "with the parameters of every registered component",
                              [&line] { return schema_command(line.out); });
  line.accept_plugins(schema);

  struct DescribeOptions {
    std::string controller;
    bool as_json = false;
  };
  auto options = std::make_shared<DescribeOptions>();
  CLI::App& describe = line.add("describe", "print a controller's parameters", [options, &line] {
    return describe_command(options->controller, options->as_json, line.out, line.err);
  });
  describe.add_option("controller", options->controller, "controller name")->required();
  describe.add_flag("--json", options->as_json, "machine-readable output");
  line.accept_plugins(describe);
}

}  // namespace ctrlbench::cli
