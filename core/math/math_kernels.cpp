#include "core/math/math_kernels.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>

#include "core/math/vector_math.hpp"

#if CTRLBENCH_HAS_LIBMVEC
#include <immintrin.h>

// libmvec's AVX2 entry points (four lanes; core/math/vector_math.hpp declares the two-lane SSE
// ones): their (reserved) names are the x86-64 vector function ABI's. They are called only from
// functions compiled for AVX2 (below), on a CPU that has it. (The AVX-512 variants, eight lanes,
// measured no faster on the lanes' angles: benchmarks/README.md.)
// NOLINTBEGIN(bugprone-reserved-identifier)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
extern "C" {
__m256d _ZGVdN4v_exp(__m256d x);
__m256d _ZGVdN4v_log(__m256d x);
__m256d _ZGVdN4v_tanh(__m256d x);
__m256d _ZGVdN4v_sin(__m256d x);
__m256d _ZGVdN4v_cos(__m256d x);
}
#pragma GCC diagnostic pop
// NOLINTEND(bugprone-reserved-identifier)
#endif

namespace ctrlbench::math_kernels {
namespace detail {
std::atomic<const KernelTable*> active_table{nullptr};
}  // namespace detail

namespace {

/// From this |x| on, every tanh kernel returns exactly +-1 (tests/core/math/test_math_kernels.cpp
/// checks it for each set), so a call whose entries all lie there is skipped without changing a
/// bit.
using vector_math::kTanhSaturation;

template <double (*F)(double)>
void scalar_each(const double* in, double* out, std::ptrdiff_t n) {
  for (std::ptrdiff_t i = 0; i < n; ++i) out[i] = F(in[i]);
}

double scalar_exp(double x) { return std::exp(x); }
double scalar_log(double x) { return std::log(x); }
double scalar_tanh(double x) { return std::tanh(x); }
double scalar_sin(double x) { return std::sin(x); }
double scalar_cos(double x) { return std::cos(x); }

constexpr KernelTable kScalarTable{&scalar_each<scalar_exp>,
                                   &scalar_each<scalar_log>,
                                   &scalar_each<scalar_tanh>,
                                   &scalar_each<scalar_sin>,
                                   &scalar_each<scalar_cos>,
                                   KernelSet::kScalar,
                                   1,
                                   "libm scalar (1 lane)"};

#if CTRLBENCH_HAS_LIBMVEC

// The portable kernels are vector_math's, inline there for the laws (core/math/vector_math.hpp).
void portable_exp(const double* in, double* out, std::ptrdiff_t n) {
  vector_math::exp_each(in, out, n);
}
void portable_log(const double* in, double* out, std::ptrdiff_t n) {
  vector_math::log_each(in, out, n);
}
void portable_tanh(const double* in, double* out, std::ptrdiff_t n) {
  vector_math::tanh_each(in, out, n);
}
void portable_sin(const double* in, double* out, std::ptrdiff_t n) {
  vector_math::sin_each(in, out, n);
}
void portable_cos(const double* in, double* out, std::ptrdiff_t n) {
  vector_math::cos_each(in, out, n);
}

constexpr KernelTable kPortableTable{&portable_exp,
                                     &portable_log,
                                     &portable_tanh,
                                     &portable_sin,
                                     &portable_cos,
                                     KernelSet::kPortable,
                                     2,
                                     "libmvec SSE (2 lanes), portable"};

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

/// One call of `count` (1 to 4) entries; the empty lanes repeat an entry. Loaded and stored in
/// halves of plain moves: masked moves do not forward to or from the scalar stores and loads of
/// the caller around them, and would stall each call.
template <__m256d (*Kernel)(__m256d)>
[[gnu::target("avx2,fma")]] inline void avx2_partial(const double* in, double* out,
                                                     std::ptrdiff_t count) {
  const __m128d low = count >= 2 ? _mm_loadu_pd(in) : _mm_set1_pd(in[0]);
  const __m128d high = count == 4 ? _mm_loadu_pd(in + 2) : (count == 3 ? _mm_set1_pd(in[2]) : low);
  const __m256d y = Kernel(_mm256_set_m128d(high, low));
  const __m128d y_low = _mm256_castpd256_pd128(y);
  if (count >= 2) {
    _mm_storeu_pd(out, y_low);
  } else {
    _mm_store_sd(out, y_low);
  }
  if (count == 4) _mm_storeu_pd(out + 2, _mm256_extractf128_pd(y, 1));
  if (count == 3) _mm_store_sd(out + 2, _mm256_extractf128_pd(y, 1));
}

template <__m256d (*Kernel)(__m256d)>
[[gnu::target("avx2,fma")]] void avx2_each(const double* in, double* out, std::ptrdiff_t n) {
  if (n <= 4) [[likely]] {
    if (n > 0) avx2_partial<Kernel>(in, out, n);
    return;
  }
  std::ptrdiff_t i = 0;
  for (; i + 3 < n; i += 4) _mm256_storeu_pd(out + i, Kernel(_mm256_loadu_pd(in + i)));
  if (i < n) avx2_partial<Kernel>(in + i, out + i, n - i);
}

[[gnu::target("avx2,fma")]] void avx2_tanh(const double* in, double* out, std::ptrdiff_t n) {
  for (std::ptrdiff_t i = 0; i < n; i += 4) {
    const std::ptrdiff_t count = std::min<std::ptrdiff_t>(4, n - i);
    bool saturated = true;
    for (std::ptrdiff_t k = 0; k < count; ++k) saturated &= std::abs(in[i + k]) >= kTanhSaturation;
    if (saturated) {
      for (std::ptrdiff_t k = 0; k < count; ++k) out[i + k] = std::copysign(1.0, in[i + k]);
    } else {
      avx2_partial<_ZGVdN4v_tanh>(in + i, out + i, count);
    }
  }
}

#pragma GCC diagnostic pop

constexpr KernelTable kAvx2Table{
    &avx2_each<_ZGVdN4v_exp>, &avx2_each<_ZGVdN4v_log>, &avx2_tanh, &avx2_each<_ZGVdN4v_sin>,
    &avx2_each<_ZGVdN4v_cos>, KernelSet::kAvx2,         4,          "libmvec AVX2 (4 lanes)"};

bool cpu_has_avx2() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") != 0 && __builtin_cpu_supports("fma") != 0;
}

const KernelTable& table_of(KernelSet set) {
  switch (set) {
    case KernelSet::kScalar:
      return kScalarTable;
    case KernelSet::kPortable:
      return kPortableTable;
    case KernelSet::kAvx2:
    case KernelSet::kNative:
      return cpu_has_avx2() ? kAvx2Table : kPortableTable;
  }
  return kPortableTable;
}

#else

const KernelTable& table_of(KernelSet) { return kScalarTable; }

#endif

/// CTRLBENCH_MATH as read, or nullptr when unset.
const char* environment_value() {
  return std::getenv("CTRLBENCH_MATH");
}  // NOLINT(concurrency-mt-unsafe)

/// The values CTRLBENCH_MATH may take, and the sets they name.
struct NamedSet {
  std::string_view name;
  KernelSet set;
};
constexpr NamedSet kEnvironmentNames[] = {{"portable", KernelSet::kPortable},
                                          {"native", KernelSet::kNative}};

/// The set CTRLBENCH_MATH names, native when it is unset, none when it names none.
std::optional<KernelSet> environment_set() {
  const char* value = environment_value();
  if (value == nullptr) return KernelSet::kNative;
  for (const NamedSet& named : kEnvironmentNames) {
    if (named.name == value) return named.set;
  }
  return std::nullopt;
}

}  // namespace

