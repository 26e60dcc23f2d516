#include "core/suite/suite.hpp"

#include <algorithm>
#include <set>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/files/file_digest.hpp"
#include "core/files/text_file.hpp"
#include "core/json/json_line_map.hpp"
#include "core/json/json_path.hpp"
#include "core/json/json_reader.hpp"
#include "core/params/identifier.hpp"
#include "core/plugin/plugin_loader.hpp"
#include "core/suite/run_reader.hpp"
#include "core/suite/suite_keys.hpp"
#include "core/support/nearest_name.hpp"
#include "core/support/printable_text.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

using namespace suite_keys;

const Json kEmptyArray = Json::array();

/// read_run on the merged run; an error in a value the run took from "defaults" names the path
/// under "defaults", where the user has to fix it.
RunSpec read_run_attributing_defaults(RunReader& reader, const Json& merged, const Json& own,
                                      const std::string& path, bool is_sweep_run) {
  try {
    return reader.read(merged, path, is_sweep_run);
  } catch (const InputError& error) {
    const std::string prefix = path + ".";
    const std::string& where = error.json_path();
    if (where.rfind(prefix, 0) != 0) throw;
    const std::string rest = where.substr(prefix.size());
    const std::string key = rest.substr(0, rest.find_first_of(".["));
    if (own.contains(key)) throw;
    throw InputError("", member_path("defaults", rest), error.detail() + " (used by " + path + ")");
  }
}

/// Refuses a run whose estimated work or memory exceeds `limits`, and gives its Dormand-Prince
/// steps the same bound while it runs.
void apply_limits(RunSpec& run, const RunLimits& limits) {
  require_within_limits(run.cost, limits, run.id, run.path);
  run.settings.max_steps = limits.max_steps;
}

}  // namespace

const RunSpec* Suite::find(const std::string& id) const {
  for (const auto& run : runs) {
    if (run.id == id) return &run;
  }
  return nullptr;
}

std::vector<std::string> Suite::ids() const {
  std::vector<std::string> out;
  for (const auto& run : runs) out.push_back(run.id);
  return out;
}

std::string suite_run_hash(const std::vector<RunSpec>& runs) {
  Json resolved = Json::array();
  for (const auto& run : runs) resolved.push_back(run.resolved_json());
  return sha256_hex(resolved.dump());
}

