#include "reports/bound_summary_table.hpp"

namespace ctrlbench {

ComparisonTable bound_summary_table(const nlohmann::json& report) {
  ComparisonTable table;
  table.columns = {{"controller", "", false}, {"bound", "", false},    {"declared", "s", true},
                   {"runs", "", true},        {"finished", "", true},  {"respected", "", true},
                   {"violations", "", true},  {"unsettled", "", true}, {"undecided", "", true},
                   {"worst ratio", "", true}, {"worst run", "", false}};
  if (!report.contains("bound_summary")) return table;
  const auto count = [](const nlohmann::json& v) {
    return TableCell{std::to_string(v.get<long long>()), static_cast<double>(v.get<long long>())};
  };
  for (const auto& [controller, entry] : report.at("bound_summary").items()) {
    if (entry.at("declared_bound").is_null()) continue;
    const nlohmann::json& worst = entry.at("worst_ratio");
    const double bound = entry.at("declared_bound").get<double>();
    table.rows.push_back(
        {{controller},
         {entry.at("bound_kind").get<std::string>()},
         {round_for_table(bound), bound},
         count(entry.at("runs")),
         count(entry.value("finished", entry.at("runs"))),
         count(entry.value("respected", nlohmann::json(0))),
         count(entry.at("violations")),
         count(entry.at("unsettled")),
         count(entry.value("undecided", nlohmann::json(0))),
         worst.is_null() ? TableCell{"-"}
                         : TableCell{round_for_table(worst.get<double>()), worst.get<double>()},
         {entry.at("worst_run").is_null() ? std::string("-")
                                          : entry.at("worst_run").get<std::string>()}});
  }
  table.legend =
      "Settling time in the first band against each controller's declared bound: respected = "
      "settled within it, violations = settled later or not at all (unsettled = still outside "
      "the band at the end of a horizon at least as long as the bound), undecided = not settled "
      "when a horizon shorter than the bound ended (neither respected nor violated); worst ratio "
      "= largest measured / declared.";
  return table;
}

}  // namespace ctrlbench
