// The tuner of the library API: a suite's "tuning" section read and checked
// (tuning_definition.hpp), and one controller tuned on its training cases (tuner.hpp). Built on
// the run API (core/run/run_api.hpp); `ctrlbench tune` writes its files on top.
#pragma once

#include "tuning/tuner.hpp"
#include "tuning/tuning_definition.hpp"
