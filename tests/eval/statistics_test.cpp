#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <groundhog/eval/statistics.h>

namespace groundhog::eval {
namespace {

using testing::HasSubstr;

// |actual - expected| within `relative` of |expected|.
void expect_relative(double actual, double expected, double relative) {
  EXPECT_NEAR(actual, expected, relative * std::abs(expected)) << "expected " << expected;
}

// The R example of wilcox.test's help page (x and y of a paired design, 9 pairs).
const std::vector<double> kRx = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
const std::vector<double> kRy = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};

// Differences d as pairs (d, 0).
TestResult signed_rank_of(const std::vector<double>& d, WilcoxonMethod method = WilcoxonMethod::kAuto) {
  const std::vector<double> zeros(d.size(), 0.0);
  return wilcoxon_signed_rank(d, zeros, method);
}

// The two-sided exact p by trying all 2^n signs of the ranks: the definition, independent of the counting.
double enumerated_p(const std::vector<double>& ranks, double w_plus) {
  const std::size_t n = ranks.size();
  double below = 0.0;
  double above = 0.0;
  for (std::size_t pattern = 0; pattern < (std::size_t{1} << n); ++pattern) {
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) sum += (pattern >> i & 1) ? ranks[i] : 0.0;
    below += sum <= w_plus + 1e-9;
    above += sum >= w_plus - 1e-9;
  }
  return std::min(1.0, 2.0 * std::min(below, above) / static_cast<double>(std::size_t{1} << n));
}

// With one degree of freedom, t is Cauchy: 1/2 + atan(t) / pi.
TEST(StudentT, CdfOfOneDofIsCauchy) {
  for (const double t : {-30.0, -2.0, -0.1, 0.0, 0.5, 1.0, 7.0, 1e6}) {
    expect_relative(student_t_cdf(t, 1.0), 0.5 + std::atan(t) / std::numbers::pi, 1e-13);
  }
}

// With two, 1/2 + t / (2 sqrt(2 + t^2)).
TEST(StudentT, CdfOfTwoDofHasClosedForm) {
  for (const double t : {-12.0, -1.0, 0.25, 3.0, 40.0}) {
    expect_relative(student_t_cdf(t, 2.0), 0.5 + t / (2.0 * std::sqrt(2.0 + t * t)), 1e-13);
  }
}

// Against 40-digit values of I_x(dof/2, 1/2), whole and fractional dof, far tails included.
TEST(StudentT, CdfMatchesReferenceValues) {
  expect_relative(student_t_cdf(2.0, 3.0), 0.930337015720578412, 1e-13);
  expect_relative(student_t_cdf(-1.5, 7.0), 0.0886492434949850166, 1e-13);
  expect_relative(student_t_cdf(0.3, 12.0), 0.615344762955873833, 1e-13);
  expect_relative(student_t_cdf(10.0, 5.0), 0.999914526212128518, 1e-13);
  expect_relative(student_t_cdf(-40.0, 3.0), 1.71903403945792641e-5, 1e-12);
  expect_relative(student_t_cdf(3.3, 30.5), 0.998766242857909552, 1e-13);
}

// The two tails are mirror images.
TEST(StudentT, CdfIsSymmetric) {
  for (const double dof : {1.0, 3.5, 20.0}) {
    for (const double t : {0.2, 1.7, 9.0}) {
      EXPECT_NEAR(student_t_cdf(-t, dof), 1.0 - student_t_cdf(t, dof), 1e-15);
    }
  }
}

// The 97.5 % points of the tables, to 1e-9 relative.
TEST(StudentT, QuantileMatchesTables) {
  expect_relative(student_t_quantile(0.975, 1.0), 12.7062047361747, 1e-9);
  expect_relative(student_t_quantile(0.975, 2.0), 4.30265272974946, 1e-9);
  expect_relative(student_t_quantile(0.975, 4.0), 2.77644510519779, 1e-9);
  expect_relative(student_t_quantile(0.975, 9.0), 2.2621571627982, 1e-9);
  expect_relative(student_t_quantile(0.975, 29.0), 2.0452296421327, 1e-9);
  expect_relative(student_t_quantile(0.975, 100.0), 1.98397151852355, 1e-9);
  expect_relative(student_t_quantile(0.975, 2.5), 3.57465484200368, 1e-9);
  expect_relative(student_t_quantile(0.995, 5.0), 4.03214298355523, 1e-9);
}

