#include "compare_table.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include <groundhog/eval/statistics.h>
#include <groundhog/io/atomic_file.h>
#include <groundhog/io/text_format.h>
#include <groundhog/render/comparison_chart.h>
#include <groundhog/render/png.h>

#include "report_html.h"
#include "run_files.h"

namespace groundhog::app {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The run-level metrics, in the order of compare.csv, with what table.md calls them.
struct MetricInfo {
  std::string_view name;
  std::string_view title;
};
constexpr MetricInfo kRunMetrics[] = {
    {"bumps_dangers_per_day", "bumps + dangers / day"},
    {"hurt", "hurt"},
    {"bumps", "bumps"},
    {"dangers", "dangers"},
    {"approached", "approached"},
    {"errands_done", "errands done"},
    {"timeouts", "time-outs"},
    {"mean_errand_s", "errand [s]"},
    {"path_over_shortest", "path / shortest"},
    {"min_person_gap_m", "min gap [m]"},
    {"within_0_45_s", "< 0.45 m [s]"},
    {"within_1_2_s", "< 1.2 m [s]"},
    {"brier", "Brier"},
    {"auc", "AUC"},
};
// Those table.md shows, each with its p-value against the baseline.
constexpr std::string_view kShown[] = {
    "bumps_dangers_per_day", "mean_errand_s", "hurt", "errands_done",     "timeouts",
    "path_over_shortest",    "brier",         "auc",  "min_person_gap_m", "within_0_45_s"};
// Per calendar object.
constexpr std::string_view kHarmMetrics[] = {"hurt", "avoided", "days_until_avoided", "days_until_reused",
                                             "detour_after_gone_m"};

using Table = std::vector<std::map<std::string, std::string>>;

Table read_table(const fs::path& file) {
  const auto records = io::parse_csv(io::read_file(file));
  Table rows;
  if (records.empty()) return rows;
  for (std::size_t r = 1; r < records.size(); ++r) {
    std::map<std::string, std::string>& row = rows.emplace_back();
    for (std::size_t c = 0; c < records[0].size() && c < records[r].size(); ++c)
      row[records[0][c]] = records[r][c];
  }
  return rows;
}

std::optional<double> number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  return io::parse_number<double>(text);
}

std::optional<double> json_number(const nlohmann::json& j) {
  if (!j.is_number()) return std::nullopt;
  return j.get<double>();
}

// FNV-1a, 64 bits: equal texts, equal prints.
std::uint64_t fingerprint(std::uint64_t hash, std::string_view bytes) {
  for (const unsigned char c : bytes) hash = (hash ^ c) * 1099511628211ull;
  return hash;
}

// Four significant digits of the mean, and its interval's half-width to the same decimals.
int decimals_for(double value) {
  if (value == 0.0 || !std::isfinite(value)) return 0;
  return std::clamp(3 - static_cast<int>(std::floor(std::log10(std::abs(value)))), 0, 6);
}

std::string format_value(double value, int decimals) {
  if (std::isnan(value)) return "";
  return io::format_fixed(value, decimals);
}

std::string format_p(const eval::TestResult& test) {
  if (!test.defined) return "";
  return test.p_value < 0.001 ? "<0.001" : io::format_fixed(test.p_value, 3);
}

struct Cell {
  std::vector<double> values;  // one per run with a value, in seed order
  std::vector<std::uint64_t> seeds;
};

// What table.csv says of one metric of one model in one scenario.
struct Line {
  eval::SampleSummary summary;
  eval::TestResult wilcoxon;
  eval::TestResult paired_t;
};

// The baseline's and a model's values on the seeds both have.
std::pair<std::vector<double>, std::vector<double>> paired(const Cell& model, const Cell& baseline) {
  std::pair<std::vector<double>, std::vector<double>> out;
  for (std::size_t i = 0; i < model.seeds.size(); ++i) {
    const auto at = std::find(baseline.seeds.begin(), baseline.seeds.end(), model.seeds[i]);
    if (at == baseline.seeds.end()) continue;
    out.first.push_back(model.values[i]);
    out.second.push_back(baseline.values[static_cast<std::size_t>(at - baseline.seeds.begin())]);
  }
  return out;
}

