#include "falsification/falsify_batch.hpp"

#include <algorithm>
#include <optional>
#include <ostream>
#include <stdexcept>

#include <fmt/format.h>

#include "core/batch/batch_folder.hpp"
#include "core/batch/shard_files.hpp"
#include "core/error.hpp"
#include "core/execute/run_executor.hpp"
#include "core/files/text_file.hpp"
#include "core/json/json_reader.hpp"
#include "core/run/file_output.hpp"
#include "falsification/falsify_history.hpp"
#include "reports/falsify_table.hpp"
#include "reports/web/falsify_page.hpp"

namespace ctrlbench {

namespace {

using Json = nlohmann::json;

constexpr const char* kFalsifyShardCommand = "ctrlbench falsify SUITE --shard K/N";

/// The worst case of each job run again to its horizon with its time series, for the page.
std::vector<std::optional<WorstCaseSeries>> worst_case_series(
    const FalsifyPlan& plan, const std::vector<FalsifyJobResult>& results) {
  std::vector<std::optional<WorstCaseSeries>> out(plan.jobs.size());
  for (std::size_t k = 0; k < plan.jobs.size(); ++k) {
    const SearchOutcome* worst = results.at(k).worst();
    if (worst == nullptr) continue;
    const FalsifyTarget target = plan.target(plan.jobs[k]);
    const RunSpec spec =
        plan.read_run(target.box.run_at(target.nominal, worst->cases[*worst->worst].values));
    const RunResult run = execute_run(spec);
    if (run.log) out[k] = worst_case_series_of(*run.log, run.status);
  }
  return out;
}

/// Throws std::invalid_argument unless `result` could be a result of the job of `target`: every
/// case a point of its box with the values the box gives it, every index within its cases. A
/// shard read back is checked so, before anything indexes into it.
void check_job_result(const FalsifyJobResult& result, const FalsifyTarget& target) {
  for (const auto* outcomes : {&result.searches, &result.sampled}) {
    for (const SearchOutcome& outcome : *outcomes) {
      for (const FalsifyCase& c : outcome.cases) {
        if (c.unit.size() != target.box.dimension() ||
            std::any_of(c.unit.begin(), c.unit.end(),
                        [](double u) { return !(u >= 0 && u <= 1); }) ||
            c.values != target.box.values_at(c.unit)) {
          throw std::invalid_argument("a case that is not a point of the job's box");
        }
      }
      if ((outcome.worst && *outcome.worst >= outcome.cases.size()) ||
          outcome.convergence.size() != outcome.cases.size() ||
          (outcome.first_violation &&
           (*outcome.first_violation < 1 ||
            *outcome.first_violation > static_cast<long long>(outcome.cases.size()))) ||
          (!outcome.cases.empty() && !outcome.worst)) {
        throw std::invalid_argument("an outcome whose indices are not of its cases");
      }
    }
  }
}

}  // namespace

FinishedFalsifyJob falsify_unit(const FalsifyPlan& plan, std::size_t job,
                                const FalsifyUnitOptions& options) {
  FinishedFalsifyJob finished;
  const FalsifyJob& j = plan.jobs.at(job);
  try {
    FalsifyJobLog log;
    log.recorded = options.recorded;
    log.stop_requested = options.stop_requested;
    if (options.history_header != nullptr) {
      log.on_case = [&](const FalsifySearchKey& key, const FalsifyCase& c) {
        const Json line = falsify_history_record(*options.history_header, key, c);
        if (options.collect_history) finished.history.push_back(line);
        if (options.on_case) options.on_case(j, c, line);
      };
    }
    finished.result = run_falsify_job(plan, job, log);
  } catch (const std::exception& error) {
    finished.error = fmt::format("{}: {}", plan.job_name(j), error.what());
  }
  return finished;
}

Json falsify_job_result_json(const FalsifyJobResult& result) {
  Json searches = Json::array();
  for (const auto& outcome : result.searches) searches.push_back(outcome.to_json());
  Json sampled = Json::array();
  for (const auto& outcome : result.sampled) sampled.push_back(outcome.to_json());
  return {{"searches", std::move(searches)}, {"sampled", std::move(sampled)}};
}

FalsifyJobResult falsify_job_result_of_json(const Json& json) {
  FalsifyJobResult result;
  for (const auto& o : json.at("searches")) result.searches.push_back(SearchOutcome::from_json(o));
  for (const auto& o : json.at("sampled")) result.sampled.push_back(SearchOutcome::from_json(o));
  return result;
}

std::string falsify_unit_payload(const FinishedFalsifyJob& finished) {
  return Json{
      {"result", finished.error.empty() ? falsify_job_result_json(finished.result) : Json()},
      {"history", finished.history},
      {"error", finished.error}}
      .dump();
}

FinishedFalsifyJob falsify_unit_of_payload(const std::string& payload) {
  const Json json = Json::parse(payload);
  FinishedFalsifyJob finished;
  finished.error = json.at("error").get<std::string>();
  finished.history = json.at("history").get<std::vector<Json>>();
  if (finished.error.empty()) finished.result = falsify_job_result_of_json(json.at("result"));
  return finished;
}

Json falsify_shard_document(const FalsifyPlan& plan, const BatchShard& shard,
                            const std::map<std::size_t, FalsifyJobResult>& results) {
  Json jobs = Json::array();
  for (const auto& [k, result] : results) {
    jobs.push_back({{"job", k},
                    {"id", plan.counterexample_id(plan.jobs[k])},
                    {"result", falsify_job_result_json(result)}});
  }
  Json document = {{"schema", "ctrlbench.falsified-shard"},
                   {"schema_version", 1},
                   {"shard", {shard.index, shard.count}},
                   {"falsification", falsify_history_header(plan, shard)},
                   {"jobs", std::move(jobs)}};
  document["sha256"] = shard_document_checksum(document);
  return document;
}

FalsifyOutputs merge_falsify_shards(const FalsifyPlan& plan, const std::filesystem::path& dir,
                                    bool force, std::vector<FalsifyJobResult>& out) {
  BatchFolderLayout layout;
  layout.directory = dir;
  layout.journal = dir / "history.jsonl";
  layout.outputs = {dir / "falsified.json"};
  layout.batch = "falsification";
  const BatchFolder folder(layout, force ? EarlierOutputs::kReplace : EarlierOutputs::kRefuse);
  const ShardFiles shards = find_shard_files(dir, "falsified", ".json", kFalsifyShardCommand);
  std::vector<std::optional<FalsifyJobResult>> results(plan.jobs.size());
  std::vector<std::filesystem::path> histories;
  std::vector<Json> headers;
  for (const auto& [k, file] : shards.files) {
    const BatchShard shard{k, shards.count};
    const std::string text = read_text_file(file, FileKind::kReport);
    const Json document = parse_json_text(text, file.string());
    require_shard_document_checksum(document, file, kFalsifyShardCommand);
    const Json header = falsify_history_header(plan, shard);
    if (!document.is_object() || document.value("falsification", Json()) != header ||
        !document.contains("jobs") || !document.at("jobs").is_array()) {
      throw InputError(file.string(), "falsification",
                       "it is not a shard of this falsification (another suite, selection, tuned "
                       "gains or shard); allowed: the falsified-K-of-N.json of `ctrlbench "
                       "falsify` on this suite");
    }
    try {
      for (const Json& entry : document.at("jobs")) {
        const auto job = entry.at("job").get<std::size_t>();
        if (job >= plan.jobs.size() || !shard.takes(job)) {
          throw InputError(
              file.string(), "jobs",
              fmt::format("job {} is not one of shard {}/{}'s", job, shard.index, shard.count));
        }
        FalsifyJobResult result = falsify_job_result_of_json(entry.at("result"));
        check_job_result(result, plan.target(plan.jobs[job]));
        results[job] = std::move(result);
      }
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& error) {
      throw InputError(file.string(), "jobs",
                       fmt::format("not a falsify shard's job ({}); allowed: the file as "
                                   "`{}` wrote it",
                                   error.what(), kFalsifyShardCommand));
    }
    histories.push_back(dir / shard_file_name("history", ".jsonl", shard));
    headers.push_back(header);
  }
  out.clear();
  for (std::size_t k = 0; k < results.size(); ++k) {
    if (!results[k]) {
      throw InputError(dir.string(), "",
                       fmt::format("no shard holds job '{}'; allowed: the shards of one "
                                   "`{}` split, each finished",
                                   plan.counterexample_id(plan.jobs[k]), kFalsifyShardCommand));
    }
    out.push_back(std::move(*results[k]));
  }
  const std::vector<std::string> history =
      merged_falsify_history(plan, histories, headers, falsify_history_header(plan, std::nullopt));
  write_file_atomically(dir / "history.jsonl", [&](std::ostream& file) {
    for (const auto& line : history) file << line << '\n';
  });
  return write_falsify_outputs(plan, out, dir);
}

FalsifyOutputs write_falsify_outputs(const FalsifyPlan& plan,
                                     const std::vector<FalsifyJobResult>& results,
                                     const std::filesystem::path& dir) {
  FalsifyOutputs outputs;
  outputs.falsified = falsified_document(plan, results);
  const Json counterexamples = counterexample_suite(plan, results, dir);
  write_file_atomically(dir / "falsified.json",
                        [&](std::ostream& file) { file << outputs.falsified.dump(1) << '\n'; });
  if (!counterexamples.is_null()) {
    write_file_atomically(dir / "counterexamples.json",
                          [&](std::ostream& file) { file << counterexamples.dump(1) << '\n'; });
    outputs.counterexamples = true;
  } else {
    std::error_code ignored;
    std::filesystem::remove(dir / "counterexamples.json", ignored);
  }
  write_file_atomically(dir / "falsified.md", [&](std::ostream& file) {
    file << falsify_tables_markdown(outputs.falsified);
  });
  const std::string page = render_falsify_page(outputs.falsified, worst_case_series(plan, results));
  write_file_atomically(dir / "index.html", [&](std::ostream& file) { file << page; });
  return outputs;
}

}  // namespace ctrlbench
