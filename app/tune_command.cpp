// ctrlbench tune SUITE: every controller of every section of the suite's "tuning" tuned on the
// section's training sweep, then judged with its tuned and its default gains on its held-out
// test sweep. Each (section, controller) is a job (tuning/tuning_job.hpp); the jobs run one
// after another, or a slice of them per process (--shard K/N, joined by --merge), or over MPI
// ranks (--mpi). DIR/history.jsonl gets every evaluation as it ends; DIR/tuned.json the
// result, the same bytes for the same suite and seeds at any --jobs, in shards or over MPI
// (wall times go to DIR/tuning-timing.json).
#include <algorithm>
#include <map>
#include <optional>
#include <ostream>
#include <regex>
#include <set>
#include <thread>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "app/app.hpp"
#include "app/commands.hpp"
#include "app/stop_signals.hpp"
#include "core/run/file_output.hpp"
#include "core/run/run_api.hpp"
#include "reports/budget_front.hpp"
#include "reports/table_formats.hpp"
#include "reports/tuning_table.hpp"
#include "reports/web/tuning_page.hpp"
#include "tuning/tuning_api.hpp"

namespace ctrlbench::cli {
namespace {

using Json = nlohmann::json;
using JobKey = std::pair<std::string, std::string>;  // (section id, controller type)

/// Keeps the sections in `ids` (all when empty), in the suite's order; the id of a budget front
/// keeps all its points.
void keep_sections(std::vector<TuningDefinition>& sections, const std::vector<std::string>& ids) {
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
      throw InputError("", "--sections",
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
                      const std::vector<std::string>& types) {
  if (types.empty()) return;
  std::set<std::string> known;
  for (const auto& section : sections) {
    for (const auto& tuning : section.controllers) known.insert(tuning.type);
  }
  for (const auto& type : types) {
    if (known.count(type) == 0) {
      throw InputError("", "--controllers",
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

/// The file names of a whole tuning ("tuned.json") or of shard K of N ("tuned-K-of-N.json").
std::string shard_file_name(const std::string& stem, const std::string& extension,
                            const std::optional<TuningShard>& shard) {
  return shard ? fmt::format("{}-{}-of-{}{}", stem, shard->index, shard->count, extension)
               : stem + extension;
}

/// What a finished job sends back: its entry, its history lines and its wall time, or the
/// error that ended it.
struct FinishedJob {
  Json entry;
  std::vector<Json> history;
  Json seconds;  // {"training_seconds", "test_seconds"}
  std::string error;
};

Json finished_job_json(const FinishedJob& job) {
  return {{"entry", job.entry},
          {"history", job.history},
          {"seconds", job.seconds},
          {"error", job.error}};
}

FinishedJob finished_job_of(const Json& json) {
  FinishedJob job;
  job.entry = json.at("entry");
  job.history = json.at("history").get<std::vector<Json>>();
  job.seconds = json.at("seconds");
  job.error = json.at("error").get<std::string>();
  return job;
}

/// Everything a tuning needs, read once: the suite, its sections and cases, and the files.
struct TuningPlan {
  Suite suite;
  std::vector<TuningDefinition> sections;
  std::vector<std::vector<std::vector<const RunSpec*>>> training;  // [section][controller]
  std::vector<std::vector<std::vector<const RunSpec*>>> test;
  std::vector<Json> declarations;
  std::vector<TuningJob> jobs;
  std::filesystem::path dir;

  JobKey key(const TuningJob& job) const {
    return {sections[job.section].id, sections[job.section].controllers[job.controller].type};
  }
};

/// The tuned.json of `entries` (per job index; a shard has only its own), sections in order.
Json document_of(const TuningPlan& plan, const std::map<std::size_t, Json>& entries) {
  std::vector<Json> controllers(plan.sections.size(), Json::array());
  for (const auto& [j, entry] : entries) controllers[plan.jobs[j].section].push_back(entry);
  return tuned_document(plan.suite, plan.declarations, controllers);
}

/// tuned.json, its table and its web page, and the wall times, for a whole tuning.
void write_whole_result(const TuningPlan& plan, Json tuned, const Json& timing, bool quiet,
                        std::ostream& out) {
  add_replicate_rankings(tuned);
  write_file_atomically(plan.dir / "tuned.json",
                        [&](std::ostream& file) { file << tuned.dump(1) << '\n'; });
  write_file_atomically(plan.dir / "tuning-timing.json",
                        [&](std::ostream& file) { file << timing.dump(1) << '\n'; });
  write_file_atomically(plan.dir / "comparison.md", [&](std::ostream& file) {
    file << render_tuning_tables(tuned, TableFormat::kMarkdown);
  });
  write_file_atomically(plan.dir / "index.html",
                        [&](std::ostream& file) { file << render_tuning_page(tuned); });
  for (const auto& front : budget_front_ids(tuned)) {
    write_file_atomically(plan.dir / ("front-" + front + ".svg"),
                          [&](std::ostream& file) { file << budget_front_svg(tuned, front); });
  }
  if (quiet) return;
  const bool several = tuned.at("sections").size() > 1;
  fmt::print(out, "{:<32} {:>14} {:>14} {:>14} {:>19} {:>12}\n", "controller", "train obj.",
             "test tuned", "test default", "feasible (training)", "held on test");
  std::vector<std::string> warnings;
  for (const auto& section : tuned.at("sections")) {
    for (const auto& c : section.at("controllers")) {
      const auto number = [](const Json& v) {
        return v.is_null() ? std::string("failed") : fmt::format("{:.6g}", v.get<double>());
      };
      const std::string name = several ? fmt::format("{}/{}", section.at("id").get<std::string>(),
                                                     c.at("type").get<std::string>())
                                       : c.at("type").get<std::string>();
      // Feasible says the training cases; the test cases' count is apart, each budget's held
      // cases the fewest of them.
      const Json& test = c["test"]["tuned"];
      std::string held = "-";
      const long long cases = test["cases"].get<long long>();
      long long fewest = cases;
      for (const auto& b : test["budget"]) {
        fewest = std::min(fewest, cases_held(test, b));
        held = fmt::format("{}/{}", fewest, cases);
      }
      fmt::print(out, "{:<32} {:>14} {:>14} {:>14} {:>19} {:>12}\n", name,
                 number(c["training"]["objective"]), number(test["objective"]),
                 number(c["test"]["untuned"]["objective"]),
                 c["feasible"].get<bool>() ? "yes" : "no", held);
      if (c.value("converged", Json()) == false) {
        warnings.push_back(fmt::format(
            "{}: not converged: its {} replicates' held-out objectives differ by more than the "
            "tolerance",
            name, c.at("replicates").size()));
      }
      const Json& at_bound = c.value("at_bound", Json::array());
      if (!at_bound.empty()) {
        warnings.push_back(
            fmt::format("{}: at bound: {} within 0.1 % of an end of the range; widen "
                        "the range and tune again",
                        name, fmt::join(at_bound, ", ")));
      }
    }
  }
  for (const auto& section : tuned.at("sections")) {
    if (!section.contains("replicate_ranking")) continue;
    const Json& ranking = section.at("replicate_ranking");
    fmt::print(out, "{}ranking by held-out objective {} under all {} replicates\n",
               several ? section.at("id").get<std::string>() + ": " : std::string(),
               ranking.at("same_ranking").get<bool>() ? "the same" : "NOT the same",
               ranking.at("replicates").get<long long>());
  }
  for (const auto& warning : warnings) fmt::print(out, "warning: {}\n", warning);
  fmt::print(out, "\ntuned: {}\nhistory: {}\ncomparison: {}\nweb page: {}\n",
             (plan.dir / "tuned.json").string(), (plan.dir / "history.jsonl").string(),
             (plan.dir / "comparison.md").string(), (plan.dir / "index.html").string());
}

/// `tune --merge`: the shards' tuned-K-of-N.json and history-K-of-N.jsonl in DIR joined into
/// the files one unsharded tuning writes.
int merge_shards(const TuningPlan& plan, bool force, bool quiet, std::ostream& out) {
  const OutputFolderLock lock(plan.dir);
  if (std::filesystem::exists(plan.dir / "tuned.json") && !force) {
    throw InputError("", "",
                     fmt::format("{} holds a tuning result already; allowed: --force to "
                                 "replace it, or another --out",
                                 (plan.dir / "tuned.json").string()));
  }
  // At most nine digits each: a longer number in a file's name would overflow stoul, and no
  // tuning has a billion shards.
  const std::regex shard_name(R"(tuned-([0-9]{1,9})-of-([0-9]{1,9})\.json)");
  std::map<std::size_t, std::filesystem::path> files;
  std::size_t count = 0;
  for (const auto& item : std::filesystem::directory_iterator(plan.dir)) {
    std::smatch match;
    const std::string name = item.path().filename().string();
    if (!std::regex_match(name, match, shard_name)) continue;
    const std::size_t n = std::stoul(match[2]);
    if (count != 0 && n != count) {
      throw InputError((plan.dir / name).string(), "",
                       fmt::format("a shard of {}, beside shards of {}; allowed: the shards of one "
                                   "--shard K/N split (remove the others)",
                                   n, count));
    }
    count = n;
    files.emplace(std::stoul(match[1]), item.path());
  }
  if (files.empty()) {
    throw InputError(plan.dir.string(), "",
                     "no tuned-K-of-N.json in the folder; allowed: the --out folder of `ctrlbench "
                     "tune SUITE --shard K/N`");
  }
  std::vector<std::string> missing;
  for (std::size_t k = 1; k <= count; ++k) {
    if (files.count(k) == 0) missing.push_back(fmt::format("{}/{}", k, count));
  }
  if (!missing.empty()) {
    throw InputError(plan.dir.string(), "",
                     fmt::format("shards {} have not finished (no tuned-K-of-N.json); allowed: "
                                 "run them, then --merge",
                                 fmt::join(missing, ", ")));
  }
  std::map<std::size_t, Json> entries;
  Json timing = Json::array();
  std::vector<Json> timings;  // every shard's, each {"section", "type", "training_seconds", ...}
  std::vector<std::filesystem::path> histories;
  std::vector<Json> headers;
  for (const auto& [k, file] : files) {
    const TuningShard shard{k, count};
    const Json document = read_tuned_document(file);
    // An edited entry would flow into tuned.json: the shard's checksum is checked first.
    require_shard_checksum(document, file);
    const Json expected = document_of(plan, {});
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
      if (plan.jobs[j].unit % count != k - 1) continue;
      const JobKey key = plan.key(plan.jobs[j]);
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
    const auto timing_file = plan.dir / shard_file_name("tuning-timing", ".json", shard);
    if (std::filesystem::exists(timing_file)) {
      const std::string text = read_text_file(timing_file, FileKind::kReport);
      if (Json::accept(text)) {
        for (const auto& t : Json::parse(text)) timings.push_back(t);
      }
    }
    histories.push_back(plan.dir / shard_file_name("history", ".jsonl", shard));
    headers.push_back(history_header(plan.suite, plan.declarations, shard));
  }
  // The history in the order an unsharded tuning runs the jobs: unit by unit (a controller's
  // warm-started front from its tightest bound); the wall times in job order.
  std::vector<JobKey> keys, run_order;
  for (const auto& job : plan.jobs) keys.push_back(plan.key(job));
  for (const auto& unit : tuning_units(plan.jobs)) {
    for (const std::size_t j : unit) run_order.push_back(keys[j]);
  }
  const std::vector<std::string> history = merged_history(
      histories, headers, history_header(plan.suite, plan.declarations, std::nullopt), run_order);
  write_file_atomically(plan.dir / "history.jsonl", [&](std::ostream& file) {
    for (const auto& line : history) file << line << '\n';
  });
  // Wall times in job order, as an unsharded tuning lists them.
  for (const auto& key : keys) {
    for (const auto& t : timings) {
      if (t.value("section", std::string()) == key.first &&
          t.value("type", std::string()) == key.second) {
        timing.push_back(t);
      }
    }
  }
  write_whole_result(plan, document_of(plan, entries), timing, quiet, out);
  return kSuccess;
}

}  // namespace

int tune_command(const TuneOptions& options, std::ostream& out, std::ostream& err) {
  const auto fail = [&](const std::exception& error, int status) {
    fmt::print(err, "error: {}\n", error.what());
    return status;
  };
  if (options.mpi && !mpi_built()) {
    fmt::print(err,
               "error: --mpi: this ctrlbench was built without MPI; install libopenmpi-dev and "
               "openmpi-bin (bash .ci/bootstrap does) and build again\n");
    return kInvalidInput;
  }
  const auto refuse_together = [&](bool first, const char* a, bool second, const char* b,
                                   const char* why) {
    if (first && second) {
      throw InputError("", a, fmt::format("not together with {}{}; allowed: one of them", b, why));
    }
  };
  try {
    const char* merge_alone = " (--merge only joins finished shards)";
    refuse_together(options.merge, "--merge", options.resume, "--resume", merge_alone);
    refuse_together(options.merge, "--merge", !options.shard.empty(), "--shard", merge_alone);
    refuse_together(options.merge, "--merge", options.mpi, "--mpi", merge_alone);
    // Under MPI the evaluations of a job in flight live on its rank until the job ends, so an
    // interrupted MPI tuning has no history to continue from; shards resume one by one.
    refuse_together(options.mpi, "--mpi", options.resume, "--resume",
                    " (an MPI tuning keeps no partial history; shards resume one by one)");
  } catch (const InputError& error) {
    return fail(error, kInvalidInput);
  }
  std::optional<MpiSession> mpi;
  if (options.mpi) mpi.emplace();
  // Under MPI, rank 0 speaks for all: the others load the same suite and stay silent.
  const bool root = !mpi || mpi->rank() == 0;
  const auto all_agree = [&](int status) { return mpi ? mpi->agree(status) : status; };
  std::ostream& progress = err;
  const bool quiet = options.quiet || !root;

  TuningPlan plan;
  std::optional<TuningShard> shard;
  int status = kSuccess;
  try {
    if (!options.shard.empty()) {
      const Shard parsed = parse_shard(options.shard);
      shard = TuningShard{parsed.index, parsed.count};
    }
    SuiteOptions suite_options;
    suite_options.allow_suite_plugins = options.allow_suite_plugins;
    plan.suite = load_suite(options.suite_file, suite_options, [&](const Suite& read) {
      if (read.tuning.is_null()) {
        throw InputError("", "tuning",
                         "the suite has no \"tuning\" section; allowed: the section "
                         "docs/tuning.md describes");
      }
      plan.sections = read_tuning_sections(read.tuning, read);
      if (options.replicates > 0) {
        for (auto& section : plan.sections) section.optimizer.replicates = options.replicates;
      }
      keep_sections(plan.sections, options.sections);
      keep_controllers(plan.sections, options.controllers);
      plan.jobs = tuning_jobs(plan.sections);
    });
  } catch (const InputError& error) {
    if (root) fmt::print(err, "error: {}\n", error.what());
    status = kInvalidInput;
  }
  if (all_agree(status) != kSuccess) return kInvalidInput;
  for (const auto& section : plan.sections) {
    plan.training.push_back(runs_per_controller(section, plan.suite, section.training_sweep));
    plan.test.push_back(runs_per_controller(section, plan.suite, section.test_sweep));
    plan.declarations.push_back(
        section_declaration_json(section, plan.suite, training_hash(plan.training.back())));
  }
  plan.dir = options.output_directory.empty()
                 ? std::filesystem::path("results") / (plan.suite.name + "-tuning")
                 : std::filesystem::path(options.output_directory);
  if (options.merge) {
    try {
      return merge_shards(plan, options.force, options.quiet, out);
    } catch (const InputError& error) {
      return fail(error, kInvalidInput);
    } catch (const std::exception& error) {
      return fail(error, kRunFailed);
    }
  }

  const auto tuned_file = plan.dir / shard_file_name("tuned", ".json", shard);
  const auto history_file = plan.dir / shard_file_name("history", ".jsonl", shard);
  const Json header = history_header(plan.suite, plan.declarations, shard);
  std::optional<OutputFolderLock> lock;
  RecordedEvaluations recorded;
  if (root) {
    try {
      std::filesystem::create_directories(plan.dir);
      lock.emplace(plan.dir, shard ? tuned_file.stem().string() : std::string());
      if (std::filesystem::exists(tuned_file) && !options.force) {
        throw InputError("", "",
                         options.resume
                             ? fmt::format("{} is complete: there is nothing to resume; "
                                           "allowed: --force to tune again",
                                           tuned_file.string())
                             : fmt::format("{} holds the result of an earlier tuning; allowed: "
                                           "--force to replace it, or another --out",
                                           tuned_file.string()));
      }
      if (!options.resume && !options.force && std::filesystem::exists(history_file)) {
        throw InputError(history_file.string(), "",
                         "holds the history of an interrupted tuning; allowed: --resume to "
                         "continue it, --force to start again, or another --out");
      }
      if (options.resume && std::filesystem::exists(history_file)) {
        recorded = resume_history(history_file, header);
      }
      if (recorded.empty()) {
        write_file_atomically(history_file,
                              [&](std::ostream& file) { file << header.dump() << '\n'; });
      }
    } catch (const std::exception& error) {
      fmt::print(err, "error: {}\n", error.what());
      status = kInvalidInput;
    }
  }
  if (all_agree(status) != kSuccess) return kInvalidInput;

  const unsigned jobs =
      options.jobs == 0 ? std::max(1U, std::thread::hardware_concurrency()) : options.jobs;
  const bool several_sections = plan.sections.size() > 1;
  const auto job_name = [&](const TuningJob& job) {
    const auto [section, type] = plan.key(job);
    return several_sections ? fmt::format("{}/{}", section, type) : type;
  };
  // One job, its evaluations handed to `record` as they end; a warm-started front point gets
  // the entry of the point it starts from (`finished`, the entries of its unit so far).
  const auto tune_job = [&](std::size_t j, const std::map<std::size_t, Json>& finished,
                            const std::function<void(const Json&)>& record) {
    const TuningJob& job = plan.jobs[j];
    const TuningDefinition& section = plan.sections[job.section];
    const std::string name = job_name(job);
    TunerOptions tuner_options;
    tuner_options.jobs = jobs;
    if (job.warm_from) {
      tuner_options.start = free_values_of(section.controllers[job.controller],
                                           finished.at(*job.warm_from).at("params"));
    }
    tuner_options.stop_requested = &StopOnSignals::requested();
    if (const auto it = recorded.find(plan.key(job)); it != recorded.end()) {
      tuner_options.replay = it->second;
    }
    tuner_options.on_evaluation = [&](const CandidateEvaluation& evaluation) {
      record(
          history_record(header, section.id, section.controllers[job.controller].type, evaluation));
      if (!quiet && !mpi) {
        fmt::print(progress, "\r{}: evaluation {} ({}), objective {:.6g}{}   ", name,
                   evaluation.index + 1, evaluation.stage, evaluation.objective,
                   evaluation.feasible ? "" : " infeasible");
      }
    };
    const TuningJobResult result =
        run_tuning_job(section, job.controller, plan.training[job.section][job.controller],
                       plan.test[job.section][job.controller], tuner_options);
    const TuningOutcome& outcome = result.outcome;
    if (!quiet) {
      fmt::print(progress,
                 "{}{}: {} evaluations ({} from the history), {} training runs, {} stopped "
                 "early ({} over the budget, {} unable to beat the best); training {:.1f} s, "
                 "test cases {:.1f} s\n",
                 mpi ? "" : "\n", name, outcome.evaluations, outcome.replayed,
                 outcome.training_runs, outcome.stopped_by_budget + outcome.stopped_by_incumbent,
                 outcome.stopped_by_budget, outcome.stopped_by_incumbent, result.training_seconds,
                 result.test_seconds);
      if (!outcome.best.feasible) {
        fmt::print(progress,
                   "warning: no evaluated gains of '{}' meet the budget on every training "
                   "case; tuned.json gives the least violating ones\n",
                   name);
      }
    }
    return std::make_pair(result.entry, Json{{"training_seconds", result.training_seconds},
                                             {"test_seconds", result.test_seconds}});
  };

  // Shards and MPI ranks take whole units: a job, or a controller's warm-started front.
  const std::vector<std::vector<std::size_t>> units = tuning_units(plan.jobs);
  std::vector<std::size_t> selected;  // units
  std::size_t selected_jobs = 0;
  for (std::size_t u = 0; u < units.size(); ++u) {
    if (!shard || u % shard->count == shard->index - 1) {
      selected.push_back(u);
      selected_jobs += units[u].size();
    }
  }
  std::map<std::size_t, Json> entries;
  std::map<std::size_t, Json> seconds;  // per job: training_seconds, test_seconds
  std::vector<std::string> errors;
  const StopOnSignals stop_on_signals;
  try {
    if (mpi) {
      // A unit's payload: per job its entry, its history lines and its wall time, or the error
      // that ended the unit.
      const auto compute = [&](std::size_t u) {
        Json payload = Json::array();
        std::map<std::size_t, Json> done;
        for (const std::size_t j : units[u]) {
          FinishedJob finished;
          try {
            auto [entry, wall] =
                tune_job(j, done, [&](const Json& line) { finished.history.push_back(line); });
            done.emplace(j, entry);
            finished.entry = std::move(entry);
            finished.seconds = wall;
          } catch (const std::exception& error) {
            finished.error = fmt::format("{}: {}", job_name(plan.jobs[j]), error.what());
          }
          payload.push_back(finished_job_json(finished));
          if (!finished.error.empty()) break;
        }
        return payload.dump();
      };
      if (!root) {
        mpi_serve(*mpi, compute, plan.suite.run_hash);
        return kSuccess;
      }
      DurableAppendFile history(history_file);
      mpi_coordinate(
          *mpi, selected, compute,
          [&](std::size_t u, std::string&& payload) {
            const Json list = Json::parse(payload);
            for (std::size_t i = 0; i < list.size(); ++i) {
              const std::size_t j = units[u][i];
              const FinishedJob finished = finished_job_of(list[i]);
              for (const auto& line : finished.history) history.append_line(line.dump());
              if (!finished.error.empty()) {
                errors.push_back(finished.error);
                return;
              }
              entries.emplace(j, finished.entry);
              seconds.emplace(j, finished.seconds);
            }
          },
          &StopOnSignals::requested(), plan.suite.run_hash);
    } else {
      // Each evaluation on disk as it ends: a kill or a power cut loses none (--resume).
      DurableAppendFile history(history_file);
      for (const std::size_t u : selected) {
        for (const std::size_t j : units[u]) {
          auto [entry, wall] =
              tune_job(j, entries, [&](const Json& line) { history.append_line(line.dump()); });
          entries.emplace(j, std::move(entry));
          seconds.emplace(j, wall);
        }
      }
    }
  } catch (const std::exception& error) {
    fmt::print(err, "\nerror: {}\n", error.what());
    return StopOnSignals::requested() ? kInterrupted : kRunFailed;
  }
  if (!errors.empty() || entries.size() != selected_jobs) {
    for (const auto& error : errors) fmt::print(err, "error: {}\n", error);
    if (StopOnSignals::requested()) fmt::print(err, "error: stopped by a signal\n");
    return StopOnSignals::requested() ? kInterrupted : kRunFailed;
  }

  Json timing = Json::array();
  for (const auto& [j, wall] : seconds) {
    const auto [section, type] = plan.key(plan.jobs[j]);
    Json line = {{"section", section}, {"type", type}};
    line.update(wall);
    timing.push_back(std::move(line));
  }
  if (!shard) {
    write_whole_result(plan, document_of(plan, entries), timing, options.quiet, out);
    return kSuccess;
  }
  Json document = document_of(plan, entries);
  document["shard"] = {shard->index, shard->count};
  document["sha256"] = tuned_shard_checksum(document);
  write_file_atomically(tuned_file, [&](std::ostream& file) { file << document.dump(1) << '\n'; });
  write_file_atomically(plan.dir / shard_file_name("tuning-timing", ".json", shard),
                        [&](std::ostream& file) { file << timing.dump(1) << '\n'; });
  if (!options.quiet) {
    fmt::print(out,
               "shard {}/{}: {} of {} tuning jobs in {}\nwhen every shard has finished, join "
               "them with\n  ctrlbench tune {} --out {} --merge\n",
               shard->index, shard->count, selected_jobs, plan.jobs.size(), tuned_file.string(),
               options.suite_file, plan.dir.string());
  }
  return kSuccess;
}

}  // namespace ctrlbench::cli