// A million degrees of freedom are all but the normal distribution's 1.959964.
TEST(StudentT, QuantileOfManyDofIsNearlyNormal) {
  expect_relative(student_t_quantile(0.975, 1e6), 1.95996635681411, 1e-9);
}

// Lower quantiles are the upper ones negated; the median is 0.
TEST(StudentT, QuantileIsOdd) {
  EXPECT_EQ(student_t_quantile(0.5, 7.0), 0.0);
  // 1 - 0.975 is not exactly 0.025 in binary.
  expect_relative(student_t_quantile(0.025, 4.0), -student_t_quantile(0.975, 4.0), 1e-13);
}

// Far in a tail, the quantile still inverts the cdf.
TEST(StudentT, QuantileReachesFarTails) {
  expect_relative(student_t_quantile(1e-8, 3.0), -479.525069579738, 1e-9);
  expect_relative(student_t_cdf(student_t_quantile(1e-12, 1.0), 1.0), 1e-12, 1e-9);
}

TEST(Normal, CdfKnownValues) {
  EXPECT_EQ(normal_cdf(0.0), 0.5);
  expect_relative(normal_cdf(-1.0), 0.15865525393145705, 1e-14);
  expect_relative(normal_cdf(1.959963984540054), 0.975, 1e-14);
}

// 1..5: mean 3, sd sqrt(2.5), half width t_{0.975,4} sd / sqrt(5).
TEST(Summarize, MeanSdAndInterval) {
  const std::vector<double> values = {1.0, 2.0, 3.0, 4.0, 5.0};
  const SampleSummary s = summarize(values);
  EXPECT_EQ(s.n, 5);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(2.5));
  ASSERT_TRUE(s.interval_defined);
  expect_relative(s.half_width, 2.77644510519779 * std::sqrt(2.5) / std::sqrt(5.0), 1e-9);
  EXPECT_DOUBLE_EQ(s.low, 3.0 - s.half_width);
  EXPECT_DOUBLE_EQ(s.high, 3.0 + s.half_width);
}

// A higher level gives a wider interval around the same mean.
TEST(Summarize, HigherLevelWidens) {
  const std::vector<double> values = {0.4, 1.1, 0.9, 2.0};
  EXPECT_GT(summarize(values, 0.99).half_width, summarize(values, 0.95).half_width);
  EXPECT_GT(summarize(values, 0.95).half_width, summarize(values, 0.5).half_width);
}

// One value gives a mean but no sd and no interval.
TEST(Summarize, OneValueHasNoInterval) {
  const std::vector<double> values = {4.5};
  const SampleSummary s = summarize(values);
  EXPECT_EQ(s.n, 1);
  EXPECT_EQ(s.mean, 4.5);
  EXPECT_TRUE(std::isnan(s.sd));
  EXPECT_FALSE(s.interval_defined);
  EXPECT_EQ(s.half_width, 0.0);
  EXPECT_EQ(s.low, 4.5);
  EXPECT_EQ(s.high, 4.5);
}

// No values give no mean.
TEST(Summarize, NoValuesHaveNoMean) {
  const SampleSummary s = summarize({});
  EXPECT_EQ(s.n, 0);
  EXPECT_TRUE(std::isnan(s.mean));
  EXPECT_FALSE(s.interval_defined);
}

// Equal values, even ones whose sum rounds, give exactly their value and an interval of width 0.
TEST(Summarize, EqualValuesGiveZeroWidth) {
  const std::vector<double> values = {0.1, 0.1, 0.1};
  const SampleSummary s = summarize(values);
  EXPECT_EQ(s.mean, 0.1);
  EXPECT_EQ(s.sd, 0.0);
  EXPECT_TRUE(s.interval_defined);
  EXPECT_EQ(s.half_width, 0.0);
  EXPECT_EQ(s.low, 0.1);
  EXPECT_EQ(s.high, 0.1);
}

// A large offset costs no digits of the spread.
TEST(Summarize, LargeOffsetKeepsTheSpread) {
  const std::vector<double> values = {1e9 + 1.0, 1e9 + 2.0, 1e9 + 3.0};
  EXPECT_DOUBLE_EQ(summarize(values).sd, 1.0);
}

