#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <set>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "app/app.hpp"
#include "app/command_line.hpp"
#include "app/commands.hpp"
#include "app/suite_report.hpp"
#include "core/run/file_output.hpp"
#include "core/run/run_api.hpp"
#include "core/support/printable_text.hpp"

namespace ctrlbench::cli {

namespace {

using Json = nlohmann::json;

std::string shard_list(const std::set<std::size_t>& shards) {
  std::string text;
  for (const std::size_t k : shards) text += (text.empty() ? "" : ", ") + std::to_string(k);
  return text;
}

/// The header, the entries by suite position and the shards present, from every file; throws
/// InputError for a file of other runs, two different records of one run, or a missing run.
Json join_results(const std::vector<std::string>& files, std::map<std::size_t, Json>& entries) {
  Json header;
  std::set<std::size_t> shards;
  std::size_t shard_count = 0;
  std::string shard_count_file;  // the first file that gave shard_count
  std::map<std::size_t, std::string> source;
  for (const auto& file : files) {
    ResultsFile results = read_results_file(file);
    const Json& selection = results.header.at("selection");
    if (header.is_null()) {
      header = results.header;
    } else {
      require_same_run(header, results.header, file, false);
      if (selection.at("only") != header.at("selection").at("only")) {
        throw InputError(file, "selection.only",
                         "these results are of another --only selection than " + files.front());
      }
    }
    if (!selection.at("shard").is_null()) {
      const Json& shard = selection.at("shard");
      if (shard.size() != 2 || shard[0] < 1 || shard[0] > shard[1]) {
        throw InputError(
            file, "selection.shard",
            fmt::format("{} is not a shard; expected [K, N] with 1 <= K <= N", shard.dump()), 1);
      }
      const auto count = shard[1].get<std::size_t>();
      if (shard_count_file.empty()) {
        shard_count = count;
        shard_count_file = file;
      } else if (count != shard_count) {
        // Shards of two splits hold overlapping runs and leave others out.
        throw InputError(
            file, "selection.shard",
            fmt::format("shard {} of {}, but {} is a shard of {}: shards of "
                        "different splits cannot be merged; merge the files of one "
                        "--shard K/N split",
                        shard[0].get<std::size_t>(), count, shard_count_file, shard_count),
            1);
      }
      shards.insert(shard[0].get<std::size_t>());
    }
    const auto run_count = results.header.at("suite").at("run_count").get<std::size_t>();
    for (std::size_t k = 0; k < results.records.size(); ++k) {
      Json& record = results.records[k];
      const auto index = record.at("index").get<std::size_t>();
      if (index >= run_count) {
        throw InputError(file, "index",
                         fmt::format("index {} is beyond the suite's {} runs", index, run_count),
                         static_cast<int>(results.record_lines[k]));
      }
      const auto known = entries.find(index);
      if (known == entries.end()) {
        entries.emplace(index, std::move(record.at("run")));
        source.emplace(index, file);
      } else if (known->second != record.at("run")) {
        throw InputError(file, "",
                         fmt::format("run {} has another result in {}",
                                     known->second.at("id").dump(), source.at(index)),
                         static_cast<int>(results.record_lines[k]));
      }
    }
  }
  const std::size_t total = header.at("selection").at("total").get<std::size_t>();
  if (entries.size() != total) {
    const std::string present =
        shards.empty() ? std::string()
                       : fmt::format("; shards present: {} of {}", shard_list(shards), shard_count);
    throw InputError(files.front(), "",
                     fmt::format("the files hold {} of the {} runs{}: run the missing shards (or "
                                 "resume the interrupted ones) first",
                                 entries.size(), total, present));
  }
  // The header of one process that ran every selected run.
  header["selection"]["shard"] = nullptr;
  header["selected_count"] = total;
  return header;
}

}  // namespace

int merge_command(const MergeOptions& options, std::ostream& out, std::ostream& err) {
  std::map<std::size_t, Json> entries;
  Json header;
  try {
    header = join_results(options.results_files, entries);
  } catch (const InputError& error) {
    fmt::print(err, "error: {}\n", error.what());
    return kInvalidInput;
  }
  const std::filesystem::path directory =
      options.output_directory.empty()
          ? std::filesystem::path(options.results_files.front()).parent_path()
          : std::filesystem::path(options.output_directory);
  // The shards' folder holds their journals: only the report is this command's output.
  BatchFolderLayout layout;
  layout.directory = directory;
  layout.outputs = {directory / "report.json"};
  layout.batch = "merge";
  std::optional<BatchFolder> folder;
  if (const int guarded = guard_output_folder(
          folder, layout, options.force ? EarlierOutputs::kReplace : EarlierOutputs::kRefuse, err);
      guarded != kSuccess) {
    return guarded;
  }
  Json report;
  try {
    report = complete_report(header, entries);
  } catch (const InputError& error) {
    fmt::print(err, "error: {}\n", error.what());
    return kInvalidInput;
  } catch (const std::exception& error) {
    // read_results_file checked the shape of every record and the header's paths: this is a gap
    // in those checks, still an error about the input and never an abort.
    fmt::print(err, "error: the results hold a value ctrlbench cannot use: {}\n",
               printable(error.what()));
    return kInvalidInput;
  }
  try {
    write_report(directory, report);
  } catch (const std::exception& error) {
    fmt::print(err, "error: cannot write the report to {}: {}\n", directory.string(), error.what());
    return kRunFailed;
  }
  if (!options.quiet) print_report_summary(report, directory, out);
  const bool any_error = std::any_of(entries.begin(), entries.end(), [](const auto& e) {
    return e.second.at("status") == "error";
  });
  return any_error ? kRunFailed : kSuccess;
}

void register_merge_command(CommandLine& line) {
  auto options = std::make_shared<MergeOptions>();
  CLI::App& merge = line.add(
      "merge", "join the results files of shards into DIR/report.json, as one process writes it",
      [options, &line] { return merge_command(*options, line.out, line.err); });
  merge.add_option("results", options->results_files, "results-K-of-N.jsonl files")
      ->required()
      ->check(CLI::ExistingFile);
  merge.add_option("--out", options->output_directory,
                   "output directory (default: the first file's)");
  merge.add_flag("--quiet,-q", options->quiet, "print nothing on success");
  merge.add_flag("--force", options->force, "replace DIR/report.json if it exists");
}

}  // namespace ctrlbench::cli