// Mean, low and high per day over the runs, NaN where no run has a value.
render::BandSeries day_band(const std::string& name, int colour,
                            const std::vector<const std::vector<double>*>& runs) {
  render::BandSeries band;
  band.name = name;
  band.colour = colour;
  std::size_t days = 0;
  for (const auto* run : runs) days = std::max(days, run->size());
  for (std::size_t d = 0; d < days; ++d) {
    std::vector<double> values;
    for (const auto* run : runs)
      if (d < run->size() && !std::isnan((*run)[d])) values.push_back((*run)[d]);
    const eval::SampleSummary s = eval::summarize(values);
    band.mean.push_back(values.empty() ? kNaN : s.mean);
    band.low.push_back(s.interval_defined ? s.low : kNaN);
    band.high.push_back(s.interval_defined ? s.high : kNaN);
  }
  return band;
}

}  // namespace

RunResult read_run(const fs::path& folder) {
  RunResult r;
  const std::optional<nlohmann::json> finished = finished_summary(folder);
  if (!finished) return r;
  r.finished = true;
  std::uint64_t print = 1469598103934665603ull;
  for (std::string_view file :
       {run_files::kUpdates, run_files::kEvents, run_files::kDays, run_files::kErrands})
    print = fingerprint(print, io::read_file(folder / file));
  r.fingerprint = print;

  const nlohmann::json& summary = *finished;
  const nlohmann::json evaluation = nlohmann::json::parse(io::read_file(folder / run_files::kEvaluation));
  const nlohmann::json& totals = summary.at("totals");
  double errand_time = 0.0;
  double driven = 0.0;
  double shortest = 0.0;
  int done = 0;
  for (const auto& row : read_table(folder / run_files::kErrands)) {
    if (row.at("status") != "done") continue;
    ++done;
    errand_time += number(row.at("duration_s")).value_or(0.0);
    if (const double s = number(row.at("shortest_m")).value_or(0.0); s > 0.0) {
      shortest += s;
      driven += number(row.at("distance_m")).value_or(0.0);
    }
  }
  const auto metric = [&](std::string_view name, std::optional<double> value) {
    r.metrics.push_back({std::string(name), value});
  };
  const double days = std::max(1.0, json_number(summary.at("days")).value_or(1.0));
  metric("bumps_dangers_per_day",
         (json_number(totals.at("bumps")).value_or(0.0) + json_number(totals.at("dangers")).value_or(0.0)) /
             days);
  metric("hurt", json_number(evaluation.at("hurt")));
  metric("bumps", json_number(totals.at("bumps")));
  metric("dangers", json_number(totals.at("dangers")));
  metric("approached", json_number(totals.at("approached")));
  metric("errands_done", json_number(totals.at("errands_ok")));
  metric("timeouts", json_number(totals.at("timeouts")));
  metric("mean_errand_s", done > 0 ? std::optional(errand_time / done) : std::nullopt);
  metric("path_over_shortest", shortest > 0.0 ? std::optional(driven / shortest) : std::nullopt);
  const nlohmann::json& people = evaluation.at("people");
  metric("min_person_gap_m", json_number(people.at("min_gap_m")));
  metric("within_0_45_s", json_number(people.at("within_0_45_s")));
  metric("within_1_2_s", json_number(people.at("within_1_2_s")));
  const nlohmann::json& prediction = evaluation.at("prediction");
  metric("brier", json_number(prediction.at("brier")));
  metric("auc", json_number(prediction.at("auc")));

  const double first_run_day = json_number(summary.at("start").at("day")).value_or(1.0);
  const double last_run_day = first_run_day + json_number(summary.at("days")).value_or(1.0) - 1.0;
  for (const auto& row : read_table(folder / run_files::kHarms)) {
    const std::string name = row.at("name") + ": ";
    const std::optional<double> avoided = number(row.at("days_until_avoided"));
    metric(name + "hurt", number(row.at("hurt")));
    metric(name + "avoided", avoided ? 1.0 : 0.0);
    metric(name + "days_until_avoided", avoided);
    const std::optional<double> gone = number(row.at("gone_day"));
    metric(name + "days_until_reused", number(row.at("days_until_reused")));
    metric(name + "detour_after_gone_m", gone ? number(row.at("detour_after_gone_m")) : std::nullopt);
    // A change of schedule, not its weekly round: an object first there after the run's first week, or
    // gone for good a week or more before its end.
    if (const std::optional<double> first = number(row.at("first_day")); first && *first > first_run_day + 4)
      r.schedule_changes.emplace_back(*first, row.at("name") + " came");
    if (const std::optional<double> last = number(row.at("last_day"));
        gone && last && *last < last_run_day - 4)
      r.schedule_changes.emplace_back(*gone, row.at("name") + " went");
  }
  for (const auto& row : read_table(folder / run_files::kDays)) {
    const std::optional<double> bumps = number(row.at("bumps"));
    const std::optional<double> dangers = number(row.at("dangers"));
    r.bumps_dangers_per_day.push_back(bumps && dangers ? *bumps + *dangers : kNaN);
  }
  for (const auto& row : read_table(folder / run_files::kEvaluationDays)) {
    r.hurt_per_day.push_back(number(row.at("hurt")).value_or(kNaN));
    r.brier_per_day.push_back(number(row.at("brier")).value_or(kNaN));
  }
  return r;
}

