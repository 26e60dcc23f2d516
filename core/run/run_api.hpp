// The library API of ctrlbench, in one include: build runs (from a suite file, from a run's
// JSON or in code), run them in memory, read their metrics and time series. The ctrlbench
// command, sweeps and the tuner are built on these calls; files (report.json, the CSVs, results
// files) are a separate layer on top (core/report/report_writer.hpp, core/report/results_log.hpp).
// docs/api.md walks through it with examples/embed/embed.cpp.
//
// - Suite load_suite(file) / parse_suite(json, name): every run of a suite, validated, as RunSpecs.
// - RunSpec parse_run(json, name) or RunBuilder(id)...build(): one run, validated the same way.
// - RunResult execute_run(spec): the run in memory. It never throws: a failure is a status
//   (ok, diverged, timeout, error; interrupted when a stop was requested).
// - std::vector<RunResult> execute_runs(specs, jobs): many runs on threads, in spec order.
// - RunSelection select_runs(suite, only, shard): the suite positions a list of ids and a shard
//   K/N pick, as `ctrlbench run --only --shard` does.
// - BatchRanks(mpi): a batch's items on local threads or spread over the ranks of an MPI job,
//   BatchShard its slice K/N, BatchFolder its locked output folder, JournalWriter its journal,
//   ShardFiles the finished shards a merge joins (core/batch/, which run, tune, falsify and
//   their shards share).
// - MetricValue read_metric("settling_time@0.01", result.metrics): a metric as a number, by the
//   names tables use; metric_declarations() lists them with unit, definition and direction.
// - math_kernels::description(): the exp, log, tanh, sin and cos kernels the process runs with
//   (CTRLBENCH_MATH=portable|native), as the provenance records them.
// - Json report_with_aggregates(header, entries), paired_comparisons(report, options): a sweep's
//   aggregates and its paired statistics against a baseline, from a report's JSON
//   (core/analysis/, which the tables, the page and Python render).
// - UpdateTiming time_controller_updates(spec, result): what one compute() of the run's
//   controller costs, replayed over the run's log (docs/timing.md).
#pragma once

#include "core/analysis/paired_comparison.hpp"
#include "core/analysis/sweep_aggregates.hpp"
#include "core/batch/batch_folder.hpp"
#include "core/batch/batch_journal.hpp"
#include "core/batch/batch_ranks.hpp"
#include "core/batch/batch_shard.hpp"
#include "core/batch/shard_files.hpp"
#include "core/error.hpp"
#include "core/execute/parallel_runs.hpp"
#include "core/execute/run_executor.hpp"
#include "core/math/math_kernels.hpp"
#include "core/metrics/metric_columns.hpp"
#include "core/metrics/metric_declarations.hpp"
#include "core/run/run_builder.hpp"
#include "core/run/run_selection.hpp"
#include "core/suite/suite.hpp"
#include "core/timing/update_timing.hpp"
