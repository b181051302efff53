// Percentiles of an unbounded stream (a whole run's latencies), in constant memory: counts in
// logarithmic buckets, so a quantile is known to within the bucket's relative width. Used where a
// sample buffer would fill (a SampleStats holds a fixed number of samples, 100,000 by default:
// 100 s at 1 kHz) or would have to be large enough to need locking into RAM.
#pragma once
#include <cstdint>
#include <vector>

namespace davil {

class LogHistogram {
 public:
  // Buckets cover [lo, hi) with edges lo·(1+rel)^i; values below lo count in the first bucket,
  // values at or above hi in the last. Defaults: 0.1 µs to 100 s at 1 %, about 2,100 buckets.
  explicit LogHistogram(double lo = 0.1, double hi = 1e8, double rel = 0.01);
  void add(double v);  // no allocation; NaN is ignored
  uint64_t count() const { return n_; }
  // q in [0, 1]: the upper edge of the bucket holding the rank-q sample (never below the true
  // value, at most rel above it inside [lo, hi)), clipped to the exact max; 0 when empty.
  double percentile(double q) const;
  double max() const { return n_ ? max_ : 0.0; }
  double min() const { return n_ ? min_ : 0.0; }
  void clear();

 private:
  double lo_, log_lo_, inv_log_step_, step_;
  std::vector<uint64_t> counts_;
  uint64_t n_ = 0;
  double max_ = 0.0, min_ = 0.0;
};

}  // namespace davil
