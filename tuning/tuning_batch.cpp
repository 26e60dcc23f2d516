#include "tuning/tuning_batch.hpp"

#include "core/batch/batch_folder.hpp"
#include "core/batch/shard_files.hpp"

#include <algorithm>
#include <optional>
#include <ostream>
#include <set>

#include <fmt/format.h>

#include "core/files/text_file.hpp"
#include "falsification/budget_certificate.hpp"
#include "reports/budget_front.hpp"
#include "reports/table_formats.hpp"
#include "reports/tuning_table.hpp"
#include "reports/web/tuning_page.hpp"
#include "tuning/certified_tuning.hpp"
#include "tuning/tuned_document.hpp"
#include "tuning/tuned_parameters.hpp"

namespace ctrlbench {

namespace {

using Json = nlohmann::json;

/// Keeps the sections in `ids` (all when empty), in the suite's order; the id of a budget front
/// keeps all its points.
void keep_sections(std::vector<TuningDefinition>& sections, const std::vector<std::string>& ids,
                   const std::string& option) {
  if (ids.empty()) return;
  const auto named = [&](const TuningDefinition& section, const std::string& id) {
    return section.id == id || (section.front && section.front->id == id);
  };
  std::vector<std::string> known;
  for (const auto& section : sections) {
    if (section.front && std::find(known.begin(), known.end(), section.front->id) == known.end()) {
      known.push_back(section.front->id);
    }
    known.push_back(section.id);
  }
  for (const auto& id : ids) {
    if (std::find(known.begin(), known.end(), id) == known.end()) {
      throw InputError("", option,
                       fmt::format("'{}' is not a tuning section or front of this suite; "
                                   "allowed: {}",
                                   id, fmt::join(known, ", ")));
    }
  }
  std::erase_if(sections, [&](const TuningDefinition& section) {
    return std::none_of(ids.begin(), ids.end(),
                        [&](const std::string& id) { return named(section, id); });
  });
}

/// Drops the controllers not in `types` (none when `types` is empty), and the sections left
/// without one. Each job is tuned on its own, from its own seed, so a subset gives the same
/// entries as the whole.
void keep_controllers(std::vector<TuningDefinition>& sections,
                      const std::vector<std::string>& types, const std::string& option) {
  if (types.empty()) return;
  std::set<std::string> known;
  for (const auto& section : sections) {
    for (const auto& tuning : section.controllers) known.insert(tuning.type);
  }
  for (const auto& type : types) {
    if (known.count(type) == 0) {
      throw InputError("", option,
                       fmt::format("'{}' is not tuned by this suite; allowed: {}", type,
                                   fmt::join(known, ", ")));
    }
  }
  for (auto& section : sections) {
    std::erase_if(section.controllers, [&](const ControllerTuning& tuning) {
      return std::find(types.begin(), types.end(), tuning.type) == types.end();
    });
  }
  std::erase_if(sections, [](const TuningDefinition& s) { return s.controllers.empty(); });
}

/// The sections of `suite` as `choice` keeps them, and their jobs.
void read_sections(const Suite& suite, const TuningChoice& choice, TuningPlan& plan) {
  if (suite.tuning.is_null()) {
    throw InputError("", "tuning",
                     "the suite has no \"tuning\" section; allowed: the section docs/tuning.md "
                     "describes");
  }
  plan.sections = read_tuning_sections(suite.tuning, suite);
  // A certificate's box at its extremes, checked before anything runs.
  for (const auto& section : plan.sections) {
    if (section.certify) check_certificate_box(section, suite);
  }
  if (choice.replicates > 0) {
    for (auto& section : plan.sections) section.optimizer.replicates = choice.replicates;
  }
  keep_sections(plan.sections, choice.sections, choice.sections_option);
  keep_controllers(plan.sections, choice.controllers, choice.controllers_option);
  plan.jobs = tuning_jobs(plan.sections);
}

/// Each section's cases and declaration, once the suite sits where the plan keeps it (the run
/// specs are pointed to).
void complete_plan(TuningPlan& plan) {
  for (const auto& section : plan.sections) {
    plan.training.push_back(runs_per_controller(section, plan.suite, section.training_sweep));
    plan.test.push_back(runs_per_controller(section, plan.suite, section.test_sweep));
    plan.declarations.push_back(
        section_declaration_json(section, plan.suite, training_hash(plan.training.back())));
  }
  plan.units = tuning_units(plan.jobs);
}

}  // namespace

TuningJobKey TuningPlan::key(const TuningJob& job) const {
  return {sections[job.section].id, sections[job.section].controllers[job.controller].type};
}

std::string TuningPlan::job_name(const TuningJob& job) const {
  const auto [section, type] = key(job);
  return sections.size() > 1 ? fmt::format("{}/{}", section, type) : type;
}

TuningPlan load_tuning_plan(const std::string& file, const SuiteOptions& options,
                            const TuningChoice& choice) {
  TuningPlan plan;
  plan.suite =
      load_suite(file, options, [&](const Suite& read) { read_sections(read, choice, plan); });
  complete_plan(plan);
  return plan;
}

TuningPlan tuning_plan_of(Suite suite, const TuningChoice& choice) {
  TuningPlan plan;
  plan.suite = std::move(suite);
  read_sections(plan.suite, choice, plan);
  complete_plan(plan);
  return plan;
}

std::string unit_payload(const std::vector<FinishedTuningJob>& jobs) {
  Json payload = Json::array();
  for (const auto& job : jobs) {
    payload.push_back({{"entry", job.entry},
                       {"history", job.history},
                       {"seconds", job.seconds},
                       {"error", job.error}});
  }
  return payload.dump();
}

std::vector<FinishedTuningJob> unit_of_payload(const std::string& payload) {
  std::vector<FinishedTuningJob> jobs;
  for (const Json& item : Json::parse(payload)) {
    FinishedTuningJob job;
    job.entry = item.at("entry");
    job.history = item.at("history").get<std::vector<Json>>();
    job.seconds = item.at("seconds");
    job.error = item.at("error").get<std::string>();
    jobs.push_back(std::move(job));
  }
  return jobs;
}

std::vector<FinishedTuningJob> tune_unit(const TuningPlan& plan, std::size_t unit,
                                         const TuningUnitOptions& options) {
  std::vector<FinishedTuningJob> finished;
  std::map<std::size_t, Json> done;  // the entries of this unit so far, for the warm starts
  for (const std::size_t j : plan.units.at(unit)) {
    const TuningJob& job = plan.jobs[j];
    const TuningDefinition& section = plan.sections[job.section];
    const ControllerTuning& tuning = section.controllers[job.controller];
    FinishedTuningJob result;
    try {
      TunerOptions tuner_options;
      tuner_options.jobs = options.jobs;
      if (job.warm_from) {
        tuner_options.start = free_values_of(tuning, done.at(*job.warm_from).at("params"));
      }
      tuner_options.stop_requested = options.stop_requested;
      if (options.recorded != nullptr) {
        if (const auto it = options.recorded->find(plan.key(job)); it != options.recorded->end()) {
          tuner_options.replay = it->second;
        }
      }
      tuner_options.on_evaluation = [&](const CandidateEvaluation& evaluation) {
        const Json line =
            options.history_header == nullptr
                ? Json()
                : history_record(*options.history_header, section.id, tuning.type, evaluation);
        if (options.collect_history) result.history.push_back(line);
        if (options.on_evaluation) options.on_evaluation(job, evaluation, line);
      };
      const auto& training = plan.training[job.section][job.controller];
      const auto& test = plan.test[job.section][job.controller];
      const TuningJobResult outcome =
          section.certify ? run_certified_tuning_job(section, job.controller, plan.suite, training,
                                                     test, tuner_options)
                          : run_tuning_job(section, job.controller, training, test, tuner_options);
      if (options.on_job) options.on_job(job, outcome);
      done.emplace(j, outcome.entry);
      result.entry = outcome.entry;
      result.seconds = {{"training_seconds", outcome.training_seconds},
                        {"test_seconds", outcome.test_seconds}};
    } catch (const std::exception& error) {
      result.error = fmt::format("{}: {}", plan.job_name(job), error.what());
    }
    const bool failed = !result.error.empty();
    finished.push_back(std::move(result));
    if (failed) break;
  }
  return finished;
}

bool TuningResults::add(const TuningPlan& plan, std::size_t unit,
                        const std::vector<FinishedTuningJob>& finished) {
  for (std::size_t i = 0; i < finished.size(); ++i) {
    if (!finished[i].error.empty()) {
      errors.push_back(finished[i].error);
      return false;
    }
    const std::size_t job = plan.units.at(unit).at(i);
    entries.emplace(job, finished[i].entry);
    seconds.emplace(job, finished[i].seconds);
  }
  return true;
}

Json tuned_document_of(const TuningPlan& plan, const std::map<std::size_t, Json>& entries) {
  std::vector<Json> controllers(plan.sections.size(), Json::array());
  for (const auto& [j, entry] : entries) controllers[plan.jobs[j].section].push_back(entry);
  return tuned_document(plan.suite, plan.declarations, controllers);
}

Json whole_tuned_document(const TuningPlan& plan, const std::map<std::size_t, Json>& entries) {
  Json tuned = tuned_document_of(plan, entries);
  add_replicate_rankings(tuned);
  return tuned;
}

Json tuning_timing(const TuningPlan& plan, const std::map<std::size_t, Json>& seconds) {
  Json timing = Json::array();
  for (const auto& [j, wall] : seconds) {
    const auto [section, type] = plan.key(plan.jobs[j]);
    Json line = {{"section", section}, {"type", type}};
    line.update(wall);
    timing.push_back(std::move(line));
  }
  return timing;
}

TunedFile write_tuning_outputs(const std::filesystem::path& dir, const Json& document,
                               const Json& timing) {
  const TunedFile tuned = tuned_file_of(document);
  write_file_atomically(dir / "tuned.json",
                        [&](std::ostream& file) { file << document.dump(1) << '\n'; });
  write_file_atomically(dir / "tuning-timing.json",
                        [&](std::ostream& file) { file << timing.dump(1) << '\n'; });
  write_file_atomically(dir / "comparison.md", [&](std::ostream& file) {
    file << render_tuning_tables(tuned, TableFormat::kMarkdown);
  });
  write_file_atomically(dir / "index.html",
                        [&](std::ostream& file) { file << render_tuning_page(tuned); });
  for (const auto& front : budget_front_ids(tuned)) {
    write_file_atomically(dir / ("front-" + front + ".svg"),
                          [&](std::ostream& file) { file << budget_front_svg(tuned, front); });
  }
  return tuned;
}

void merge_tuning_shards(const TuningPlan& plan, const std::filesystem::path& dir, bool force,
                         const std::function<void(const MergedTuning&)>& write) {
  // The unsharded files this writes; the shards' own files are its inputs.
  BatchFolderLayout layout;
  layout.directory = dir;
  layout.journal = dir / "history.jsonl";
  layout.outputs = {dir / "tuned.json"};
  layout.batch = "tuning";
  const BatchFolder folder(layout, force ? EarlierOutputs::kReplace : EarlierOutputs::kRefuse);
  const std::string command = "ctrlbench tune SUITE --shard K/N";
  const ShardFiles shards = find_shard_files(dir, "tuned", ".json", command);
  const std::size_t count = shards.count;
  std::map<std::size_t, Json> entries;
  std::vector<Json> timings;  // every shard's, each {"section", "type", "training_seconds", ...}
  std::vector<std::filesystem::path> histories;
  std::vector<Json> headers;
  for (const auto& [k, file] : shards.files) {
    const BatchShard shard{k, count};
    const Json document = read_tuned_document(file);
    // An edited entry would flow into tuned.json: the shard's checksum is checked first.
    require_shard_document_checksum(document, file, command);
    const Json expected = tuned_document_of(plan, {});
    const auto sections_of = [](Json json) {
      for (auto& section : json.at("sections")) section.erase("controllers");
      return json.at("sections");
    };
    if (!document.is_object() || document.value("shard", Json()) != Json::array({k, count}) ||
        document.value("suite", Json()) != expected.at("suite") || !document.contains("sections") ||
        !document.at("sections").is_array() || sections_of(document) != sections_of(expected)) {
      throw InputError(file.string(), "",
                       "it is not a shard of this tuning (another suite, section, selection or "
                       "shard); allowed: the tuned-K-of-N.json of `ctrlbench tune` on this suite");
    }
    for (std::size_t j = 0; j < plan.jobs.size(); ++j) {
      if (!shard.takes(plan.jobs[j].unit)) continue;
      const TuningJobKey key = plan.key(plan.jobs[j]);
      const std::string& type = key.second;
      const Json& listed = document.at("sections")[plan.jobs[j].section].at("controllers");
      const auto it = std::find_if(listed.begin(), listed.end(), [&](const Json& entry) {
        return entry.value("type", std::string()) == type;
      });
      if (it == listed.end()) {
        throw InputError(file.string(), "",
                         fmt::format("no entry of '{}' in section '{}'; allowed: a finished "
                                     "shard (run it again with --resume)",
                                     type, key.first));
      }
      entries.emplace(j, *it);
    }
    const auto timing_file = dir / shard_file_name("tuning-timing", ".json", shard);
    if (std::filesystem::exists(timing_file)) {
      const std::string text = read_text_file(timing_file, FileKind::kReport);
      if (Json::accept(text)) {
        for (const auto& t : Json::parse(text)) timings.push_back(t);
      }
    }
    histories.push_back(dir / shard_file_name("history", ".jsonl", shard));
    headers.push_back(history_header(plan.suite, plan.declarations, shard));
  }
  // The history in the order an unsharded tuning runs the jobs: unit by unit (a controller's
  // warm-started front from its tightest bound); the wall times in job order.
  std::vector<TuningJobKey> keys, run_order;
  for (const auto& job : plan.jobs) keys.push_back(plan.key(job));
  for (const auto& unit : plan.units) {
    for (const std::size_t j : unit) run_order.push_back(keys[j]);
  }
  const std::vector<std::string> history = merged_history(
      histories, headers, history_header(plan.suite, plan.declarations, std::nullopt), run_order);
  write_file_atomically(dir / "history.jsonl", [&](std::ostream& file) {
    for (const auto& line : history) file << line << '\n';
  });
  MergedTuning merged;
  merged.timing = Json::array();
  for (const auto& key : keys) {
    for (const auto& t : timings) {
      if (t.value("section", std::string()) == key.first &&
          t.value("type", std::string()) == key.second) {
        merged.timing.push_back(t);
      }
    }
  }
  merged.tuned = whole_tuned_document(plan, entries);
  write(merged);
}

}  // namespace ctrlbench
