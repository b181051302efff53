// Percentiles of a stream of samples (loop periods, latencies), kept in a fixed buffer so that
// recording on the 1 kHz path never allocates.
#pragma once
#include <cstddef>
#include <vector>

namespace davil {

class SampleStats {
 public:
  explicit SampleStats(size_t capacity = 100000);
  void add(double v);  // ignored once the buffer is full
  size_t count() const { return n_; }
  // q in [0, 1]; 0 when empty. Sorts a copy: call off the hot path.
  double percentile(double q) const;
  double max() const;
  void clear() { n_ = 0; }

 private:
  std::vector<double> buf_;
  size_t n_ = 0;
};

}  // namespace davil