namespace {

// report.html of a comparison: table.md's tables and plots, then every run, linked to its own report.
std::string comparison_page(const CompareSpec& spec, const std::vector<ComparedRun>& runs,
                            const std::vector<RunResult>& results, const std::string& md) {
  std::string facts = std::to_string(runs.size()) + " runs of " + std::to_string(spec.models.size()) +
                      " models; the tests compare each with " + spec.baseline;
  if (!spec.set.empty()) {
    facts += " · every run with";
    for (const GivenOverride& o : spec.set) facts += " --set " + o.text;
  }
  std::string body = "<header>\n<h1>" + report_html::escape(spec.name) + "</h1>\n<p>" +
                     report_html::escape(facts) + "</p>\n</header>\n<main>\n";
  // The Markdown's own title is the page's header.
  body += report_html::markdown(md.substr(md.find('\n') + 1));
  body +=
      "<h2>Runs</h2>\n<div class=\"scroll\"><table>\n<tr><th>run</th><th>scenario</th><th>model</th>"
      "<th>seed</th><th>report</th></tr>\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const ComparedRun& run = runs[i];
    const std::string folder = report_html::escape(run.folder.generic_string());
    body += "<tr><td class=\"num\">" + std::to_string(run.index) + "</td><td>" +
            report_html::escape(run.scenario) + "</td><td>" + report_html::escape(run.model) +
            "</td><td class=\"num\">" + std::to_string(run.seed) + "</td><td>" +
            (results[i].finished
                 ? "<a href=\"" + folder + "/" + std::string(run_files::kReport) + "\">" + folder + "</a>"
                 : "not finished") +
            "</td></tr>\n";
  }
  body +=
      "</table></div>\n<p class=\"muted\">compare.csv and table.csv hold every figure; docs/report.md says "
      "what this page shows.</p>\n</main>\n";
  return report_html::page(spec.name + " - groundhog comparison", body);
}

}  // namespace

