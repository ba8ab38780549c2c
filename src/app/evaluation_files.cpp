#include "evaluation_files.h"

#include <string>

#include <nlohmann/json.hpp>

#include <groundhog/io/atomic_file.h>
#include <groundhog/io/text_format.h>

#include "run_files.h"

namespace groundhog::app {
namespace {

constexpr int kMetres = 4;
constexpr int kSeconds = 3;
constexpr int kScore = 6;

template <typename T>
std::string cell(const std::optional<T>& value, int decimals) {
  if (!value) return "";
  if constexpr (std::is_floating_point_v<T>)
    return io::format_fixed(*value, decimals);
  else
    return std::to_string(*value);
}

nlohmann::ordered_json optional_json(const std::optional<double>& value) {
  return value ? nlohmann::ordered_json(*value) : nlohmann::ordered_json(nullptr);
}

}  // namespace

void write_evaluation(const std::filesystem::path& folder, const mission::RunEvaluation& evaluation,
                      bool interrupted) {
  std::string days =
      "day,weekday,hurt,min_person_gap_m,within_0_45_s,within_1_2_s,scored_samples,harm_samples,brier,auc\n";
  mission::PeopleExposure people;
  mission::PredictionScore prediction;
  int hurt = 0;
  std::vector<mission::DayEvaluation> all = evaluation.days();
  if (interrupted) {
    // The day cut short counts in the totals only.
    for (const mission::DayEvaluation& d : evaluation.unfinished()) all.push_back(d);
  }
  for (std::size_t i = 0; i < all.size(); ++i) {
    const mission::DayEvaluation& d = all[i];
    people.add(d.people);
    prediction.add(d.prediction);
    hurt += d.hurt;
    if (i >= evaluation.days().size()) break;
    days += std::to_string(d.day + 1) + ',' + std::string(weekday_name(d.weekday)) + ',' +
            std::to_string(d.hurt) + ',' + cell(d.people.min_gap, kMetres) + ',' +
            io::format_fixed(d.people.within_intimate, kSeconds) + ',' +
            io::format_fixed(d.people.within_personal, kSeconds) + ',' +
            std::to_string(d.prediction.samples()) + ',' + std::to_string(d.prediction.positives()) + ',' +
            cell(d.prediction.brier(), kScore) + ',' + cell(d.prediction.auc(), kScore) + '\n';
  }

  std::string harms =
      "name,days_present,first_day,last_day,hurt,days_hurt,days_until_avoided,gone_day,days_until_reused,"
      "detour_after_gone_m\n";
  const auto day_number = [](const std::optional<std::int64_t>& day) {
    return day ? std::to_string(*day + 1) : std::string();
  };
  for (const mission::HarmEvaluation& h : evaluation.harms()) {
    harms += io::csv_field(h.name) + ',' + std::to_string(h.days_present) + ',' + day_number(h.first_day) +
             ',' + day_number(h.last_day) + ',' + std::to_string(h.hurt) + ',' + std::to_string(h.days_hurt) +
             ',' + cell(h.days_until_avoided, 0) + ',' + day_number(h.gone_day) + ',' +
             cell(h.days_until_reused, 0) + ',' + io::format_fixed(h.detour_after_gone, 1) + '\n';
  }

  nlohmann::ordered_json hours = nlohmann::ordered_json::array();
  for (int h : evaluation.scored_hours()) hours.push_back(h);
  nlohmann::ordered_json j;
  j["hurt"] = hurt;
  j["people"] = {{"min_gap_m", optional_json(people.min_gap)},
                 {"within_0_45_s", people.within_intimate},
                 {"within_1_2_s", people.within_personal}};
  j["prediction"] = {{"brier", optional_json(prediction.brier())},
                     {"auc", optional_json(prediction.auc())},
                     {"samples", prediction.samples()},
                     {"harm_samples", prediction.positives()},
                     {"scored_hours", hours},
                     {"reachable_cells", evaluation.reachable_cells()}};
  io::write_file_atomically(folder / run_files::kEvaluationDays, days);
  io::write_file_atomically(folder / run_files::kHarms, harms);
  io::write_file_atomically(folder / run_files::kEvaluation, j.dump(2) + "\n");
}

}  // namespace groundhog::app
