#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <span>
#include <string>
#include <vector>

#include <groundhog/eval/statistics.h>

namespace groundhog::eval {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

[[maybe_unused]] bool all_finite(std::span<const double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

// 1 / (1 + c1 x / (1 + c2 x / (1 + ...))), the continued fraction of the incomplete beta function (DLMF
// 8.17.22) without its first term, by the modified Lentz method: each convergent from the last by two ratios,
// so that no convergent's numerator or denominator over- or underflows.
double beta_fraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;  // stands in for a zero denominator, which the method cannot divide by
  constexpr double kEpsilon = 1e-16;
  constexpr int kMaxTerms = 200000;      // the terms needed grow as sqrt(max(a, b)): dof in the millions
  const auto coefficient = [&](int j) {  // c_j of DLMF 8.17.23, times x
    const int m = j / 2;
    if (j % 2 == 0) return m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m));
    return -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1));
  };
  double f = kTiny;
  double c = f;
  double d = 0.0;
  for (int j = 0; j < kMaxTerms; ++j) {
    const double numerator = j == 0 ? 1.0 : coefficient(j);
    d = 1.0 + numerator * d;
    c = 1.0 + numerator / c;
    if (std::abs(d) < kTiny) d = kTiny;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = c * d;
    f *= delta;
    if (j > 0 && std::abs(delta - 1.0) < kEpsilon) return f;
  }
  assert(false && "the incomplete beta fraction converges well within its term limit");
  return f;
}

// I_x(a, b), given x and y = 1 - x apart so that neither loses digits near 1. The fraction converges fast
// for x below the mean (a + 1) / (a + b + 2); above it, by the symmetry I_x(a, b) = 1 - I_y(b, a).
double regularized_beta(double a, double b, double x, double y) {
  if (x <= 0.0) return 0.0;
  if (y <= 0.0) return 1.0;
  const double log_front =
      a * std::log(x) + b * std::log(y) - (std::lgamma(a) + std::lgamma(b) - std::lgamma(a + b));
  const double front = std::exp(log_front);
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_fraction(a, b, x) / a;
  return 1.0 - front * beta_fraction(b, a, y) / b;
}

// P(T <= -|t|): one tail, I_{dof / (dof + t^2)}(dof / 2, 1 / 2) / 2, written with s = dof / t^2 so that no
// square overflows.
double lower_tail(double t, double dof) {
  if (t == 0.0) return 0.5;
  if (std::isinf(t)) return 0.0;
  const double s = dof / std::abs(t) / std::abs(t);
  if (std::isinf(s)) return 0.5;  // |t| so small that its square is 0
  return 0.5 * regularized_beta(0.5 * dof, 0.5, s / (1.0 + s), 1.0 / (1.0 + s));
}

// Mean and sum of squared deviations, both taken from the first value so that equal values give exactly
// that value and 0, and large offsets cost no digits.
struct Moments {
  double mean;
  double squares;
};
Moments moments(std::span<const double> values) {
  assert(!values.empty());
  const double origin = values.front();
  double sum = 0.0;
  for (const double v : values) sum += v - origin;
  const double shift = sum / static_cast<double>(values.size());
  double squares = 0.0;
  for (const double v : values) squares += (v - origin - shift) * (v - origin - shift);
  return {origin + shift, squares};
}

TestResult undefined(std::string name, int n, std::string note) {
  return {std::move(name), n, kNaN, kNaN, false, std::move(note)};
}

std::vector<double> differences(std::span<const double> a, std::span<const double> b) {
  assert(a.size() == b.size() && "paired samples come in pairs");
  assert(all_finite(a) && all_finite(b));
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  return d;
}

// Two-sided p of W+ from its exact distribution: every half-rank positive or negative with probability 1/2.
// count[s] is the number of the 2^n sign patterns whose positive half-ranks sum to s.
double exact_signed_rank_p(const std::vector<int>& half_ranks, int w_plus_half) {
  const int total = std::accumulate(half_ranks.begin(), half_ranks.end(), 0);
  std::vector<double> count(static_cast<std::size_t>(total) + 1, 0.0);
  count[0] = 1.0;
  int reach = 0;
  for (const int h : half_ranks) {
    reach += h;
    for (int s = reach; s >= h; --s)
      count[static_cast<std::size_t>(s)] += count[static_cast<std::size_t>(s - h)];
  }
  double below = 0.0;  // patterns with a sum <= w
  double above = 0.0;  // patterns with a sum >= w
  for (int s = 0; s <= total; ++s) {
    if (s <= w_plus_half) below += count[static_cast<std::size_t>(s)];
    if (s >= w_plus_half) above += count[static_cast<std::size_t>(s)];
  }
  const double patterns = std::ldexp(1.0, static_cast<int>(half_ranks.size()));
  return std::min(1.0, 2.0 * std::min(below, above) / patterns);
}

}  // namespace

double student_t_cdf(double t, double dof) {
  assert(dof > 0.0 && !std::isnan(t));
  const double tail = lower_tail(t, dof);
  return t < 0.0 ? tail : 1.0 - tail;
}