namespace detail {

const KernelTable& initialize() {
  // A value that names no set gets the portable kernels; the command line refuses it
  // (environment_problem()).
  const KernelTable* chosen = &table_of(environment_set().value_or(KernelSet::kPortable));
  const KernelTable* expected = nullptr;
  // Two threads that race here choose the same table; the first store wins.
  if (!active_table.compare_exchange_strong(expected, chosen, std::memory_order_acq_rel)) {
    return *expected;
  }
  return *chosen;
}

}  // namespace detail

std::string environment_problem() {
  if (environment_set()) return "";
  std::string allowed;
  for (const NamedSet& named : kEnvironmentNames) {
    allowed += (allowed.empty() ? "" : ", ") + std::string(named.name);
  }
  return "CTRLBENCH_MATH=" + std::string(environment_value()) +
         ": not a set of math kernels; allowed: " + allowed + " (or unset, which is native)";
}

KernelSet native_set() { return table_of(KernelSet::kNative).set; }

std::vector<KernelSet> available_sets() {
  std::vector<KernelSet> sets;
  for (const KernelSet set : {KernelSet::kScalar, KernelSet::kPortable, KernelSet::kAvx2}) {
    if (table_of(set).set == set) sets.push_back(set);
  }
  return sets;
}

bool select(KernelSet set) {
  const KernelTable& table = table_of(set == KernelSet::kNative ? native_set() : set);
  if (set != KernelSet::kNative && table.set != set) return false;
  detail::active_table.store(&table, std::memory_order_release);
  return true;
}

}  // namespace ctrlbench::math_kernels