// R: t.test(x, y, paired = TRUE) gives t = 3.0354, df = 8, p = 0.01618.
TEST(PairedT, MatchesReferenceExample) {
  const TestResult r = paired_t_test(kRx, kRy);
  EXPECT_EQ(r.name, "paired t");
  EXPECT_EQ(r.n, 9);
  EXPECT_TRUE(r.defined);
  expect_relative(r.statistic, 3.03537541564859, 1e-12);
  expect_relative(r.p_value, 0.0161766274349081, 1e-9);
}

// Swapping the samples negates t and keeps p.
TEST(PairedT, SwappingNegatesStatistic) {
  const TestResult ab = paired_t_test(kRx, kRy);
  const TestResult ba = paired_t_test(kRy, kRx);
  EXPECT_DOUBLE_EQ(ba.statistic, -ab.statistic);
  EXPECT_DOUBLE_EQ(ba.p_value, ab.p_value);
}

// Identical samples: nothing to tell them apart, p = 1.
TEST(PairedT, IdenticalSamplesGiveOne) {
  const TestResult r = paired_t_test(kRx, kRx);
  EXPECT_TRUE(r.defined);
  EXPECT_EQ(r.statistic, 0.0);
  EXPECT_EQ(r.p_value, 1.0);
  EXPECT_EQ(r.note, "identical");
}

// One pair has no spread to test against.
TEST(PairedT, OnePairIsUndefined) {
  const std::vector<double> a = {1.0};
  const std::vector<double> b = {2.0};
  const TestResult r = paired_t_test(a, b);
  EXPECT_FALSE(r.defined);
  EXPECT_EQ(r.n, 1);
  EXPECT_TRUE(std::isnan(r.p_value));
  EXPECT_THAT(r.note, HasSubstr("fewer than 2"));
}

// The same nonzero difference every time makes t infinite: undefined, said so.
TEST(PairedT, ConstantShiftIsUndefined) {
  const std::vector<double> a = {3.0, 5.0, 8.0};
  const std::vector<double> b = {2.0, 4.0, 7.0};
  const TestResult r = paired_t_test(a, b);
  EXPECT_FALSE(r.defined);
  EXPECT_THAT(r.note, HasSubstr("no spread"));
}

// Five positive differences: W+ = 15, the most extreme of 32 sign patterns, p = 2 / 32.
TEST(Wilcoxon, FivePositiveDifferencesExact) {
  const TestResult r = signed_rank_of({0.5, 1.0, 2.0, 3.5, 4.0});
  EXPECT_EQ(r.name, "Wilcoxon signed-rank");
  EXPECT_EQ(r.n, 5);
  EXPECT_EQ(r.statistic, 15.0);
  EXPECT_EQ(r.p_value, 0.0625);
  EXPECT_EQ(r.note, "exact");
}

// R: wilcox.test(x, y, paired = TRUE) gives V = 40, p = 0.03906 (= 2 x 10 / 512).
TEST(Wilcoxon, MatchesReferenceExample) {
  const TestResult r = wilcoxon_signed_rank(kRx, kRy);
  EXPECT_EQ(r.n, 9);
  EXPECT_EQ(r.statistic, 40.0);
  EXPECT_DOUBLE_EQ(r.p_value, 20.0 / 512.0);
}

// d = 1, -1, 2, 2, 3: ranks 1.5, 1.5, 3.5, 3.5, 5 and W+ = 13.5. Of the 32 patterns, 3 reach 13.5 or more
// (those leaving out nothing or one of the 1.5s): p = 6 / 32.
TEST(Wilcoxon, TiesHandChecked) {
  const TestResult r = signed_rank_of({1.0, -1.0, 2.0, 2.0, 3.0});
  EXPECT_EQ(r.statistic, 13.5);
  EXPECT_DOUBLE_EQ(r.p_value, 6.0 / 32.0);
  EXPECT_THAT(r.note, HasSubstr("tied"));
}

// The counted distribution agrees with trying every sign pattern, with ties of two and three.
TEST(Wilcoxon, ExactMatchesEnumeration) {
  const std::vector<double> d = {0.3, -0.3, 1.2, 1.2, -1.2, 2.0, -0.7, 4.1, 5.0, -5.0, 6.5, 0.1};
  const std::vector<double> ranks = {2.5, 2.5, 6.0, 6.0, 6.0, 8.0, 4.0, 9.0, 10.5, 10.5, 12.0, 1.0};
  double w_plus = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i) w_plus += d[i] > 0.0 ? ranks[i] : 0.0;
  const TestResult r = signed_rank_of(d);
  EXPECT_EQ(r.statistic, 55.0);
  EXPECT_EQ(w_plus, 55.0);
  EXPECT_DOUBLE_EQ(r.p_value, enumerated_p(ranks, w_plus));
}

