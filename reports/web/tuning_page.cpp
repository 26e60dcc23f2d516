#include "reports/web/tuning_page.hpp"

#include <cstdint>
#include <optional>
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

std::string controller_section(const TunedController& controller, const std::string& section_id,
                               NavLink& nav) {
  const std::string& type = controller.type;
  const std::string anchor = element_id("tuned-", section_id + "-" + type);
  nav.children.push_back({type, anchor, {}});
  std::string out = fmt::format("<section id=\"{}\" data-controller=\"{}\"><h4>{}</h4>\n", anchor,
                                html_escape(type), html_escape(type));
  out += fmt::format(
      "<p>{} evaluations, {} training runs: {} stopped early over the budget, {} unable to beat "
      "the best so far. {}</p>\n",
      controller.evaluations, controller.training_runs, controller.stopped_over_budget,
      controller.stopped_by_incumbent,
      controller.feasible
          ? "The tuned gains meet the budget on every training case."
          : "No evaluated gains meet the budget on every training case: these are the least "
            "violating ones.");
  if (!controller.at_bound.empty()) {
    out += fmt::format(
        "<p class=\"warning\">At bound: {} ended within 0.1 % of an end of {} range; the optimum "
        "may lie outside it, so widen the range and tune again.</p>\n",
        html_escape(fmt::format("{}", fmt::join(controller.at_bound, ", "))),
        controller.at_bound.size() == 1 ? "its" : "their");
  }
  if (controller.converged == false) {
    out +=
        "<p class=\"warning\">Not converged: the replicates' held-out objectives differ by "
        "more than the tolerance, so another seed could give other gains and another "
        "ranking; tune with more evaluations.</p>\n";
  }
  out += key_value_table(Json(controller.free), "tuned free parameters");
  if (!controller.replicates.empty()) {
    Json replicates = Json::object();
    for (const auto& replicate : controller.replicates) {
      const auto number = [](const std::optional<double>& v) {
        return v ? fmt::format("{:.6g}", *v) : std::string("failed");
      };
      replicates[fmt::format("seed {}", replicate.seed)] =
          fmt::format("train {}, test {}{}", number(replicate.training_objective),
                      number(replicate.test_objective), replicate.feasible ? "" : ", infeasible");
    }
    out += key_value_table(replicates, "replicates");
  }
  Json stages = Json::object();
  for (const auto& stage : controller.stages) {
    stages[stage.stage] = fmt::format(
        "{}: {} evaluations{}, stopped on {}", stage.algorithm, stage.evaluations,
        stage.restarts > 0 ? fmt::format(", {} restarts", stage.restarts) : std::string(),
        stage.stopped);
  }
  if (!stages.empty()) out += key_value_table(stages, "why each stage stopped");
  out += fmt::format(
      "<figure>{}<figcaption>{}: best feasible training objective after each "
      "evaluation</figcaption></figure>\n",
      convergence_svg(controller.convergence, controller.local_from_evaluation,
                      type + ": convergence"),
      html_escape(type));
  return out + "</section>\n";
}

}  // namespace

std::string render_tuning_page(const TunedFile& tuned) {
  const std::string& name = tuned.suite_name;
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
  for (const auto& section : tuned.sections) {
    const std::string anchor = element_id("section-", section.id);
    nav.push_back({"Section " + section.id, anchor, {}});
    out += fmt::format("<h2 id=\"{}\">Section {}</h2>\n", anchor, html_escape(section.id));
    if (!section.description.empty()) out += "<p>" + html_escape(section.description) + "</p>\n";
    for (const auto& line : tuning_statement(section)) out += "<p>" + html_escape(line) + "</p>\n";
    out += key_value_table(section.declared, "objective, budget and optimizer");
    const std::string held_out = anchor + "-held-out";
    nav.back().children.push_back({"held-out comparison", held_out, {}});
    out += fmt::format("<h3 id=\"{}\">Held-out comparison</h3>\n", held_out) +
           render_table(tuning_comparison_table(section), TableFormat::kHtml);
    out += "<h3>Per controller</h3>\n";
    for (const auto& controller : section.controllers) {
      controllers.insert(controller.type);
      out += controller_section(controller, section.id, nav.back());
    }
  }
  return html_document(name + ": ctrlbench tuning", nav,
                       {{"controller", {controllers.begin(), controllers.end()}}}, out);
}

}  // namespace ctrlbench
