// Elementwise exp, log, tanh, sin and cos over short arrays: two entries per call through glibc's
// libmvec (the SSE variants of the x86-64 vector function ABI, within 4 ulp, about half the time
// of two scalar calls) where the build found it, one std:: call per entry elsewhere. An odd last
// entry goes through the same two-lane kernel (duplicated), so an entry's value never depends on
// its position. The arrays may alias. These are the portable kernels of core/math/math_kernels.hpp,
// inline: a law's few values per call are latency-bound, and there the wide variants gain less
// than a call through the kernel table costs (benchmarks/README.md, Performance III).
#pragma once

#include <cmath>

#include <Eigen/Core>

#if CTRLBENCH_HAS_LIBMVEC
#include <emmintrin.h>

// libmvec's two-lane entry points: their (reserved) names are the vector function ABI's.
// NOLINTBEGIN(bugprone-reserved-identifier)
extern "C" {
__m128d _ZGVbN2v_exp(__m128d x);
__m128d _ZGVbN2v_log(__m128d x);
__m128d _ZGVbN2v_tanh(__m128d x);
__m128d _ZGVbN2v_sin(__m128d x);
__m128d _ZGVbN2v_cos(__m128d x);
}
// NOLINTEND(bugprone-reserved-identifier)
#endif

namespace ctrlbench::vector_math {

/// From this |x| on, tanh(x) is +-1 in double precision.
inline constexpr double kTanhSaturation = 20.0;

#if CTRLBENCH_HAS_LIBMVEC
namespace detail {

template <__m128d (*Kernel)(__m128d)>
inline void each(const double* in, double* out, Eigen::Index n) {
  Eigen::Index i = 0;
  for (; i + 1 < n; i += 2) _mm_storeu_pd(out + i, Kernel(_mm_loadu_pd(in + i)));
  if (i < n) out[i] = _mm_cvtsd_f64(Kernel(_mm_set1_pd(in[i])));
}

}  // namespace detail

inline void exp_each(const double* in, double* out, Eigen::Index n) {
  detail::each<_ZGVbN2v_exp>(in, out, n);
}
inline void log_each(const double* in, double* out, Eigen::Index n) {
  detail::each<_ZGVbN2v_log>(in, out, n);
}
inline void tanh_each(const double* in, double* out, Eigen::Index n) {
  // A pair whose entries both have |x| >= 20 skips the call: there the kernel returns exactly
  // +-1 (tanh(20) = 1 - 8.5e-18 rounds to 1; checked for every 2^22-th double from 20 up, and
  // +-inf), so the values, and every result derived from them, stay bit for bit the same.
  Eigen::Index i = 0;
  for (; i + 1 < n; i += 2) {
    if (std::abs(in[i]) >= kTanhSaturation && std::abs(in[i + 1]) >= kTanhSaturation) {
      out[i] = std::copysign(1.0, in[i]);
      out[i + 1] = std::copysign(1.0, in[i + 1]);
    } else {
      _mm_storeu_pd(out + i, _ZGVbN2v_tanh(_mm_loadu_pd(in + i)));
    }
  }
  if (i < n) detail::each<_ZGVbN2v_tanh>(in + i, out + i, 1);
}
inline void sin_each(const double* in, double* out, Eigen::Index n) {
  detail::each<_ZGVbN2v_sin>(in, out, n);
}
inline void cos_each(const double* in, double* out, Eigen::Index n) {
  detail::each<_ZGVbN2v_cos>(in, out, n);
}
#else
inline void exp_each(const double* in, double* out, Eigen::Index n) {
  for (Eigen::Index i = 0; i < n; ++i) out[i] = std::exp(in[i]);
}
inline void log_each(const double* in, double* out, Eigen::Index n) {
  for (Eigen::Index i = 0; i < n; ++i) out[i] = std::log(in[i]);
}
inline void tanh_each(const double* in, double* out, Eigen::Index n) {
  for (Eigen::Index i = 0; i < n; ++i) out[i] = std::tanh(in[i]);
}
inline void sin_each(const double* in, double* out, Eigen::Index n) {
  for (Eigen::Index i = 0; i < n; ++i) out[i] = std::sin(in[i]);
}
inline void cos_each(const double* in, double* out, Eigen::Index n) {
  for (Eigen::Index i = 0; i < n; ++i) out[i] = std::cos(in[i]);
}
#endif

}  // namespace ctrlbench::vector_math
