#include "uavbench/eval/report/report_statistics.hpp"

#include <gtest/gtest.h>

namespace uavbench::report {
namespace {

TEST(ReportStatisticsTest, MeanAndSampleStandardDeviationSkipUnmeasuredValues) {
  // Values 1, 2, 6: mean 3, sample variance ((4 + 1 + 9) / 2) = 7.
  const Summary s = summarise({1.0, std::nan(""), 2.0, 6.0});
  EXPECT_EQ(s.n, 3);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(7.0));
  EXPECT_EQ(plus_minus(s, 2), "3.00 ± 2.65");
}

// Three returns whose spread differs in the last bit between fused and
// separate multiply-adds: the committed tables must not depend on whether
// the compiler targeted a CPU with FMA. The standard deviation is the fused
// one on every build (this test's file is compiled with the project's flags,
// -march=native or not, and the values are written out).
TEST(ReportStatisticsTest, TheStandardDeviationIsTheSameOnEveryCpu) {
  const Summary s = summarise({-29.188000000000002, -29.3413, -29.611000000000001});
  EXPECT_EQ(s.std, 0.21415258578873075);  // fused: std::fma(d, d, sum)
  EXPECT_NE(s.std, 0.21415258578873073);  // what separate roundings give
}

TEST(ReportStatisticsTest, OneSeedHasNoSpreadAndNothingMeasuredIsADash) {
  EXPECT_EQ(plus_minus(summarise({-28.768}), 3), "-28.768");
  EXPECT_EQ(plus_minus(summarise({std::nan("")}), 3), "–");
  EXPECT_EQ(plus_minus(summarise({}), 3), "–");
}

TEST(ReportStatisticsTest, AMeanOverFewerSeedsThanCellsSaysHowMany) {
  EXPECT_EQ(plus_minus_of(summarise({1.0, std::nan(""), 3.0}), 3, 1), "2.0 ± 1.4 (2 of 3)");
  EXPECT_EQ(plus_minus_of(summarise({1.0, 3.0}), 2, 1), "2.0 ± 1.4");
  EXPECT_EQ(plus_minus_of(summarise({std::nan(""), std::nan("")}), 2, 1), "–");
}

TEST(ReportStatisticsTest, MedianSkipsUnmeasuredValuesAndAveragesTheMiddlePair) {
  EXPECT_DOUBLE_EQ(median({5.0, std::nan(""), 1.0, 3.0}), 3.0);
  EXPECT_DOUBLE_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_TRUE(std::isnan(median({std::nan("")})));
  EXPECT_TRUE(std::isnan(median({})));
}

}  // namespace
}  // namespace uavbench::report
