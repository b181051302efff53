#include "node/stats.h"

#include <algorithm>

namespace davil {

SampleStats::SampleStats(size_t capacity) : buf_(capacity) {}

void SampleStats::add(double v) {
  if (n_ < buf_.size()) buf_[n_++] = v;
}

double SampleStats::percentile(double q) const {
  if (n_ == 0) return 0.0;
  std::vector<double> s(buf_.begin(), buf_.begin() + n_);
  size_t k = std::min(n_ - 1, size_t(q * double(n_ - 1) + 0.5));
  std::nth_element(s.begin(), s.begin() + k, s.end());
  return s[k];
}

double SampleStats::max() const {
  return n_ == 0 ? 0.0 : *std::max_element(buf_.begin(), buf_.begin() + n_);
}

}  // namespace davil
