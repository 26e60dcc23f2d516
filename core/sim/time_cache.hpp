// The last two values of a function of time alone, keyed by the exact time. A fixed-step RK4 step
// evaluates the right-hand side at t, t + h/2 (twice) and t + h, and the next step starts at
// t + h again: half of those evaluations repeat a time already seen. The reference trajectory and
// a state-independent disturbance are such functions, and cost transcendental calls per joint.
#pragma once

#include <array>
#include <cmath>

namespace ctrlbench {

template <typename Value>
class TimeCache {
 public:
  /// Both slots start as copies of `prototype` (sized buffers: get() never allocates).
  explicit TimeCache(const Value& prototype) : values_{prototype, prototype} {}

  /// The value at t: a cached one if t is one of the last two times asked for, else
  /// fill(t, slot) into the slot filled longer ago.
  template <typename Fill>
  const Value& get(double t, Fill&& fill) {
    if (times_[0] == t) return values_[0];
    if (times_[1] == t) return values_[1];
    const std::size_t slot = next_;  // round robin: the slot filled longer ago
    next_ ^= 1U;
    fill(t, values_[slot]);
    times_[slot] = t;
    return values_[slot];
  }

 private:
  std::array<Value, 2> values_;
  std::array<double, 2> times_{NAN, NAN};  // NaN equals nothing: both slots start empty
  std::size_t next_ = 0;
};

}  // namespace ctrlbench
