// The falsifier of the library API: a suite's "falsify" sections read and checked
// (falsify_definition.hpp, declared in falsify_settings.hpp), the margin of a requirement on a run
// (requirement_margin.hpp), the search box (search_box.hpp), one search for a counterexample and
// its random baseline (falsifier.hpp), and a suite's falsification as a plan of jobs with its
// documents (falsify_plan.hpp), its history (falsify_history.hpp), and the plan as a batch of
// units on threads, shards or MPI ranks with its outputs (falsify_batch.hpp). Built on the run API
// (core/run/run_api.hpp); `ctrlbench falsify` adds options and printing on top.
#pragma once

#include "falsification/falsifier.hpp"
#include "falsification/falsify_batch.hpp"
#include "falsification/falsify_definition.hpp"
#include "falsification/falsify_history.hpp"
#include "falsification/falsify_plan.hpp"
#include "falsification/falsify_settings.hpp"
#include "falsification/requirement_margin.hpp"
#include "falsification/search_box.hpp"
