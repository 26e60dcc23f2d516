#include "reports/web/tuning_page.hpp"

#include <cstdint>
#include <set>

#include <fmt/format.h>

#include "reports/budget_front.hpp"
#include "reports/convergence_figure.hpp"
#include "reports/table_formats.hpp"
#include "reports/tuning_table.hpp"
#include "reports/web/html_document.hpp"
#include "reports/web/key_value_table.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

std::string controller_section(const Json& controller, const std::string& section_id,
                               NavLink& nav) {
  const std::string type = controller.at("type").get<std::string>();
  const Json& runs = controller.at("training_runs");
  const Json& stopped = runs.at("stopped_early");
  const std::string anchor = element_id("tuned-", section_id + "-" + type);
  nav.children.push_back({type, anchor, {}});
  std::string out = fmt::format("<section id=\"{}\" data-controller=\"{}\"><h4>{}</h4>\n", anchor,
                                html_escape(type), html_escape(type));
  out += fmt::format(
      "<p>{} evaluations, {} training runs: {} stopped early over the budget, {} unable to beat "
      "the best so far. {}</p>\n",
      controller.at("evaluations").get<std::uint64_t>(), runs.at("total").get<std::uint64_t>(),
      stopped.at("budget").get<std::uint64_t>(), stopped.at("incumbent").get<std::uint64_t>(),
      controller.at("feasible").get<bool>()
          ? "The tuned gains meet the budget on every training case."
          : "No evaluated gains meet the budget on every training case: these are the least "
            "violating ones.");
  const Json& at_bound = controller.value("at_bound", Json::array());
  if (!at_bound.empty()) {
    out += fmt::format(
        "<p class=\"warning\">At bound: {} ended within 0.1 % of an end of {} range; the optimum "
        "may lie outside it, so widen the range and tune again.</p>\n",
        html_escape(fmt::format("{}", fmt::join(at_bound, ", "))),
        at_bound.size() == 1 ? "its" : "their");
  }
  if (controller.value("converged", Json()) == false) {
    out +=
        "<p class=\"warning\">Not converged: the replicates' held-out objectives differ by "
        "more than the tolerance, so another seed could give other gains and another "
        "ranking; tune with more evaluations.</p>\n";
  }
  out += key_value_table(controller.at("free"), "tuned free parameters");
  if (controller.contains("replicates")) {
    Json replicates = Json::object();
    for (const auto& replicate : controller.at("replicates")) {
      const auto number = [](const Json& v) {
        return v.is_number() ? fmt::format("{:.6g}", v.get<double>()) : std::string("failed");
      };
      replicates[fmt::format("seed {}", replicate.at("seed").get<std::uint64_t>())] =
          fmt::format("train {}, test {}{}", number(replicate.at("training_objective")),
                      number(replicate.at("test_objective")),
                      replicate.at("feasible").get<bool>() ? "" : ", infeasible");
    }
    out += key_value_table(replicates, "replicates");
  }
  Json stages = Json::object();
  for (const auto& stage : controller.value("stages", Json::array())) {
    stages[stage.at("stage").get<std::string>()] =
        fmt::format("{}: {} evaluations{}, stopped on {}", stage.at("algorithm").get<std::string>(),
                    stage.at("evaluations").get<std::uint64_t>(),
                    stage.at("restarts").get<std::uint64_t>() > 0
                        ? fmt::format(", {} restarts", stage.at("restarts").get<std::uint64_t>())
                        : std::string(),
                    stage.at("stopped").get<std::string>());
  }
  if (!stages.empty()) out += key_value_table(stages, "why each stage stopped");
  out += fmt::format(
      "<figure>{}<figcaption>{}: best feasible training objective after each "
      "evaluation</figcaption></figure>\n",
      convergence_svg(controller.at("convergence"), controller.value("local_from_evaluation", 0LL),
                      type + ": convergence"),
      html_escape(type));
  return out + "</section>\n";
}

}  // namespace

std::string render_tuning_page(const Json& tuned) {
  const std::string name = tuned.at("suite").at("name").get<std::string>();
  std::vector<NavLink> nav;
  std::set<std::string> controllers;
  std::string out =
      fmt::format("<h1>{}: every controller tuned to one budget</h1>\n", html_escape(name));
  for (const auto& front : budget_front_ids(tuned)) {
    const std::string anchor = element_id("front-", front);
    nav.push_back({"Front " + front, anchor, {}});
    out += fmt::format(
        "<h2 id=\"{0}\">Front {1}</h2>\n<p>Each controller tuned once per bound, from the "
        "tightest to the loosest; the held-out objective with its 95 % bootstrap interval over "
        "the test cases. A hollow marker: no evaluated gains met the bound on every training "
        "case.</p>\n<figure>{2}<figcaption>front {1}: held-out objective against the "
        "bound</figcaption></figure>\n",
        anchor, html_escape(front), budget_front_svg(tuned, front));
    out += render_table(budget_front_table(tuned, front), TableFormat::kHtml);
  }
  for (const auto& section : tuned.at("sections")) {
    const std::string id = section.at("id").get<std::string>();
    const std::string anchor = element_id("section-", id);
    nav.push_back({"Section " + id, anchor, {}});
    out += fmt::format("<h2 id=\"{}\">Section {}</h2>\n", anchor, html_escape(id));
    const std::string description = section.value("description", std::string());
    if (!description.empty()) out += "<p>" + html_escape(description) + "</p>\n";
    for (const auto& line : tuning_statement(section)) out += "<p>" + html_escape(line) + "</p>\n";
    out += key_value_table({{"objective", section.at("objective")},
                            {"budget", section.at("budget")},
                            {"optimizer", section.at("optimizer")},
                            {"early_stopping", section.value("early_stopping", true)}},
                           "objective, budget and optimizer");
    const std::string held_out = anchor + "-held-out";
    nav.back().children.push_back({"held-out comparison", held_out, {}});
    out += fmt::format("<h3 id=\"{}\">Held-out comparison</h3>\n", held_out) +
           render_table(tuning_comparison_table(section), TableFormat::kHtml);
    out += "<h3>Per controller</h3>\n";
    for (const auto& controller : section.at("controllers")) {
      controllers.insert(controller.at("type").get<std::string>());
      out += controller_section(controller, id, nav.back());
    }
  }
  return html_document(name + ": ctrlbench tuning", nav,
                       {{"controller", {controllers.begin(), controllers.end()}}}, out);
}

}  // namespace ctrlbench
