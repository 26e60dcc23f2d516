// The tuner of the library API: a suite's "tuning" section read and checked
// (tuning_definition.hpp), one controller tuned on its training cases (tuner.hpp), whose runs
// stop early when they cannot change the verdict (early_stop.hpp), the held-out metrics
// (held_out_metrics.hpp), and the gains of a tuned.json applied to a suite's runs
// (tuned_parameters.hpp). Built on
// the run API (core/run/run_api.hpp); `ctrlbench tune` writes its files on top.
#pragma once

#include "tuning/early_stop.hpp"
#include "tuning/held_out_metrics.hpp"
#include "tuning/tuned_parameters.hpp"
#include "tuning/tuner.hpp"
#include "tuning/tuning_definition.hpp"
