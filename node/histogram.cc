#include "node/histogram.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace davil {

LogHistogram::LogHistogram(double lo, double hi, double rel) : lo_(lo) {
  if (!(lo > 0.0) || !(hi > lo) || !(rel > 0.0))
    throw std::invalid_argument("LogHistogram: need 0 < lo < hi and rel > 0");
  step_ = std::log1p(rel);
  log_lo_ = std::log(lo);
  inv_log_step_ = 1.0 / step_;
  counts_.assign(size_t(std::ceil((std::log(hi) - log_lo_) * inv_log_step_)) + 1, 0);
}

void LogHistogram::add(double v) {
  if (std::isnan(v)) return;
  size_t i = 0;
  if (v > lo_) {
    double b = (std::log(v) - log_lo_) * inv_log_step_;
    i = b >= double(counts_.size() - 1) ? counts_.size() - 1 : size_t(b);
  }
  ++counts_[i];
  if (n_ == 0 || v > max_) max_ = v;
  if (n_ == 0 || v < min_) min_ = v;
  ++n_;
}

double LogHistogram::percentile(double q) const {
  if (n_ == 0) return 0.0;
  // The same rank SampleStats picks: round(q·(n−1)), 0-based.
  uint64_t k = std::min<uint64_t>(n_ - 1, uint64_t(std::clamp(q, 0.0, 1.0) * double(n_ - 1) + 0.5));
  uint64_t seen = 0;
  for (size_t i = 0; i < counts_.size(); ++i) {
    seen += counts_[i];
    if (seen > k) {
      if (i + 1 == counts_.size()) return max_;  // the overflow bucket has no upper edge
      double edge = std::exp(log_lo_ + double(i + 1) * step_);
      return std::clamp(edge, min_, max_);
    }
  }
  return max_;
}

void LogHistogram::clear() {
  std::fill(counts_.begin(), counts_.end(), 0);
  n_ = 0;
}

}  // namespace davil
