// Which implementation of exp, log, tanh, sin and cos a process evaluates its long arrays with
// (the sines and cosines of every lane of a lockstep group, core/sim/lockstep_loop.hpp), chosen
// once, on first use, for the whole process. The control laws' pairs of values stay on the
// portable kernels, inline (core/math/vector_math.hpp).
//
//   native    glibc's libmvec AVX2 variants (four lanes per call) on a CPU with AVX2 and FMA, else
//             the portable ones: the default
//   portable  libmvec's SSE variants (two lanes per call), which every x86-64 CPU runs: the
//             kernels reports were made with before the wide ones, and the ones to use when a
//             report is compared with one made on another machine
//   scalar    one std:: call per entry: builds without libmvec (other architectures)
//
// The environment variable CTRLBENCH_MATH=portable|native picks one; anything else is refused by
// the command line (environment_problem()) before it runs anything. The variants of one function
// round differently (a few ulp), so the bytes of a report depend on the set; its metrics agree
// to 1e-9 relative (docs/reproducibility.md). Every kernel is lane-independent: an entry's value
// depends on that entry alone, never on its neighbours in a call, so a run's numbers do not
// depend on how its values were grouped into calls. The report's provenance names the set
// (description()).
#pragma once

#include <atomic>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace ctrlbench::math_kernels {

/// kNative names the widest set the CPU has; a table's own set is one of the others.
enum class KernelSet { kScalar, kPortable, kAvx2, kNative };

/// out[i] = f(in[i]) for i < n; in and out may alias.
using ArrayFunction = void (*)(const double* in, double* out, std::ptrdiff_t n);

struct KernelTable {
  ArrayFunction exp;
  ArrayFunction log;
  ArrayFunction tanh;
  ArrayFunction sin;
  ArrayFunction cos;
  KernelSet set;
  int lanes;                     ///< entries per kernel call
  std::string_view description;  ///< as the provenance records it
};

namespace detail {
extern std::atomic<const KernelTable*> active_table;
const KernelTable& initialize();
}  // namespace detail

/// The process's kernels (chosen on the first call from CTRLBENCH_MATH and the CPU).
inline const KernelTable& active() {
  const KernelTable* table = detail::active_table.load(std::memory_order_acquire);
  if (table == nullptr) [[unlikely]]
    return detail::initialize();
  return *table;
}

/// What the provenance records, for example "libmvec AVX2 (4 lanes)".
inline std::string description() { return std::string(active().description); }

/// "" when CTRLBENCH_MATH is unset or valid; otherwise what is wrong with it (the process then
/// uses the portable kernels, and the command line refuses to run).
std::string environment_problem();

/// The set `native` means on this CPU and build.
KernelSet native_set();

/// Every set this CPU and build can run (scalar always), for tests that compare them.
std::vector<KernelSet> available_sets();

/// \brief Makes `set` the process's kernels, for tests and benchmarks that compare sets. Call it
/// before any run starts and from one thread: a run must see one set throughout. Returns false
/// (and changes nothing) when this CPU or build has no such set.
bool select(KernelSet set);

}  // namespace ctrlbench::math_kernels
