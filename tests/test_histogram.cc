// The whole-run latency histogram: its percentiles bracket the exact ones within the bucket width,
// it keeps counting where a sample buffer stops, and out-of-range values do not corrupt it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "node/histogram.h"
#include "node/stats.h"

namespace davil {
namespace {

TEST(LogHistogram, PercentilesWithinOneBucketOfExact) {
  // Latency-like: a log-normal body around 200 µs and a sparse tail to 5 ms.
  std::mt19937_64 rng(7);
  std::lognormal_distribution<double> body(std::log(200.0), 0.4);
  std::uniform_real_distribution<double> tail(1000.0, 5000.0);
  const int n = 200000;
  SampleStats exact(n);
  LogHistogram h;
  for (int i = 0; i < n; ++i) {
    double v = i % 500 == 0 ? tail(rng) : body(rng);
    exact.add(v);
    h.add(v);
  }
  ASSERT_EQ(h.count(), uint64_t(n));
  for (double q : {0.0, 0.01, 0.5, 0.9, 0.99, 0.999, 1.0}) {
    double e = exact.percentile(q), a = h.percentile(q);
    EXPECT_GE(a, e) << "q=" << q;               // the bucket's upper edge
    EXPECT_LE(a, e * 1.01 + 1e-12) << "q=" << q;  // 1 % buckets
  }
  EXPECT_DOUBLE_EQ(h.max(), exact.max());
  EXPECT_DOUBLE_EQ(h.percentile(1.0), exact.max());
}

TEST(LogHistogram, CountsBeyondAnySampleBuffer) {
  // 3 million samples (50 minutes at 1 kHz): SampleStats{2000000} would have stopped counting;
  // the late, slow half of this run must show in the median.
  LogHistogram h;
  for (int i = 0; i < 1500000; ++i) h.add(100.0);
  for (int i = 0; i < 1500001; ++i) h.add(900.0);
  EXPECT_EQ(h.count(), 3000001u);
  EXPECT_NEAR(h.percentile(0.5), 900.0, 9.0);
  EXPECT_NEAR(h.percentile(0.25), 100.0, 1.0);
}

TEST(LogHistogram, OutOfRangeAndNanValues) {
  LogHistogram h(1.0, 1000.0, 0.05);
  h.add(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(h.count(), 0u);
  EXPECT_EQ(h.percentile(0.5), 0.0);
  h.add(0.0);    // below lo: the first bucket
  h.add(-3.0);   // a clock stepping back must not index out of range
  h.add(1e12);   // beyond hi: the overflow bucket, reported as the exact max
  h.add(std::numeric_limits<double>::infinity());
  EXPECT_EQ(h.count(), 4u);
  EXPECT_EQ(h.min(), -3.0);
  EXPECT_LE(h.percentile(0.0), 1.06);
  EXPECT_EQ(h.percentile(1.0), std::numeric_limits<double>::infinity());
  h.clear();
  EXPECT_EQ(h.count(), 0u);
  h.add(10.0);
  EXPECT_NEAR(h.percentile(0.5), 10.0, 0.5);
  EXPECT_EQ(h.max(), 10.0);
}

TEST(LogHistogram, BadRangeRefused) {
  EXPECT_THROW(LogHistogram(0.0, 10.0, 0.01), std::invalid_argument);
  EXPECT_THROW(LogHistogram(10.0, 1.0, 0.01), std::invalid_argument);
  EXPECT_THROW(LogHistogram(1.0, 10.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace davil
