#include "ajar/ft_sensor/filters.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace ajar::ft_sensor {

namespace {
std::size_t checked_window(std::size_t window, const char* what) {
  if (window == 0) throw std::invalid_argument(std::string(what) + " window must be at least 1");
  return window;
}

double middle(const double* sorted, std::size_t n) {
  return (n & 1u) ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
}

// lo, hi <- min, max of the 6 axes side by side. Without branches: the data are noise, so a
// branch would be mispredicted half the time.
inline void compare_exchange(Vector6& lo, Vector6& hi) {
#if defined(__SSE2__)
  for (std::size_t a = 0; a < 6; a += 2) {
    const __m128d x = _mm_loadu_pd(&lo[a]);
    const __m128d y = _mm_loadu_pd(&hi[a]);
    _mm_storeu_pd(&lo[a], _mm_min_pd(x, y));
    _mm_storeu_pd(&hi[a], _mm_max_pd(x, y));
  }
#else
  for (std::size_t a = 0; a < 6; ++a) {
    const double x = lo[a], y = hi[a];
    lo[a] = y < x ? y : x;
    hi[a] = y < x ? x : y;
  }
#endif
}

// Odd-even transposition sort: N rounds of compare-exchange between neighbours sort any N values.
// N is a template argument so the network unrolls completely.
template <std::size_t N>
void sort_network(Vector6* v) {
  for (std::size_t round = 0; round < N; ++round) {
    for (std::size_t i = round & 1u; i + 1 < N; i += 2) compare_exchange(v[i], v[i + 1]);
  }
}

template <std::size_t... N>
void sort_network_n(Vector6* v, std::size_t n, std::index_sequence<N...>) {
  // Dispatches the runtime count (window, or fewer during start-up) to its unrolled network.
  // (void): the fold is evaluated for its side effect and short-circuit, not its value.
  (void)((n == N + 1 ? (sort_network<N + 1>(v), true) : false) || ...);
}
}  // namespace

SlidingMedian::SlidingMedian(std::size_t window)
    : ring_(checked_window(window, "median")), sorted_(window) {}

void SlidingMedian::reset() {
  head_ = 0;
  count_ = 0;
}

double SlidingMedian::push(double value) {
  const std::size_t w = ring_.size();
  if (count_ < w) {
    // Filling: insertion into the sorted prefix.
    std::size_t i = count_;
    while (i > 0 && sorted_[i - 1] > value) {
      sorted_[i] = sorted_[i - 1];
      --i;
    }
    sorted_[i] = value;
    ring_[head_] = value;
    ++count_;
  } else {
    // Full: replace the oldest value in place and move it to its sorted position.
    const double old = ring_[head_];
    ring_[head_] = value;
    std::size_t i = 0;
    while (sorted_[i] != old) ++i;  // present by construction (finite inputs)
    if (value > old) {
      while (i + 1 < w && sorted_[i + 1] < value) {
        sorted_[i] = sorted_[i + 1];
        ++i;
      }
    } else {
      while (i > 0 && sorted_[i - 1] > value) {
        sorted_[i] = sorted_[i - 1];
        --i;
      }
    }
    sorted_[i] = value;
  }
  head_ = head_ + 1 == w ? 0 : head_ + 1;
  return middle(sorted_.data(), count_);
}

WrenchFilter::WrenchFilter(std::size_t median_window, std::size_t average_window)
    : median_window_(checked_window(median_window, "median")),
      average_window_(checked_window(average_window, "moving average")),
      average_ring_(average_window) {
  if (median_window_ <= kNetworkMedianMax) {
    median_ring_.resize(median_window_);
  } else {
    sliding_.assign(6, SlidingMedian(median_window_));
  }
}

void WrenchFilter::reset() {
  median_head_ = median_count_ = 0;
  for (auto& s : sliding_) s.reset();
  average_head_ = average_count_ = 0;
  sum_.fill(0.0);
  samples_ = 0;
}

Vector6 WrenchFilter::push(const Vector6& raw) {
  if (samples_ < span()) ++samples_;
  return average(sliding_.empty() ? median_network(raw) : median_sliding(raw));
}

Vector6 WrenchFilter::median_network(const Vector6& raw) {
  median_ring_[median_head_] = raw;
  median_head_ = median_head_ + 1 == median_window_ ? 0 : median_head_ + 1;
  if (median_count_ < median_window_) ++median_count_;
  const std::size_t n = median_count_;  // order in the window does not matter for the median

  std::array<Vector6, kNetworkMedianMax> v;
  for (std::size_t k = 0; k < n; ++k) v[k] = median_ring_[k];
  sort_network_n(v.data(), n, std::make_index_sequence<kNetworkMedianMax>{});
  Vector6 out;
  if (n & 1u) {
    out = v[n / 2];
  } else {
    for (std::size_t a = 0; a < 6; ++a) out[a] = 0.5 * (v[n / 2 - 1][a] + v[n / 2][a]);
  }
  return out;
}

Vector6 WrenchFilter::median_sliding(const Vector6& raw) {
  Vector6 out;
  for (std::size_t a = 0; a < 6; ++a) out[a] = sliding_[a].push(raw[a]);
  return out;
}

Vector6 WrenchFilter::average(const Vector6& value) {
  Vector6& slot = average_ring_[average_head_];
  if (average_count_ < average_window_) {
    ++average_count_;
  } else {
    for (std::size_t a = 0; a < 6; ++a) sum_[a] -= slot[a];
  }
  slot = value;
  for (std::size_t a = 0; a < 6; ++a) sum_[a] += value[a];
  average_head_ = average_head_ + 1 == average_window_ ? 0 : average_head_ + 1;
  if (average_head_ == 0) {
    // Exact sum once per window (one add per sample on average): the -= / += rounding does not
    // accumulate over hours at 1 kHz.
    Vector6 exact{};
    for (std::size_t k = 0; k < average_count_; ++k) {
      for (std::size_t a = 0; a < 6; ++a) exact[a] += average_ring_[k][a];
    }
    sum_ = exact;
  }
  const double inv = 1.0 / static_cast<double>(average_count_);
  Vector6 out;
  for (std::size_t a = 0; a < 6; ++a) out[a] = sum_[a] * inv;
  return out;
}

}  // namespace ajar::ft_sensor
