#include "core/run/run_selection.hpp"

#include <algorithm>
#include <charconv>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/support/nearest_name.hpp"
#include "core/support/printable_text.hpp"

namespace ctrlbench {

namespace {
using Json = nlohmann::json;
}  // namespace

Shard parse_shard(const std::string& text) {
  const auto fail = [&] {
    return InputError(
        "", "--shard",
        fmt::format("'{}' is not a shard; write K/N with 1 <= K <= N, as in 2/8", text));
  };
  const auto slash = text.find('/');
  if (slash == std::string::npos) throw fail();
  Shard shard;
  const auto parse = [&](std::size_t from, std::size_t to, std::size_t& value) {
    const char* first = text.data() + from;
    const char* last = text.data() + to;
    const auto [end, error] = std::from_chars(first, last, value);
    if (error != std::errc() || end != last || first == last) throw fail();
  };
  parse(0, slash, shard.index);
  parse(slash + 1, text.size(), shard.count);
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count) throw fail();
  return shard;
}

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
    const Shard shard = parse_shard(shard_text);
    for (std::size_t k = shard.index - 1; k < chosen.size(); k += shard.count) {
      selection.indices.push_back(chosen[k]);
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
