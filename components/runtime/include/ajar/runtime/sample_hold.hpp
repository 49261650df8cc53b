// The value of an input as of a sim time: the newest sample stamped strictly before it.
//
// Why strictly before: in a lockstep run (ajar/sim/lockstep_barrier.hpp) the world publishes all
// samples of a step in one half step, and a component reading two topics gets them in no defined
// order (one may come over data sharing, the other over UDP, each on its own Fast DDS thread). A
// callback of topic A that used "the latest B" would see B of this step in one run and of the
// step before in another, and the run would change with the machine's load (issue 10: the arm's
// gripper width, the F/T sensor's orientation and the tactile finger distance did). Every sample
// stamped before the current step has been taken before the world stepped, so "newest stamped
// before t" is the same in every run. On hardware it costs at most one sample period of age.
//
// Not thread-safe: the owner guards it with the mutex that guards the rest of its inputs.
#pragma once

#include <array>
#include <cstddef>

#include "ajar/runtime/time.hpp"

namespace ajar::runtime {

template <typename T, std::size_t N = 4>
class SampleHold {
  static_assert(N >= 2, "a hold of one sample cannot answer 'before t' while a sample at t is in it");

 public:
  /// Keeps `value` stamped `stamp`; the oldest of N goes. Samples come in stamp order (per writer).
  void put(Time stamp, const T& value) {
    head_ = (head_ + 1) % N;
    slots_[head_] = Slot{stamp, value};
    if (size_ < N) ++size_;
  }

  /// The newest sample stamped strictly before `t`, or nullptr if none is held.
  const T* before(Time t) const { return newest(t, false); }

  /// The newest sample stamped at or before `t`: only for a `t` whose step has ended (say, the
  /// stamp of a frame exposed a period ago), when every such sample has been taken.
  const T* at_or_before(Time t) const { return newest(t, true); }

  const T* latest() const { return size_ == 0 ? nullptr : &slots_[head_].value; }
  bool empty() const { return size_ == 0; }
  void clear() { size_ = 0; }

 private:
  const T* newest(Time t, bool inclusive) const {
    for (std::size_t i = 0; i < size_; ++i) {
      const Slot& s = slots_[(head_ + N - i) % N];
      if (s.stamp < t || (inclusive && s.stamp == t)) return &s.value;
    }
    return nullptr;
  }

  struct Slot {
    Time stamp{};
    T value{};
  };
  std::array<Slot, N> slots_{};
  std::size_t head_ = N - 1;
  std::size_t size_ = 0;
};

}  // namespace ajar::runtime