double student_t_quantile(double p, double dof) {
  assert(p > 0.0 && p < 1.0 && dof > 0.0);
  if (p == 0.5) return 0.0;
  const double tail = std::min(p, 1.0 - p);
  // Bracket the |t| whose tail is `tail`, then halve the bracket: the tail falls as |t| grows.
  double lo = 0.0;
  double hi = 1.0;
  while (lower_tail(hi, dof) > tail) {
    lo = hi;
    hi *= 2.0;
  }
  for (int k = 0; k < 2100 && hi - lo > 1e-15 * hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    (lower_tail(mid, dof) > tail ? lo : hi) = mid;
  }
  const double t = 0.5 * (lo + hi);
  return p < 0.5 ? -t : t;
}

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

SampleSummary summarize(std::span<const double> values, double level) {
  assert(level > 0.0 && level < 1.0);
  assert(all_finite(values));
  SampleSummary summary;
  summary.n = static_cast<int>(values.size());
  if (values.empty()) {
    summary.mean = summary.sd = summary.low = summary.high = kNaN;
    return summary;
  }
  const Moments m = moments(values);
  summary.mean = summary.low = summary.high = m.mean;
  if (summary.n < 2) {
    summary.sd = kNaN;
    return summary;
  }
  summary.sd = std::sqrt(m.squares / (summary.n - 1));
  summary.interval_defined = true;
  if (summary.sd == 0.0) return summary;
  const double t = student_t_quantile(0.5 * (1.0 + level), summary.n - 1);
  summary.half_width = t * summary.sd / std::sqrt(static_cast<double>(summary.n));
  summary.low = summary.mean - summary.half_width;
  summary.high = summary.mean + summary.half_width;
  return summary;
}

TestResult paired_t_test(std::span<const double> a, std::span<const double> b) {
  const std::string name = "paired t";
  const std::vector<double> d = differences(a, b);
  const int n = static_cast<int>(d.size());
  if (n < 2) return undefined(name, n, "fewer than 2 pairs");
  if (std::all_of(d.begin(), d.end(), [](double x) { return x == 0.0; })) {
    return {name, n, 0.0, 1.0, true, "identical"};
  }
  const Moments m = moments(d);
  if (m.squares == 0.0) return undefined(name, n, "every difference is the same: no spread, t is infinite");
  const double sd = std::sqrt(m.squares / (n - 1));
  const double t = m.mean / (sd / std::sqrt(static_cast<double>(n)));
  return {name, n, t, 2.0 * lower_tail(t, n - 1), true, ""};
}

TestResult wilcoxon_signed_rank(std::span<const double> a, std::span<const double> b, WilcoxonMethod method) {
  const std::string name = "Wilcoxon signed-rank";
  std::vector<double> d = differences(a, b);
  if (d.empty()) return undefined(name, 0, "no pairs");
  const std::size_t zeros = static_cast<std::size_t>(std::count(d.begin(), d.end(), 0.0));
  std::erase(d, 0.0);
  const std::string dropped =
      zeros == 0 ? ""
                 : "; " + std::to_string(zeros) + " zero difference" + (zeros == 1 ? "" : "s") + " dropped";
  const int n = static_cast<int>(d.size());
  if (n == 0) return {name, 0, 0.0, 1.0, true, "identical: every difference is zero"};

  // Ranks of |d| from 1, ties sharing the average of theirs; kept doubled, which makes them whole.
  std::vector<std::size_t> order(d.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t i, std::size_t j) { return std::abs(d[i]) < std::abs(d[j]); });
  std::vector<int> half_ranks(d.size());
  double tie_sum = 0.0;  // sum of t^3 - t over groups of t tied |d|
  for (std::size_t first = 0; first < order.size();) {
    std::size_t last = first;
    while (last + 1 < order.size() && std::abs(d[order[last + 1]]) == std::abs(d[order[first]])) ++last;
    for (std::size_t k = first; k <= last; ++k) half_ranks[order[k]] = static_cast<int>(first + last + 2);
    const double t = static_cast<double>(last - first + 1);
    tie_sum += t * t * t - t;
    first = last + 1;
  }
  int w_plus_half = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d[i] > 0.0) w_plus_half += half_ranks[i];
  }
  const double w_plus = 0.5 * w_plus_half;
  const bool exact =
      method == WilcoxonMethod::kExact || (method == WilcoxonMethod::kAuto && n <= kWilcoxonExactLimit);
  if (exact) {
    assert(n <= 53 && "2^n patterns stay whole in a double");
    const std::string ties = tie_sum > 0.0 ? " (given the tied ranks)" : "";
    return {name, n, w_plus, exact_signed_rank_p(half_ranks, w_plus_half), true, "exact" + ties + dropped};
  }
  const double nn = n;
  const double mean = nn * (nn + 1.0) / 4.0;
  const double variance = nn * (nn + 1.0) * (2.0 * nn + 1.0) / 24.0 - tie_sum / 48.0;
  const double z = std::max(0.0, std::abs(w_plus - mean) - 0.5) / std::sqrt(variance);
  return {name,   n,
          w_plus, std::min(1.0, std::erfc(z / std::sqrt(2.0))),
          true,   "normal approximation, tie and continuity corrected" + dropped};
}

}  // namespace groundhog::eval