Suite parse_suite(const Json& document, const std::string& file, const SuiteOptions& options) {
  try {
    require_object(document, "");
    reject_unknown_keys(document, "", kSuite);
    Suite suite;
    suite.file = file;
    // The name is the output folder (results/<name>) when --out is not given, so it is a name
    // like a run id: never "..", "/etc" or empty. Without one, the file's stem made safe.
    if (document.contains("name")) {
      suite.name = read_string(document.at("name"), "name");
      require_name(suite.name, "name", "suite name");
    } else {
      suite.name = name_safe(std::filesystem::path(file).stem().string());
      if (!name_problem(suite.name).empty()) suite.name = "suite";
    }
    suite.description = read_string(member_or(document, "description", Json("")), "description");
    // Plugins first: the runs may name their controllers.
    const Json& plugins = member_or(document, "plugins", kEmptyArray);
    if (!plugins.is_array()) {
      throw InputError(
          "", "plugins",
          "expected an array of plugin paths or names, got " + json_type_name(plugins));
    }
    for (std::size_t i = 0; i < plugins.size(); ++i) {
      const std::string path = element_path("plugins", i);
      const std::string given = read_string(plugins[i], path);
      try {
        // A suite file's plugin runs code: loaded only with consent, never under --dry-run.
        load_suite_plugin(given, std::filesystem::path(file).parent_path(),
                          options.allow_suite_plugins, options.load_plugins);
      } catch (const InputError& error) {
        throw InputError("", path,
                         error.file().empty()
                             ? error.detail()
                             : fmt::format("{}: {}", error.file(), error.detail()));
      }
      suite.plugins.push_back(given);
    }
    const RunLimits limits = resolve_run_limits(
        run_limits_schema().resolve(member_or(document, "limits", null_json()), "limits", 0),
        options.max_steps, options.max_log_megabytes);
    const Json& defaults = member_or(document, "defaults", empty_json_object());
    require_object(defaults, "defaults");
    reject_unknown_keys(defaults, "defaults", run_keys());
    if (defaults.contains("id"))
      throw InputError("", "defaults.id", "a run id cannot be a default");
    RunReader reader(std::filesystem::path(file).parent_path());
    const Json& runs = member_or(document, "runs", kEmptyArray);
    if (!runs.is_array()) {
      throw InputError("", "runs", "expected an array of runs, got " + json_type_name(runs));
    }
    std::set<std::string> seen;
    const auto add_run = [&](RunSpec&& run, const std::string& id_path) {
      if (!seen.insert(run.id).second) {
        throw InputError("", id_path, "duplicate run id '" + run.id + "'");
      }
      apply_limits(run, limits);
      suite.runs.push_back(std::move(run));
    };
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const std::string path = element_path("runs", i);
      require_object(runs[i], path);
      Json merged = defaults;
      merged.merge_patch(runs[i]);  // RFC 7396: the run's own values win, objects merge
      add_run(read_run_attributing_defaults(reader, merged, runs[i], path, false),
              member_path(path, "id"));
    }
    const Json& sweeps = member_or(document, "sweeps", kEmptyArray);
    if (!sweeps.is_array()) {
      throw InputError("", "sweeps", "expected an array of sweeps, got " + json_type_name(sweeps));
    }
    // Counted in floating point, so that no product of counts wraps: the refusal names the
    // true size, and nothing is expanded before it.
    double planned = static_cast<double>(runs.size());
    for (std::size_t i = 0; i < sweeps.size(); ++i) {
      SweepDefinition sweep = read_sweep_definition(sweeps[i], element_path("sweeps", i));
      planned += sweep.run_count_estimate();
      if (planned > static_cast<double>(options.max_runs)) {
        throw InputError("", sweep.json_path,
                         fmt::format("sweep '{}' has {} runs, which brings the suite to {}, more "
                                     "than the limit of {}; check the counts, or raise the limit "
                                     "with --max-runs N",
                                     sweep.id, format_number(sweep.run_count_estimate()),
                                     format_number(planned), options.max_runs));
      }
      const std::string run_path = member_path(sweep.json_path, "run");
      const auto read = [&](const Json& run) {
        try {
          return read_run_attributing_defaults(reader, run, sweep.run_template, run_path, true);
        } catch (const InputError& error) {
          throw InputError(
              "", error.json_path(),
              fmt::format("{} (run {})", error.detail(), run.value("id", std::string())));
        }
      };
      expand_sweep(
          sweep, defaults, [&](const Json& run) { return read(run).resolved_json(); },
          [&](SweepRun&& expanded) {
            RunSpec run = read(expanded.run);
            run.path = run_path;
            run.group = run.group.empty() ? sweep.group : run.group;
            run.sweep = std::move(expanded.sweep);
            run.write_timeseries = sweep.timeseries;
            add_run(std::move(run), member_path(sweep.json_path, "id"));
          });
      suite.sweeps.push_back(std::move(sweep));
    }
    suite.tuning = member_or(document, "tuning", null_json());
    if (!suite.tuning.is_null() && !suite.tuning.is_object() && !suite.tuning.is_array()) {
      throw InputError(
          "", "tuning",
          "expected a tuning section or an array of them, got " + json_type_name(suite.tuning));
    }
    suite.falsify = member_or(document, "falsify", null_json());
    if (!suite.falsify.is_null() && !suite.falsify.is_object() && !suite.falsify.is_array()) {
      throw InputError(
          "", "falsify",
          "expected a falsify section or an array of them, got " + json_type_name(suite.falsify));
    }
    suite.defaults = defaults;
    suite.limits = limits;
    if (document.contains("tuned")) {
      suite.tuned_file =
          (std::filesystem::path(file).parent_path() / read_string(document.at("tuned"), "tuned"))
              .lexically_normal()
              .string();
    }
    if (suite.runs.empty()) {
      throw InputError("", "runs",
                       "the suite has no run: expected a non-empty array of runs, or \"sweeps\"");
    }
    suite.run_hash = suite_run_hash(suite.runs);
    return suite;
  } catch (const InputError& error) {
    throw error.in_file(file);
  }
}

RunSpec parse_run(const Json& run, const std::string& file,
                  const std::filesystem::path& base_directory, const RunLimits& limits) {
  try {
    RunReader reader(base_directory);
    RunSpec spec = reader.read(run, "");
    apply_limits(spec, limits);
    return spec;
  } catch (const InputError& error) {
    throw error.in_file(file);
  }
}

Suite load_suite(const std::filesystem::path& file, const SuiteOptions& options,
                 const SuiteCheck& check) {
  const std::string text = read_text_file(file, FileKind::kSuite);
  const Json document = parse_json_text(text, file.string());
  try {
    Suite suite = parse_suite(document, file.string(), options);
    suite.sha256 = sha256_hex(text);
    if (check) {
      try {
        check(suite);
      } catch (const InputError& error) {
        throw error.in_file(file.string());
      }
    }
    return suite;
  } catch (const InputError& error) {
    // The DOM has no positions: find the line of the error's JSON path in the text.
    throw error.at_line(JsonLineMap(text).line_of(error.json_path()));
  }
}

}  // namespace ctrlbench
