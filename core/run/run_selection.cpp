#include "core/run/run_selection.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/support/nearest_name.hpp"
#include "core/support/printable_text.hpp"

namespace ctrlbench {

namespace {
using Json = nlohmann::json;
}  // namespace

RunSelection select_runs(const Suite& suite, const RunChoice& choice,
                         const std::string& shard_text) {
  RunSelection selection;
  std::vector<std::size_t> chosen;
  const auto& only = choice.only;
  if (only.empty() && choice.sweeps.empty()) {
    for (std::size_t i = 0; i < suite.runs.size(); ++i) chosen.push_back(i);
  }
  for (const auto& id : only) {
    const RunSpec* run = suite.find(id);
    if (run == nullptr) {
      // A sweep has thousands of ids: name a few, and where to see them all.
      std::vector<std::string> ids = suite.ids();
      const std::size_t shown = std::min<std::size_t>(ids.size(), 12);
      const std::string more =
          ids.size() > shown
              ? fmt::format(", ... ({} in all; --dry-run lists the first)", ids.size())
              : "";
      ids.resize(shown);
      throw InputError(suite.file, "",
                       fmt::format("{}: no run with id '{}'{}; ids: {}{}", choice.only_option, id,
                                   did_you_mean(id, suite.ids()), join_names(ids), more));
    }
    chosen.push_back(static_cast<std::size_t>(run - suite.runs.data()));
  }
  if (!choice.sweeps.empty()) {
    std::vector<std::string> sweep_ids;  // the suite's, in the order of their runs
    for (const auto& run : suite.runs) {
      const std::string id = run.sweep.is_object() ? run.sweep.value("id", std::string()) : "";
      if (!id.empty() && std::find(sweep_ids.begin(), sweep_ids.end(), id) == sweep_ids.end()) {
        sweep_ids.push_back(id);
      }
    }
    for (const auto& id : choice.sweeps) {
      if (std::find(sweep_ids.begin(), sweep_ids.end(), id) == sweep_ids.end()) {
        throw InputError(
            suite.file, "",
            fmt::format("{}: no sweep with id '{}'{}; allowed: {}", choice.sweep_option,
                        printable_excerpt(id), did_you_mean(id, sweep_ids),
                        sweep_ids.empty() ? std::string("none (the suite has no sweeps)")
                                          : join_names(sweep_ids)));
      }
    }
    for (std::size_t i = 0; i < suite.runs.size(); ++i) {
      const Json& sweep = suite.runs[i].sweep;
      if (!sweep.is_object()) continue;
      const std::string id = sweep.value("id", std::string());
      if (std::find(choice.sweeps.begin(), choice.sweeps.end(), id) != choice.sweeps.end()) {
        chosen.push_back(i);
      }
    }
  }
  std::sort(chosen.begin(), chosen.end());
  chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
  Json shard_json;
  if (!shard_text.empty()) {
    const BatchShard shard = parse_batch_shard(shard_text);
    for (std::size_t k = 0; k < chosen.size(); ++k) {
      if (shard.takes(k)) selection.indices.push_back(chosen[k]);
    }
    shard_json = {shard.index, shard.count};
  } else {
    selection.indices = chosen;
  }
  std::vector<std::string> sorted_only;
  sorted_only.reserve(chosen.size());
  for (const std::size_t i : chosen) sorted_only.push_back(suite.runs[i].id);
  // Every chosen run by id (what merge and --resume compare), and the sweeps that chose them.
  selection.description = {
      {"only", only.empty() && choice.sweeps.empty() ? Json() : Json(sorted_only)},
      {"shard", shard_json},
      {"total", chosen.size()}};
  if (!choice.sweeps.empty()) {
    std::vector<std::string> sweeps = choice.sweeps;
    std::sort(sweeps.begin(), sweeps.end());
    sweeps.erase(std::unique(sweeps.begin(), sweeps.end()), sweeps.end());
    selection.description["sweeps"] = sweeps;
  }
  return selection;
}

}  // namespace ctrlbench