// Zero differences are dropped before ranking, and the note says how many.
TEST(Wilcoxon, DropsZeroDifferences) {
  const TestResult r = signed_rank_of({0.0, 0.5, 0.0, 1.0, 2.0, 3.5, 4.0});
  EXPECT_EQ(r.n, 5);
  EXPECT_EQ(r.statistic, 15.0);
  EXPECT_EQ(r.p_value, 0.0625);
  EXPECT_THAT(r.note, HasSubstr("2 zero differences dropped"));
}

// No nonzero difference: p = 1, said so.
TEST(Wilcoxon, IdenticalSamplesGiveOne) {
  const TestResult r = wilcoxon_signed_rank(kRx, kRx);
  EXPECT_TRUE(r.defined);
  EXPECT_EQ(r.n, 0);
  EXPECT_EQ(r.p_value, 1.0);
  EXPECT_THAT(r.note, HasSubstr("identical"));
}

// No pairs at all: nothing to test.
TEST(Wilcoxon, NoPairsIsUndefined) {
  const TestResult r = wilcoxon_signed_rank({}, {});
  EXPECT_FALSE(r.defined);
  EXPECT_TRUE(std::isnan(r.p_value));
}

// R: wilcox.test(1:10, exact = FALSE) gives V = 55, p = 0.005922.
TEST(Wilcoxon, NormalApproximationMatchesReference) {
  std::vector<double> d;
  for (int k = 1; k <= 10; ++k) d.push_back(k);
  const TestResult r = signed_rank_of(d, WilcoxonMethod::kNormal);
  EXPECT_EQ(r.statistic, 55.0);
  expect_relative(r.p_value, 0.0059215370241487124, 1e-12);
  EXPECT_THAT(r.note, HasSubstr("normal"));
}

// Ties shrink the variance: d = 1, -1, 2, 2, 3 has variance 13.75 - 12 / 48 = 13.5.
TEST(Wilcoxon, NormalApproximationCorrectsForTies) {
  const TestResult r = signed_rank_of({1.0, -1.0, 2.0, 2.0, 3.0}, WilcoxonMethod::kNormal);
  expect_relative(r.p_value, 0.13441657417036026, 1e-12);
}

// At 25 pairs the normal approximation is within a few thousandths of the exact p.
TEST(Wilcoxon, NormalApproximationNearExactAtTwentyFive) {
  std::vector<double> d;
  for (int k = 1; k <= 25; ++k) d.push_back(k % 3 == 0 ? -k : k);
  const TestResult exact = signed_rank_of(d, WilcoxonMethod::kExact);
  const TestResult normal = signed_rank_of(d, WilcoxonMethod::kNormal);
  EXPECT_GT(exact.p_value, 0.01);
  EXPECT_LT(exact.p_value, 0.2);
  EXPECT_NEAR(normal.p_value, exact.p_value, 0.005);
}

// Beyond the exact limit, the automatic choice is the normal approximation.
TEST(Wilcoxon, AutomaticChoiceFollowsTheLimit) {
  std::vector<double> d;
  for (int k = 1; k <= kWilcoxonExactLimit + 1; ++k) d.push_back(k % 2 == 0 ? -k : k);
  EXPECT_THAT(signed_rank_of(d).note, HasSubstr("normal"));
  d.pop_back();
  EXPECT_THAT(signed_rank_of(d).note, HasSubstr("exact"));
}

// Swapping the samples turns W+ into W-, n(n+1)/2 - W+, and keeps p.
TEST(Wilcoxon, SwappingMirrorsStatistic) {
  const TestResult ab = wilcoxon_signed_rank(kRx, kRy);
  const TestResult ba = wilcoxon_signed_rank(kRy, kRx);
  EXPECT_EQ(ba.statistic, 45.0 - ab.statistic);
  EXPECT_DOUBLE_EQ(ba.p_value, ab.p_value);
}

}  // namespace
}  // namespace groundhog::eval
