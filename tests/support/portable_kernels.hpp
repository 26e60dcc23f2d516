// The math kernels a committed result was made with (docs/reproducibility.md): the portable
// ones. A test that makes such a result again selects them for its duration, whatever this CPU
// offers, because an optimizer's path carries the last bits of every rounding along. And a guard
// for the tests that compare kernel sets.
#pragma once

#include "core/math/math_kernels.hpp"

namespace ctrlbench::test {

class PortableKernels {
 public:
  PortableKernels() {
    if (!math_kernels::select(math_kernels::KernelSet::kPortable)) {
      math_kernels::select(math_kernels::KernelSet::kScalar);  // a build without libmvec
    }
  }
  ~PortableKernels() { math_kernels::select(math_kernels::KernelSet::kNative); }
  PortableKernels(const PortableKernels&) = delete;
  PortableKernels& operator=(const PortableKernels&) = delete;
};

/// Selects the native kernels again when a test that chose others ends.
struct KernelsRestored {
  KernelsRestored() = default;
  ~KernelsRestored() { math_kernels::select(math_kernels::KernelSet::kNative); }
  KernelsRestored(const KernelsRestored&) = delete;
  KernelsRestored& operator=(const KernelsRestored&) = delete;
};

}  // namespace ctrlbench::test
