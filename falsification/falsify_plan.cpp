#include "falsification/falsify_plan.hpp"

#include <algorithm>
#include <set>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/execute/run_executor.hpp"
#include "core/json/json_path.hpp"
#include "core/report/build_info.hpp"
#include "falsification/falsify_settings.hpp"

namespace ctrlbench {

namespace {

using Json = nlohmann::json;

/// The names of the controllers that declare a settling bound in seconds on the runs given.
std::string bounded_controllers(const FalsifyPlan& plan, const FalsifyDefinition& section) {
  std::vector<std::string> names;
  for (const SweepRun& point : sweep_grid_points(plan.suite, section.sweep)) {
    const RunSpec spec = plan.read_run(point.run);
    if (declared_settling_bound(spec).seconds) names.push_back(spec.controller.type);
  }
  return names.empty() ? std::string("none in this sweep")
                       : fmt::format("{}", fmt::join(names, ", "));
}

void check_declared_bound(const FalsifyPlan& plan, const FalsifyJob& job,
                          const FalsifyDefinition& section, const Requirement& requirement) {
  const RunSpec spec = plan.read_run(job.nominal);
  const SettlingBound bound = declared_settling_bound(spec);
  const std::string path = member_path(requirement.json_path, "at_most");
  if (!bound.seconds) {
    throw InputError(
        "", path,
        fmt::format("controller '{}' (run {}) declares no settling bound in seconds "
                    "to check; allowed: a number, or a controller that declares one "
                    "({})",
                    job.controller, job.nominal_id, bounded_controllers(plan, section)));
  }
  if (!(spec.settings.horizon > *bound.seconds)) {
    throw InputError(
        "", path,
        fmt::format("run {} ends at {} s, not after controller '{}''s declared "
                    "bound {} s, so no run could show a violation; allowed: a "
                    "horizon longer than the bound",
                    job.nominal_id, spec.settings.horizon, job.controller, *bound.seconds));
  }
}

/// The first run of the sweep's grid point `point_id`: the point's own run, or its sample 0.
const RunSpec* first_run_of_point(const Suite& suite, const std::string& sweep,
                                  const std::string& point_id) {
  for (const RunSpec& run : suite.runs) {
    if (!run.sweep.is_object() || run.sweep.value("id", std::string()) != sweep) continue;
    if (run.id == point_id || (run.id.rfind(point_id + ".s", 0) == 0 &&
                               run.id.find('.', point_id.size() + 1) == std::string::npos)) {
      return &run;
    }
  }
  return nullptr;
}

FalsifyPlan falsify_plan_from(Suite suite, const FalsifyChoice& choice) {
  if (suite.falsify.is_null()) {
    throw InputError("", "falsify",
                     "the suite has no \"falsify\" section; allowed: a section {sweep, "
                     "requirements, axes, search} (docs/falsification.md)");
  }
  FalsifyPlan plan;
  plan.base_directory = std::filesystem::path(suite.file).parent_path();
  apply_tuned_gains(suite, choice.gains);
  plan.suite = std::move(suite);
  std::vector<FalsifyDefinition> all = read_falsify_sections(plan.suite.falsify, plan.suite);
  for (const auto& id : choice.sections) {
    if (std::none_of(all.begin(), all.end(), [&](const auto& s) { return s.id == id; })) {
      std::vector<std::string> ids;
      for (const auto& s : all) ids.push_back(s.id);
      throw InputError(
          "", choice.sections_option,
          fmt::format("no falsify section '{}'; allowed: {}", id, fmt::join(ids, ", ")));
    }
  }
  for (auto& section : all) {
    if (!choice.sections.empty() && std::find(choice.sections.begin(), choice.sections.end(),
                                              section.id) == choice.sections.end()) {
      continue;
    }
    plan.sections.push_back(std::move(section));
  }
  std::set<std::string> seen_controllers;
  for (std::size_t s = 0; s < plan.sections.size(); ++s) {
    const FalsifyDefinition& section = plan.sections[s];
    for (const SweepRun& point : sweep_grid_points(plan.suite, section.sweep)) {
      const std::string type = point.run.at("controller").value("type", std::string());
      seen_controllers.insert(type);
      if (std::find(section.controllers.begin(), section.controllers.end(), type) ==
          section.controllers.end()) {
        continue;
      }
      if (!choice.controllers.empty() &&
          std::find(choice.controllers.begin(), choice.controllers.end(), type) ==
              choice.controllers.end()) {
        continue;
      }
      Json nominal = point.run;
      if (!plan.suite.tuned_provenance.is_null()) {
        // The tuned file set the gains of the sweep's runs: the grid point's runs carry them.
        if (const RunSpec* tuned = first_run_of_point(plan.suite, section.sweep, point.id)) {
          nominal["controller"]["params"] = tuned->controller.params;
        }
      }
      const Json resolved = plan.read_run(nominal).resolved_json();
      for (std::size_t r = 0; r < section.requirements.size(); ++r) {
        plan.jobs.push_back({s, r, point.id, type, nominal, resolved});
      }
    }
  }
  for (const auto& type : choice.controllers) {
    if (seen_controllers.count(type) == 0) {
      throw InputError("", choice.controllers_option,
                       fmt::format("no falsify section searches controller '{}'; allowed: {}", type,
                                   fmt::join(seen_controllers, ", ")));
    }
  }
  // What needs a run built, checked before anything runs: each box's extremes once per nominal
  // run, and each declared bound.
  std::set<std::pair<std::size_t, std::string>> boxes_checked;
  for (const FalsifyJob& job : plan.jobs) {
    const FalsifyDefinition& section = plan.sections[job.section];
    if (boxes_checked.insert({job.section, job.nominal_id}).second) {
      SearchBox(section.axes, job.resolved)
          .check_extremes(job.nominal, job.nominal_id,
                          [&](const Json& run) { plan.read_run(run); });
    }
    const Requirement& requirement = section.requirements[job.requirement];
    if (requirement.declared_bound) check_declared_bound(plan, job, section, requirement);
  }
  return plan;
}

/// A case as falsified.json records it: what it set, its margin and value, how it ended.
Json falsify_case_json(const FalsifyTarget& target, const FalsifyCase& c,
                       const RequirementCheck& check) {
  return {{"inputs", target.box.inputs(c.values)},
          {"margin", check.margin},
          {"value", check.value ? Json(*check.value) : Json()},
          {"bound", check.bound},
          {"outcome", check.outcome},
          {"stage", c.stage}};
}

Json falsify_outcome_json(const SearchOutcome& outcome, bool with_convergence) {
  Json out = {
      {"seed", outcome.seed},
      {"evaluations", outcome.cases.size()},
      {"violated", outcome.violated()},
      {"first_violation", outcome.first_violation ? Json(*outcome.first_violation) : Json()},
      {"worst_margin", outcome.worst ? Json(outcome.worst_check().margin) : Json()},
      {"stopped", outcome.stopped}};
  if (with_convergence) out["convergence"] = outcome.convergence;
  return out;
}

/// The replicate whose worst case is the lowest, and that case.
const SearchOutcome* worst_replicate(const std::vector<SearchOutcome>& outcomes) {
  const SearchOutcome* worst = nullptr;
  for (const auto& outcome : outcomes) {
    if (!outcome.worst) continue;
    if (worst == nullptr || outcome.worst_check().margin < worst->worst_check().margin) {
      worst = &outcome;
    }
  }
  return worst;
}

std::string replicate_success(const std::vector<SearchOutcome>& outcomes) {
  const auto found = std::count_if(outcomes.begin(), outcomes.end(),
                                   [](const SearchOutcome& o) { return o.violated(); });
  return fmt::format("{}/{}", found, outcomes.size());
}

/// A relative path of the suite's folder, as seen from `out_dir`.
std::string rebased_path(const std::string& path, const std::filesystem::path& from,
                         const std::filesystem::path& out_dir) {
  const std::filesystem::path given(path);
  if (given.is_absolute()) return path;
  const auto target = std::filesystem::absolute(from / given).lexically_normal();
  return target.lexically_relative(std::filesystem::absolute(out_dir).lexically_normal())
      .generic_string();
}

}  // namespace

std::vector<SweepRun> sweep_grid_points(const Suite& suite, const std::string& sweep_id) {
  const auto found = std::find_if(suite.sweeps.begin(), suite.sweeps.end(),
                                  [&](const SweepDefinition& s) { return s.id == sweep_id; });
  SweepDefinition grid = *found;
  grid.random.clear();
  grid.sample_count = 0;
  std::vector<SweepRun> points;
  expand_sweep(grid, suite.defaults, nullptr, [&](SweepRun&& run) { points.push_back(run); });
  return points;
}

const SearchOutcome* FalsifyJobResult::worst() const {
  const SearchOutcome* searched = worst_replicate(searches);
  const SearchOutcome* drawn = worst_replicate(sampled);
  if (searched == nullptr) return drawn;
  if (drawn == nullptr) return searched;
  return drawn->worst_check().margin < searched->worst_check().margin ? drawn : searched;
}

bool FalsifyJobResult::violated() const {
  const auto any = [](const std::vector<SearchOutcome>& outcomes) {
    return std::any_of(outcomes.begin(), outcomes.end(),
                       [](const SearchOutcome& o) { return o.violated(); });
  };
  return any(searches) || any(sampled);
}

std::string FalsifyPlan::job_name(const FalsifyJob& job) const {
  return fmt::format("{}/{}: {}", sections[job.section].id, job.nominal_id,
                     sections[job.section].requirements[job.requirement].text());
}

std::string FalsifyPlan::counterexample_id(const FalsifyJob& job) const {
  return fmt::format("{}.{}.r{}", sections[job.section].id, job.nominal_id, job.requirement + 1);
}

RunSpec FalsifyPlan::read_run(const Json& run) const {
  return parse_run(run, suite.file, base_directory, suite.limits);
}

FalsifyTarget FalsifyPlan::target(const FalsifyJob& job) const {
  const FalsifyDefinition& section = sections[job.section];
  FalsifyTarget target{&section.requirements[job.requirement],
                       &section.search,
                       section.early_stopping,
                       job.nominal,
                       SearchBox(section.axes, job.resolved),
                       [this](const Json& run) { return read_run(run); }};
  return target;
}

FalsifyPlan load_falsify_plan(const std::string& file, const SuiteOptions& options,
                              const FalsifyChoice& choice) {
  FalsifyPlan plan;
  // Checked inside load_suite's check, so that its errors name the file and line.
  load_suite(file, options, [&](const Suite& suite) { plan = falsify_plan_from(suite, choice); });
  return plan;
}

FalsifyJobResult search_with_baseline(const FalsifyTarget& target, const std::string& id,
                                      const FalsifyJobLog& log) {
  const SearchSettings& search = *target.search;
  const auto case_log = [&](long long replicate, const char* kind) {
    CaseLog out;
    const FalsifySearchKey key{id, replicate, kind};
    if (log.recorded != nullptr) {
      if (const auto it = log.recorded->find(key); it != log.recorded->end()) {
        out.recorded = it->second;
      }
    }
    if (log.on_case) {
      out.on_case = [&log, key](const FalsifyCase& c) { log.on_case(key, c); };
    }
    out.stop_requested = log.stop_requested;
    return out;
  };
  FalsifyJobResult result;
  const long long budget = search.global_evaluations + search.local_evaluations;
  for (long long r = 0; r < search.replicates; ++r) {
    const std::uint64_t seed = search.seed + static_cast<std::uint64_t>(r);
    result.searches.push_back(search_counterexample(target, seed, case_log(r, "search")));
    if (search.random_baseline) {
      result.sampled.push_back(sample_counterexample(target, seed, budget, case_log(r, "random")));
    }
  }
  return result;
}

FalsifyJobResult run_falsify_job(const FalsifyPlan& plan, std::size_t job,
                                 const FalsifyJobLog& log) {
  const FalsifyJob& j = plan.jobs.at(job);
  return search_with_baseline(plan.target(j), plan.counterexample_id(j), log);
}

Json falsify_result_json(const FalsifyTarget& target, const FalsifyJobResult& found,
                         const std::string& counterexample_id) {
  Json entry = Json::object();
  const SearchOutcome* worst = found.worst();
  entry["violated"] = found.violated();
  entry["success"] = replicate_success(found.searches);
  if (worst != nullptr) {
    Json w = falsify_case_json(target, worst->cases[*worst->worst], worst->worst_check());
    w["found_by"] = worst->cases[*worst->worst].stage == "random" ? "random" : "search";
    w["seed"] = worst->seed;
    w["evaluation"] = *worst->worst + 1;
    w["counterexample"] = worst->worst_check().violated ? Json(counterexample_id) : Json();
    entry["worst"] = std::move(w);
  }
  Json replicates = Json::array();
  for (const auto& outcome : found.searches)
    replicates.push_back(falsify_outcome_json(outcome, true));
  entry["replicates"] = std::move(replicates);
  if (!found.sampled.empty()) {
    Json random = {{"success", replicate_success(found.sampled)}};
    if (const SearchOutcome* sampled = worst_replicate(found.sampled)) {
      Json w = falsify_case_json(target, sampled->cases[*sampled->worst], sampled->worst_check());
      w["seed"] = sampled->seed;
      w["evaluation"] = *sampled->worst + 1;
      random["worst"] = std::move(w);
    }
    Json sampled_replicates = Json::array();
    for (const auto& outcome : found.sampled) {
      sampled_replicates.push_back(falsify_outcome_json(outcome, true));
    }
    random["replicates"] = std::move(sampled_replicates);
    entry["random"] = std::move(random);
  }
  return entry;
}

Json falsified_document(const FalsifyPlan& plan, const std::vector<FalsifyJobResult>& results) {
  Json sections = Json::array();
  for (std::size_t s = 0; s < plan.sections.size(); ++s) {
    const FalsifyDefinition& section = plan.sections[s];
    const Json declared = falsify_settings::search().to_json(section.search);
    Json jobs = Json::array();
    Json box;
    for (std::size_t k = 0; k < plan.jobs.size(); ++k) {
      const FalsifyJob& job = plan.jobs[k];
      if (job.section != s) continue;
      const FalsifyTarget target = plan.target(job);
      if (box.is_null()) box = target.box.to_json();
      Json entry = {{"run", job.nominal_id},
                    {"controller", job.controller},
                    {"params", job.resolved.at("controller").value("params", Json::object())},
                    {"requirement", section.requirements[job.requirement].text()},
                    {"dimension", target.box.dimension()}};
      entry.update(falsify_result_json(target, results.at(k), plan.counterexample_id(job)));
      jobs.push_back(std::move(entry));
    }
    sections.push_back({{"id", section.id},
                        {"description", section.description},
                        {"sweep", section.sweep},
                        {"box", box},
                        {"box_from_sweep", section.axes_from_sweep},
                        {"search", declared},
                        {"early_stopping", section.early_stopping},
                        {"jobs", std::move(jobs)}});
  }
  return {{"schema", "ctrlbench.falsified"},
          {"schema_version", 1},
          {"ctrlbench_version", build_info::version()},
          {"suite",
           {{"name", plan.suite.name},
            {"file", std::filesystem::path(plan.suite.file).filename().string()},
            {"sha256", plan.suite.sha256},
            {"run_hash", plan.suite.run_hash}}},
          {"tuned", plan.suite.tuned_provenance},
          {"sections", std::move(sections)}};
}

Json counterexample_suite(const FalsifyPlan& plan, const std::vector<FalsifyJobResult>& results,
                          const std::filesystem::path& out_dir) {
  Json runs = Json::array();
  for (std::size_t k = 0; k < plan.jobs.size(); ++k) {
    const FalsifyJob& job = plan.jobs[k];
    const SearchOutcome* worst = results.at(k).worst();
    if (worst == nullptr || !worst->worst_check().violated) continue;
    const FalsifyTarget target = plan.target(job);
    Json run = target.box.run_at(job.nominal, worst->cases[*worst->worst].values);
    run["id"] = plan.counterexample_id(job);
    run["description"] = fmt::format("the worst case falsify found for {}: margin {}",
                                     plan.job_name(job), worst->worst_check().margin);
    for (const char* model : {"true", "nominal"}) {
      Json* params = nullptr;
      if (run.contains("plant") && run["plant"].contains(model)) params = &run["plant"][model];
      if (params != nullptr && params->is_object() && params->contains("file") &&
          params->at("file").is_string()) {
        (*params)["file"] =
            rebased_path(params->at("file").get<std::string>(), plan.base_directory, out_dir);
      }
    }
    runs.push_back(std::move(run));
  }
  if (runs.empty()) return nullptr;
  Json suite = {{"name", plan.suite.name + "-counterexamples"},
                {"description",
                 fmt::format("The cases `ctrlbench falsify` found that break a requirement of "
                             "{}; replay one with `ctrlbench run counterexamples.json --only ID`.",
                             std::filesystem::path(plan.suite.file).filename().string())}};
  if (!plan.suite.plugins.empty()) {
    Json plugins = Json::array();
    for (const auto& plugin : plan.suite.plugins) {
      const bool is_path =
          plugin.find('/') != std::string::npos || std::filesystem::path(plugin).has_extension();
      plugins.push_back(is_path ? rebased_path(plugin, plan.base_directory, out_dir) : plugin);
    }
    suite["plugins"] = std::move(plugins);
  }
  suite["runs"] = std::move(runs);
  return suite;
}

}  // namespace ctrlbench