ComparisonReport write_comparison(const fs::path& out, const CompareSpec& spec,
                                  const std::vector<ComparedRun>& runs) {
  ComparisonReport report;
  std::vector<RunResult> results;
  for (const ComparedRun& run : runs) results.push_back(read_run(out / run.folder));

  // compare.csv: one row per run.
  std::string csv = "index,scenario,model,seed,folder,finished,fingerprint";
  for (const MetricInfo& m : kRunMetrics) csv += ',' + std::string(m.name);
  csv += '\n';
  std::size_t missing = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const ComparedRun& run = runs[i];
    const RunResult& r = results[i];
    missing += r.finished ? 0 : 1;
    char print[17];
    std::snprintf(print, sizeof print, "%016llx", static_cast<unsigned long long>(r.fingerprint));
    csv += std::to_string(run.index) + ',' + io::csv_field(run.scenario) + ',' + io::csv_field(run.model) +
           ',' + std::to_string(run.seed) + ',' + io::csv_field(run.folder.string()) + ',' +
           (r.finished ? "true" : "false") + ',' + (r.finished ? print : "");
    for (const MetricInfo& m : kRunMetrics) {
      csv += ',';
      const auto found = std::find_if(r.metrics.begin(), r.metrics.end(),
                                      [&](const MetricValue& v) { return v.name == m.name; });
      if (found != r.metrics.end() && found->value) csv += io::format_number(*found->value);
    }
    csv += '\n';
  }
  report.unfinished = missing;
  std::vector<std::string> md_warnings;
  if (missing > 0)
    md_warnings.push_back(
        std::to_string(missing) + " of " + std::to_string(runs.size()) +
        " runs are not finished: compare.csv lists them (finished false); the table leaves them out");

  // Per scenario, model and metric: the values over seeds.
  std::vector<std::string> scenarios;
  for (const ComparedRun& run : runs)
    if (std::find(scenarios.begin(), scenarios.end(), run.scenario) == scenarios.end())
      scenarios.push_back(run.scenario);

  std::string table =
      "scenario,model,metric,n,distinct,mean,sd,ci_low,ci_high,half_width,baseline,pairs,wilcoxon_p,paired_t_"
      "p\n";
  std::string md = "# " + spec.name + "\n\n";
  md +=
      "Each value is the mean over seeds ± the half-width of its 95 % confidence interval (Student's t, n − "
      "1 "
      "degrees of freedom); n is the number of seeds with a value, *distinct* how many of those runs differ "
      "at "
      "all. p is the two-sided Wilcoxon signed-rank test against **" +
      spec.baseline +
      "** on the same seeds (paired t in table.csv). docs/evaluation.md defines the metrics.\n";

  const auto shown = [&](const Line& line, bool compared) {
    const eval::SampleSummary& s = line.summary;
    const int decimals = decimals_for(s.mean);
    std::string text = s.n == 0 ? "–" : format_value(s.mean, decimals);
    if (s.interval_defined) text += " ± " + format_value(s.half_width, decimals);
    return " " + text + " | " + (compared ? format_p(line.wilcoxon) : "") + " |";
  };
  std::string sections;
  std::string headline =
      "\n## Headline\n\n| scenario | model | bumps + dangers / day | p | errand [s] | p | Brier | p |\n"
      "|---|---|---|---|---|---|---|---|\n";
  for (const std::string& scenario : scenarios) {
    std::map<std::string, std::map<std::string, Cell>> cells;  // model -> metric -> values
    // Each variant's finished runs, as (seed, fingerprint).
    std::map<std::string, std::vector<std::pair<std::uint64_t, std::uint64_t>>> seed_prints;
    std::vector<std::string> metric_order;
    std::map<std::string, std::vector<const std::vector<double>*>> hurt_days, harm_days, brier_days;
    std::map<double, std::set<std::string>> changes;  // day -> what came or went
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const ComparedRun& run = runs[i];
      const RunResult& r = results[i];
      if (run.scenario != scenario || !r.finished) continue;
      seed_prints[run.model].emplace_back(run.seed, r.fingerprint);
      for (const MetricValue& m : r.metrics) {
        if (std::find(metric_order.begin(), metric_order.end(), m.name) == metric_order.end())
          metric_order.push_back(m.name);
        if (!m.value) continue;
        Cell& c = cells[run.model][m.name];
        c.values.push_back(*m.value);
        c.seeds.push_back(run.seed);
      }
      hurt_days[run.model].push_back(&r.hurt_per_day);
      harm_days[run.model].push_back(&r.bumps_dangers_per_day);
      brier_days[run.model].push_back(&r.brier_per_day);
      for (const auto& [day, what] : r.schedule_changes) changes[day].insert(what);
    }

    const bool any_finished = !seed_prints.empty();  // before the look-ups below add empty entries
    // With no run finished, table.csv still lists each variant's run metrics, with n = 0, as table.md does.
    if (metric_order.empty()) {
      for (const MetricInfo& m : kRunMetrics) metric_order.emplace_back(m.name);
    }
    const auto finished = [&](const std::string& label) {
      return static_cast<int>(seed_prints[label].size());
    };
    const auto distinct_runs = [&](const std::string& label) {
      std::set<std::uint64_t> distinct;
      for (const auto& [seed, print] : seed_prints[label]) distinct.insert(print);
      return static_cast<int>(distinct.size());
    };
    // Two variants whose every seed made the same run: what sets them apart changes nothing in this
    // scenario, though the scenarios differ as read (a key only another model reads, a default given).
    std::map<std::vector<std::pair<std::uint64_t, std::uint64_t>>, std::string> same_runs;
    for (const CompareModel& model : spec.models) {
      auto& runs_of = seed_prints[model.label];
      if (runs_of.empty()) continue;
      std::sort(runs_of.begin(), runs_of.end());
      const auto [first, inserted] = same_runs.emplace(runs_of, model.label);
      if (!inserted)
        report.warnings.push_back(scenario + " / " + first->second + " and " + model.label + ": " +
                                  (runs_of.size() == 1
                                       ? std::string("the seed")
                                       : "each of " + std::to_string(runs_of.size()) + " seeds") +
                                  " made the same run for both: what sets them apart changes nothing here, "
                                  "and their difference says nothing");
    }
    std::map<std::string, std::map<std::string, Line>> lines;
    for (const CompareModel& model : spec.models) {
      const std::string& label = model.label;
      const int n = finished(label);
      const int distinct = distinct_runs(label);
      if (n > 1 && distinct < n)
        report.warnings.push_back(
            scenario + " / " + label + ": " + std::to_string(n) + " seeds gave " + std::to_string(distinct) +
            " distinct run" + (distinct == 1 ? "" : "s") +
            (distinct == 1 ? ": nothing in it depends on the seed, its interval says nothing" : ""));
      for (const std::string& metric : metric_order) {
        const Cell& c = cells[label][metric];
        Line& line = lines[label][metric];
        line.summary = eval::summarize(c.values);
        const bool compared = label != spec.baseline;
        if (compared) {
          const auto [a, b] = paired(c, cells[spec.baseline][metric]);
          line.wilcoxon = eval::wilcoxon_signed_rank(a, b);
          line.paired_t = eval::paired_t_test(a, b);
        }
        const eval::SampleSummary& s = line.summary;
        table += io::csv_field(scenario) + ',' + io::csv_field(label) + ',' + io::csv_field(metric) + ',' +
                 std::to_string(s.n) + ',' + std::to_string(distinct) + ',' +
                 (s.n > 0 ? io::format_number(s.mean) : "") + ',' +
                 (s.interval_defined ? io::format_number(s.sd) : "") + ',' +
                 (s.interval_defined ? io::format_number(s.low) : "") + ',' +
                 (s.interval_defined ? io::format_number(s.high) : "") + ',' +
                 (s.interval_defined ? io::format_number(s.half_width) : "") + ',' +
                 (compared ? spec.baseline : "") + ',' + (compared ? std::to_string(line.wilcoxon.n) : "") +
                 ',' + (compared && line.wilcoxon.defined ? io::format_number(line.wilcoxon.p_value) : "") +
                 ',' + (compared && line.paired_t.defined ? io::format_number(line.paired_t.p_value) : "") +
                 '\n';
      }
    }

    for (const CompareModel& model : spec.models) {
      // A variant none of whose runs finished has lines of n = 0: its cells show a dash.
      auto& l = lines[model.label];
      const bool compared = model.label != spec.baseline;
      headline += "| " + scenario + " | " + model.label + " |" + shown(l["bumps_dangers_per_day"], compared) +
                  shown(l["mean_errand_s"], compared) + shown(l["brier"], compared) + "\n";
    }

    // table.md: the scenario's main metrics, then its calendar objects.
    sections += "\n## " + scenario + "\n\n| model | n | distinct |";
    std::string rule = "|---|---|---|";
    for (std::string_view name : kShown) {
      const auto info = std::find_if(std::begin(kRunMetrics), std::end(kRunMetrics),
                                     [&](const MetricInfo& m) { return m.name == name; });
      sections += ' ';
      sections += info->title;
      sections += " | p |";
      rule += "---|---|";
    }
    sections += "\n" + rule + "\n";
    for (const CompareModel& model : spec.models) {
      const std::string& label = model.label;
      sections += "| " + label + " | " + std::to_string(finished(label)) + " | " +
                  std::to_string(distinct_runs(label)) + " |";
      for (std::string_view name : kShown)
        sections += shown(lines[label][std::string(name)], label != spec.baseline);
      sections += "\n";
    }
    std::vector<std::string> objects;
    for (const std::string& metric : metric_order) {
      const std::size_t colon = metric.rfind(": ");
      if (colon == std::string::npos) continue;
      const std::string object = metric.substr(0, colon);
      if (std::find(objects.begin(), objects.end(), object) == objects.end()) objects.push_back(object);
    }
    if (!objects.empty()) {
      sections +=
          "\n| calendar object | model | hurt | p | avoided (share of runs) | days until avoided | days "
          "until reused | "
          "detour after gone [m] |\n|---|---|---|---|---|---|---|---|\n";
      for (const std::string& object : objects) {
        for (const CompareModel& model : spec.models) {
          const auto& l = lines[model.label];
          const auto value = [&](std::string_view metric) {
            const auto found = l.find(object + ": " + std::string(metric));
            if (found == l.end() || found->second.summary.n == 0) return std::string("–");
            const eval::SampleSummary& s = found->second.summary;
            const int decimals = decimals_for(s.mean);
            return format_value(s.mean, decimals) +
                   (s.interval_defined ? " ± " + format_value(s.half_width, decimals) : "") +
                   (metric == "days_until_avoided" || metric == "days_until_reused"
                        ? " (n " + std::to_string(s.n) + ")"
                        : "");
          };
          const auto hurt = l.find(object + ": hurt");
          sections +=
              "| " + object + " | " + model.label + " | " + value("hurt") + " | " +
              (model.label != spec.baseline && hurt != l.end() ? format_p(hurt->second.wilcoxon) : "") +
              " | " + value("avoided") + " | " + value("days_until_avoided") + " | " +
              value("days_until_reused") + " | " + value("detour_after_gone_m") + " |\n";
        }
      }
    }

    // The plots: hurt per day and prediction per day, each model a band, the schedule's changes marked; the
    // run's AUC per model.
    std::vector<render::DayMarker> markers;
    for (const auto& [day, what] : changes) {
      std::string label;
      for (const std::string& w : what) label += (label.empty() ? "" : ", ") + w;
      markers.push_back({day, label});
    }
    render::BandChartSpec hurt{
        scenario + ": hurt per day (mean, 95 % CI over seeds)", "day", "hurt events", {}, markers};
    render::BandChartSpec harm{scenario + ": bumps + dangers per day (mean, 95 % CI over seeds)",
                               "day",
                               "bumps + dangers",
                               {},
                               markers};
    render::BandChartSpec brier{scenario + ": Brier score of the hour's cost map per day (lower is better)",
                                "day",
                                "Brier score",
                                {},
                                markers};
    render::BarChartSpec auc{
        scenario + ": ROC AUC of the cost maps over the run (0.5 is chance)", "ROC AUC", {}};
    // Counts and the Brier score are never below 0, whatever an interval over a few seeds says.
    for (render::BandChartSpec* chart : {&hurt, &harm, &brier}) chart->y_floor = 0.0;
    for (std::size_t m = 0; m < spec.models.size(); ++m) {
      const std::string& label = spec.models[m].label;
      const int colour = static_cast<int>(m);
      hurt.series.push_back(day_band(label, colour, hurt_days[label]));
      harm.series.push_back(day_band(label, colour, harm_days[label]));
      brier.series.push_back(day_band(label, colour, brier_days[label]));
      const eval::SampleSummary& s = lines[label]["auc"].summary;
      if (s.n > 0) {
        render::Bar bar{label, s.mean, std::nullopt, std::nullopt, colour};
        if (s.interval_defined) {
          bar.low = s.low;
          bar.high = s.high;
        }
        auc.bars.push_back(bar);
      }
    }
    if (!any_finished) continue;
    io::write_file_atomically(out / ("bumps_dangers_per_day_" + scenario + ".png"),
                              render::encode_png(render::render_band_chart(harm).image));
    io::write_file_atomically(out / ("hurt_per_day_" + scenario + ".png"),
                              render::encode_png(render::render_band_chart(hurt).image));
    io::write_file_atomically(out / ("brier_per_day_" + scenario + ".png"),
                              render::encode_png(render::render_band_chart(brier).image));
    if (!auc.bars.empty())
      io::write_file_atomically(out / ("auc_" + scenario + ".png"),
                                render::encode_png(render::render_bar_chart(auc).image));
    sections += "\n![bumps and dangers per day](bumps_dangers_per_day_" + scenario +
                ".png)\n![hurt per day](hurt_per_day_" + scenario + ".png)\n![Brier per day](brier_per_day_" +
                scenario + ".png)\n";
    if (!auc.bars.empty()) sections += "![AUC](auc_" + scenario + ".png)\n";
  }
  md += headline + sections;
  md_warnings.insert(md_warnings.end(), report.warnings.begin(), report.warnings.end());
  if (!md_warnings.empty()) {
    md += "\n## Warnings\n\n";
    for (const std::string& w : md_warnings) md += "- " + w + "\n";
  }
  io::write_file_atomically(out / "compare.csv", csv);
  io::write_file_atomically(out / "table.csv", table);
  io::write_file_atomically(out / "table.md", md);
  io::write_file_atomically(out / run_files::kReport, comparison_page(spec, runs, results, md));
  return report;
}

}  // namespace groundhog::app
