#include "core/batch/parallel_for.hpp"

namespace ctrlbench {

unsigned hardware_jobs() { return std::max(1U, std::thread::hardware_concurrency()); }

}  // namespace ctrlbench
