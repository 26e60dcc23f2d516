// The tuner of the library API: a suite's "tuning" sections read and checked
// (tuning_definition.hpp, declared in tuning_settings.hpp), one controller tuned on its training
// cases (tuner.hpp), whose runs stop early when they cannot change the verdict (early_stop.hpp), a
// whole tuning job with its held-out comparison (tuning_job.hpp, held_out_metrics.hpp), the files
// it writes (tuned_document.hpp, tuning_history.hpp), and the gains of a tuned.json applied to a
// suite's runs (tuned_parameters.hpp), and a whole tuning as a batch of units with its documents
// and files (tuning_batch.hpp). Built on the run API (core/run/run_api.hpp); `ctrlbench tune` and
// the Python module's tune() add options and printing on top.
#pragma once

#include "tuning/early_stop.hpp"
#include "tuning/held_out_metrics.hpp"
#include "tuning/tuned_document.hpp"
#include "tuning/tuned_file.hpp"
#include "tuning/tuned_parameters.hpp"
#include "tuning/tuner.hpp"
#include "tuning/tuning_batch.hpp"
#include "tuning/tuning_definition.hpp"
#include "tuning/tuning_history.hpp"
#include "tuning/tuning_job.hpp"
#include "tuning/tuning_settings.hpp"
