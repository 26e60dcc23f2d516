#include "reports/tuning_page.hpp"

#include <fmt/format.h>

#include "reports/budget_front.hpp"
#include "reports/convergence_figure.hpp"
#include "reports/page_style.hpp"
#include "reports/table_formats.hpp"
#include "reports/tuning_table.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

std::string pre(const Json& value) { return "<pre>" + html_escape(value.dump(2)) + "</pre>\n"; }

std::string controller_section(const Json& controller, const std::string& section_id) {
  const std::string type = controller.at("type").get<std::string>();
  const Json& runs = controller.at("training_runs");
  const Json& stopped = runs.at("stopped_early");
  std::string out = fmt::format("<section id=\"tuned-{0}-{1}\"><h4>{1}</h4>\n",
                                html_escape(section_id), html_escape(type));
  out += fmt::format(
      "<p>{} evaluations, {} training runs: {} stopped early over the budget, {} unable to beat "
      "the best so far. {}</p>\n",
      controller.at("evaluations").get<long long>(), runs.at("total").get<long long>(),
      stopped.at("budget").get<long long>(), stopped.at("incumbent").get<long long>(),
      controller.at("feasible").get<bool>()
          ? "The tuned gains meet the budget on every training case."
          : "No evaluated gains meet the budget on every training case: these are the least "
            "violating ones.");
  out += "<p>Tuned free parameters:</p>\n" + pre(controller.at("free"));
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
  std::string out = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<title>{0}: ctrlbench tuning</title>\n<style>{1}</style>\n</head>\n<body>\n"
      "<h1>{0}: every controller tuned to one budget</h1>\n",
      html_escape(name), kPageStyle);
  const Json& sections = tuned.at("sections");
  if (sections.size() > 1) {
    out += "<p>Sections:";
    for (const auto& front : budget_front_ids(tuned)) {
      out += fmt::format(" <a href=\"#front-{0}\">front {0}</a>", html_escape(front));
    }
    for (const auto& section : sections) {
      const std::string id = section.at("id").get<std::string>();
      out += fmt::format(" <a href=\"#section-{0}\">{0}</a>", html_escape(id));
    }
    out += "</p>\n";
  }
  for (const auto& front : budget_front_ids(tuned)) {
    out += fmt::format(
        "<h2 id=\"front-{0}\">Front {0}</h2>\n<p>Each controller tuned once per bound, from the "
        "tightest to the loosest; the held-out objective with its 95 % bootstrap interval over "
        "the test cases. A hollow marker: no evaluated gains met the bound on every training "
        "case.</p>\n<figure>{1}<figcaption>front {0}: held-out objective against the "
        "bound</figcaption></figure>\n",
        html_escape(front), budget_front_svg(tuned, front));
    out += render_table(budget_front_table(tuned, front), TableFormat::kHtml);
  }
  for (const auto& section : sections) {
    const std::string id = section.at("id").get<std::string>();
    out += fmt::format("<h2 id=\"section-{0}\">Section {0}</h2>\n", html_escape(id));
    const std::string description = section.value("description", std::string());
    if (!description.empty()) out += "<p>" + html_escape(description) + "</p>\n";
    out += fmt::format(
        "<p>Training sweep <code>{}</code>, held-out test sweep <code>{}</code>. Objective, "
        "budget and optimizer:</p>\n",
        html_escape(section.at("training").at("sweep").get<std::string>()),
        html_escape(section.at("test").at("sweep").get<std::string>()));
    out += pre({{"objective", section.at("objective")},
                {"budget", section.at("budget")},
                {"optimizer", section.at("optimizer")},
                {"early_stopping", section.value("early_stopping", true)}});
    out += "<h3>Held-out comparison</h3>\n" +
           render_table(tuning_comparison_table(section), TableFormat::kHtml);
    out += "<h3>Per controller</h3>\n";
    for (const auto& controller : section.at("controllers")) {
      out += controller_section(controller, id);
    }
  }
  return out + "</body>\n</html>\n";
}

}  // namespace ctrlbench
