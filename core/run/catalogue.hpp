// What a program can ask about the components ctrlbench knows, beside running them: the
// registries of controllers, plants, references and disturbances (their names, descriptions and
// parameter schemas), plugin loading, the suite format's JSON Schema, and the allocation counter
// that the plugin conformance check uses to prove a controller's update real-time safe.
#pragma once

#include "core/control/column_names.hpp"
#include "core/control/controller.hpp"
#include "core/diagnostics/allocation_counter.hpp"
#include "core/model/plant_builder.hpp"
#include "core/plugin/plugin_loader.hpp"
#include "core/scenario/disturbance.hpp"
#include "core/scenario/reference_trajectory.hpp"
#include "core/suite/suite_schema.hpp"
