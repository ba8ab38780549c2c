#pragma once

#include <span>
#include <string>

namespace groundhog::eval {

/// P(T <= t) for Student's t with `dof` > 0 degrees of freedom (not necessarily whole), from the regularized
/// incomplete beta function; about 1e-13 relative in either tail up to 1000 dof, 1e-9 at a million (where
/// log-gamma's large values cancel).
double student_t_cdf(double t, double dof);

/// The t with student_t_cdf(t, dof) = p, for 0 < p < 1 and dof > 0; found by bisection on the cdf, as
/// accurate as the cdf allows (1e-12 relative or better at 0.975; 1e-10 at a million dof).
double student_t_quantile(double p, double dof);

/// P(Z <= z) for the standard normal distribution.
double normal_cdf(double z);

/// The mean of a sample with a t-based confidence interval for it.
struct SampleSummary {
  int n = 0;
  double mean = 0.0;        ///< NaN when n = 0
  double sd = 0.0;          ///< sample standard deviation (n - 1 in the denominator); NaN when n < 2
  double half_width = 0.0;  ///< t_{(1 + level) / 2, n - 1} sd / sqrt(n); 0 when the interval is undefined
  double low = 0.0;         ///< mean - half_width
  double high = 0.0;        ///< mean + half_width
  bool interval_defined = false;  ///< n >= 2: one value says nothing of the spread
};

/// Mean, sample sd and the t-based confidence interval of the mean at `level` (0 < level < 1). Equal values
/// give an interval of width 0. Values must be finite.
SampleSummary summarize(std::span<const double> values, double level = 0.95);

/// A two-sided test of paired samples.
struct TestResult {
  std::string name;        ///< "paired t" or "Wilcoxon signed-rank"
  int n = 0;               ///< pairs used (for Wilcoxon, those with a nonzero difference)
  double statistic = 0.0;  ///< t, or Wilcoxon's W+; NaN when undefined
  double p_value = 0.0;    ///< two-sided; NaN when undefined
  bool defined = false;    ///< false: too few pairs, or nothing to test; `note` says why
  std::string note;        ///< how the p-value came about, or why there is none
};

/// Student's paired t test of a - b: t = mean(d) / (sd(d) / sqrt(n)) on n - 1 degrees of freedom. a and b
/// are pairs (same length, same seeds), finite. All differences zero: p = 1, note "identical". Undefined for
/// n < 2, and when every difference is the same nonzero value (no spread: t would be infinite, as R's
/// t.test refuses "essentially constant" data); the signed-rank test still answers then.
TestResult paired_t_test(std::span<const double> a, std::span<const double> b);

enum class WilcoxonMethod {
  kAuto,    ///< exact up to kWilcoxonExactLimit nonzero differences, the normal approximation beyond
  kExact,   ///< the exact distribution of W+ given the ranks, ties included
  kNormal,  ///< the normal approximation with tie and continuity corrections
};

/// Pairs up to which kAuto gives the exact p-value (its distribution takes n^3 steps, and counts up to 2^n
/// stay exact in a double).
inline constexpr int kWilcoxonExactLimit = 50;

/// Wilcoxon's signed-rank test of a - b. Zero differences are dropped (Wilcoxon's convention, as R's
/// wilcox.test); tied |d| get the average of their ranks. The statistic is W+, the sum of the ranks of the
/// positive differences (R's V). Exact: each rank takes either sign with probability 1/2, counted in
/// half-ranks (twice a rank, always whole) so that ties stay exact; p = min(1, 2 min(P(W+ <= w), P(W+ >=
/// w))). Normal: z = (|W+ - n(n+1)/4| - 1/2) / sigma, the variance less sum(t^3 - t) / 48 over tie groups
/// of size t, clipped at 0. No nonzero difference: p = 1, with a note.
TestResult wilcoxon_signed_rank(std::span<const double> a, std::span<const double> b,
                                WilcoxonMethod method = WilcoxonMethod::kAuto);

}  // namespace groundhog::eval
