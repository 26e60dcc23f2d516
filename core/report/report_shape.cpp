#include "core/report/report_shape.hpp"

#include <vector>

#include "core/metrics/metric_declarations.hpp"

namespace ctrlbench {
namespace {

using S = JsonShape;

/// Each metric's value as its declaration gives its shape (core/metrics/metric_declarations.cpp),
/// under its name; a metric a report does not hold is not required.
S metrics_shape() {
  std::vector<JsonShape::Member> members;
  for (const MetricDeclaration& metric : metric_declarations()) {
    members.push_back(optional_member(metric.name, metric.shape()));
  }
  return S::object(std::move(members));
}

S stop_shape() {
  return S::object({optional_member("time", S::number().or_null()),
                    optional_member("reason", S::string())})
      .or_null();
}

S sweep_definition_shape() {
  return S::object(
      {required_member("id", S::string()), required_member("group_by", S::array_of(S::string()))});
}

S aggregates_shape() {
  const S statistic = S::number().or_null();
  const S aggregate =
      S::object({optional_member("mean", statistic), optional_member("std", statistic),
                 optional_member("median", statistic), optional_member("p95", statistic),
                 optional_member("max", statistic), optional_member("settled", S::count())});
  const S group = S::object(
      {required_member("label", S::string()), required_member("runs", S::count()),
       required_member("finished", S::count()), required_member("metrics", S::map_of(aggregate)),
       optional_member("run_ids", S::array_of(S::string()))});
  return S::array_of(S::object({required_member("sweep", S::string()),
                                required_member("by", S::array_of(S::string())),
                                required_member("groups", S::array_of(group))}));
}

/// `ctrlbench timing --report` (core/timing/update_timing.hpp): per controller.
S timing_shape() {
  const S nanoseconds = S::number();
  return S::map_of(S::object(
      {optional_member("run", S::string()), optional_member("origin", S::string()),
       optional_member("optimized", S::boolean()), optional_member("median_ns", nanoseconds),
       optional_member("p90_ns", nanoseconds), optional_member("p99_ns", nanoseconds),
       optional_member("p999_ns", nanoseconds), optional_member("max_ns", nanoseconds),
       optional_member("cv", S::number()),
       optional_member("instructions_per_update", S::number().or_null()),
       optional_member("allocations", S::count()), optional_member("verdict", S::string())}));
}

}  // namespace

const JsonShape& report_run_shape() {
  static const S kShape = S::object({
      required_member("id", S::string()),
      required_member("status", S::string()),
      required_member(
          "controller",
          S::object({optional_member("type", S::string()),
                     optional_member("declared_bound",
                                     S::object({optional_member("kind", S::string()),
                                                optional_member("seconds", S::number().or_null())})
                                         .or_null())})),
      required_member("metrics", metrics_shape().or_null()),
      optional_member("diverged", stop_shape()),
      optional_member("timeout", stop_shape()),
      optional_member("error", S::string().or_null()),
      optional_member("group", S::string().or_null()),
      optional_member("timeseries", S::string().or_null()),
      // The sample and its seed pair a run with the other controllers' runs of its case: a
      // sample of another type would silently make a case of its own.
      optional_member("sweep", S::object({required_member("id", S::string()),
                                          required_member("point", S::map_of(S::string())),
                                          optional_member("sample", S::count().or_null()),
                                          optional_member("seed", S::count().or_null())})),
  });
  return kShape;
}

const JsonShape& report_shape() {
  static const S kShape = S::object({
      optional_member("suite", S::object({optional_member("name", S::string()),
                                          optional_member("description", S::string()),
                                          optional_member("run_hash", S::string())})),
      optional_member("provenance", S::map_of(S::any())),
      required_member("runs", S::array_of(report_run_shape())),
      optional_member("sweeps", S::array_of(sweep_definition_shape())),
      optional_member("aggregates", aggregates_shape()),
      optional_member("timing", timing_shape()),
  });
  return kShape;
}

const JsonShape& results_header_shape() {
  static const S kShape = S::object({
      required_member("run_hash", S::string()),
      required_member("provenance", S::map_of(S::any())),
      required_member("suite", S::object({required_member("name", S::string()),
                                          optional_member("description", S::string()),
                                          required_member("run_count", S::count())})),
      required_member("sweeps", S::array_of(sweep_definition_shape())),
      required_member("selection",
                      S::object({required_member("only", S::array_of(S::string()).or_null()),
                                 required_member("shard", S::array_of(S::count()).or_null()),
                                 required_member("total", S::count())})),
      required_member("selected_count", S::count()),
  });
  return kShape;
}

}  // namespace ctrlbench
