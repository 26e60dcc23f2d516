// One self-contained HTML page for a tuning (`ctrlbench tune`, or `ctrlbench html tuned.json`):
// what was tuned and how (objective, budget, optimizer, training and test sweeps), the
// held-out comparison table, and per controller its tuned gains, its training runs (and those
// stopped early) and its convergence figure (reports/convergence_figure.hpp).
#pragma once

#include <string>

#include "tuning/tuned_file.hpp"

namespace ctrlbench {

std::string render_tuning_page(const TunedFile& tuned);

}  // namespace ctrlbench
