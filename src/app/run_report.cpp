#include "run_report.h"

#include <cmath>
#include <map>

#include <groundhog/conditioning/learning_model.h>
#include <groundhog/io/atomic_file.h>
#include <groundhog/io/days_file.h>
#include <groundhog/io/text_format.h>

#include "report_html.h"
#include "run_files.h"
#include "run_outputs.h"
#include "run_report_script.h"

namespace groundhog::app {
namespace {

namespace fs = std::filesystem;
using report_html::escape;

// V to a millionth, as updates.csv has it.
double rounded(double v) { return std::round(v * 1e6) / 1e6; }

std::string number_text(const nlohmann::ordered_json& j) {
  return j.is_number_float() ? io::format_fixed(j.get<double>(), 1) : j.dump();
}

std::string summary_section(const nlohmann::ordered_json& s) {
  struct Row {
    const char* key;
    const char* title;
  };
  constexpr Row kTotals[] = {{"errands_ok", "errands done"},
                             {"errands", "errands set"},
                             {"timeouts", "time-outs"},
                             {"bumps", "bumps"},
                             {"dangers", "dangers"},
                             {"approaches", "approaches"},
                             {"approached", "approached"},
                             {"distance_m", "driven [m]"},
                             {"replans", "replans"},
                             {"updates", "changes of V"},
                             {"memory_cells", "cells remembered"}};
  std::string out = "<h2>Summary</h2>\n<table class=\"summary\">\n";
  const nlohmann::ordered_json& totals = s.at("totals");
  for (const Row& row : kTotals)
    if (totals.contains(row.key))
      out += std::string("<tr><th>") + row.title + "</th><td class=\"num\">" +
             number_text(totals.at(row.key)) + "</td></tr>\n";
  out += "</table>\n";
  return out;
}

// The scenario file and its overrides, as resolved_scenario.yaml's first line names them.
std::string read_as(const std::string& resolved) {
  if (resolved.rfind("# ", 0) != 0) return {};
  return resolved.substr(2, resolved.find('\n') - 2);
}

std::string header(const nlohmann::ordered_json& s, const scenario::Scenario& scenario) {
  const nlohmann::ordered_json& start = s.at("start");
  std::string facts = "seed " + s.at("seed").dump() + " · " + s.at("days").dump() + " of " +
                      s.at("days_requested").dump() + " weekdays from day " + start.at("day").dump() + ", " +
                      start.at("weekday").get<std::string>() + " " + start.at("time").get<std::string>() +
                      " · ";
  facts += conditioning::model_name(scenario.run.learning.model);
  if (!s.at("conditioning_enabled").get<bool>()) facts += " (conditioning off)";
  facts +=
      " · layers " + s.at("keying").get<std::string>() + " · groundhog " + s.at("version").get<std::string>();
  // The commit in an element of its own: tools/same-outputs.sh compares the page without it.
  std::string out = "<header>\n<h1>" + escape(s.at("scenario").get<std::string>()) + "</h1>\n<p>" +
                    escape(facts) + " <span class=\"commit\">(" + escape(s.at("commit").get<std::string>()) +
                    ")</span></p>\n";
  if (const std::string read = read_as(scenario.resolved); !read.empty())
    out += "<p>" + escape(read) + " (<a href=\"" + std::string(run_files::kResolvedScenario) + "\">" +
           std::string(run_files::kResolvedScenario) + "</a>)</p>\n";
  if (s.contains("memory_in"))
    out += "<p>It continues the memory " + escape(s.at("memory_in").get<std::string>()) + ".</p>\n";
  if (s.at("interrupted").get<bool>())
    out += "<p><strong>Interrupted:</strong> the outputs hold what was done until then.</p>\n";
  return out + "</header>\n";
}

constexpr std::string_view kViewer = R"html(
<h2>V-maps</h2>
<p class="muted" id="no-maps" hidden>This run drew no V-maps: @WHY@. The events and the traces below still
show where it was hurt and any cell's V.</p>
<div id="viewer">
<div class="controls">
  <span id="shown"></span>
  <label>day <input type="range" id="day-slider" min="0" max="0" value="0"></label>
  <label>hour <input type="range" id="hour-slider" min="0" max="0" value="0"></label>
  <label>zoom <select id="zoom"><option value="fit">fit</option><option value="1">100 %</option>
  <option value="2">200 %</option><option value="4">400 %</option></select></label>
  <span class="muted">keys: ← → hour, ↑ ↓ day; click a cell for its V over the run</span>
</div>
<div class="viewer">
  <div class="map"><div class="frame" id="frame"><img id="vmap" alt="V-map"><div id="cell-box"></div></div>
  <div id="hover" class="muted">&nbsp;</div></div>
  <aside><h3 id="events-title"></h3><ol id="events"></ol></aside>
</div>
<h3>Day × hour</h3>
<div class="scroll"><table class="hours" id="hours"></table></div>
</div>
<h2>V of one cell</h2>
<form id="cell-form">cell <input id="cell-input" size="8" placeholder="X,Y"> <button>show</button>
<span class="muted">(cell indices as in updates.csv)</span>
<label class="muted"><input type="checkbox" id="trace-fit"> fit the time axis to the cell's updates</label></form>
<p id="cell-note" class="muted"></p>
<div id="trace"></div>
<h3>The cells most updated</h3>
<div class="scroll"><table id="busiest"></table></div>
<h2>Events</h2>
<p class="controls"><label>show <select id="event-scope"><option value="all">every day</option>
<option value="day">the day shown</option><option value="hour">the hour shown</option></select></label>
<label>type <select id="event-type"><option value="">any</option></select></label>
<span id="event-count" class="muted"></span></p>
<div class="scroll events-table"><table id="event-table"></table></div>
)html";

}  // namespace

RunReport::RunReport(const scenario::Scenario& scenario) : scenario_(scenario) {}

void RunReport::on_update(const conditioning::Update& u) {
  const auto event = u.event ? static_cast<int>(*u.event) : -1;
  updates_.push_back({static_cast<double>(u.time.day) * kSecondsPerDay + u.time.second_of_day,
                      u.hour.value_or(-1), u.weekday ? static_cast<int>(*u.weekday) : -1, u.kind, event,
                      u.cell, u.v_before, u.v_after});
}

void RunReport::on_progress(double /*t*/, const mission::DayStats& today) { today_ = today; }

void RunReport::on_event(const mission::PlacedEvent& e) {
  events_.push_back({e.tick.day, e.tick.hour(), e.event.time.second_of_day, e.event.type, e.placed.cell});
}

void RunReport::write(const fs::path& folder, const nlohmann::ordered_json& summary,
                      const std::vector<mission::DayStats>& days, const std::vector<DrawnVMap>& vmaps) const {
  nlohmann::ordered_json data;
  data["grid"] = summary.at("grid");
  data["top"] = scenario_.run.conditioning.lambda_present;
  // Whether a cell's V in a layer is its last update's, as the page reads it under the mouse: not for
  // models whose V decays between updates or that sum cues of several layers.
  data["v_from_updates"] = scenario_.run.learning.model == conditioning::ModelKind::kRescorlaWagner ||
                           scenario_.run.learning.model == conditioning::ModelKind::kPearceHall;
  data["keyed_by_weekday"] = scenario_.run.conditioning.keying == conditioning::LayerKeying::kWeekdayHour;
  data["weekday_names"] = nlohmann::ordered_json::array();
  for (int w = 0; w < kWeekdayCount; ++w)
    data["weekday_names"].push_back(std::string(weekday_name(static_cast<Weekday>(w))));
  // By the type's value, which the updates' event column holds.
  data["event_names"] = nlohmann::ordered_json::array();
  for (conditioning::EventType type : conditioning::kAllEventTypes)
    data["event_names"][static_cast<std::size_t>(type)] = std::string(conditioning::event_name(type));
  data["days"] = nlohmann::ordered_json::array();
  for (const mission::DayStats& d : days)
    data["days"].push_back({{"day", d.day + 1}, {"weekday", std::string(weekday_name(d.weekday))}});
  // An interrupted run's day cut short: its events and updates are the page's too.
  if (summary.at("interrupted").get<bool>() && today_ && (days.empty() || today_->day > days.back().day))
    data["days"].push_back({{"day", today_->day + 1},
                            {"weekday", std::string(weekday_name(today_->weekday))},
                            {"cut_short", true}});
  data["maps"] = nlohmann::ordered_json::array();
  for (const DrawnVMap& m : vmaps) {
    const render::ViewTransform& t = m.transform;
    data["maps"].push_back(
        {{"day", m.day + 1},
         {"weekday", std::string(weekday_name(m.weekday))},
         {"hour", m.hour},
         {"src", m.file},
         {"w", m.width},
         {"h", m.height},
         {"view",
          {t.view().min().x(), t.view().max().y(), t.pixels_per_metre(), t.top_left().x(), t.top_left().y()}},
         {"plot", {m.plot.x, m.plot.y, m.plot.width, m.plot.height}}});
  }
  data["events"] = nlohmann::ordered_json::array();
  for (const EventRow& e : events_) {
    nlohmann::ordered_json row = {e.day + 1, e.hour, std::floor(e.sensed_s * 1000.0) / 1000.0,
                                  std::string(conditioning::event_name(e.type))};
    if (e.cell) {
      row.push_back(e.cell->x);
      row.push_back(e.cell->y);
    } else {
      row.push_back(nullptr);
      row.push_back(nullptr);
    }
    data["events"].push_back(std::move(row));
  }
  // Per cell, in the order of updates.csv: time, hour, weekday, kind, V before, V after, event.
  std::map<std::pair<int, int>, nlohmann::ordered_json> cells;
  for (const UpdateRow& u : updates_) {
    cells[{u.cell.x, u.cell.y}].push_back({u.time_s, u.hour, u.weekday, static_cast<int>(u.kind),
                                           rounded(u.v_before), rounded(u.v_after), u.event});
  }
  data["updates"] = nlohmann::ordered_json::object();
  for (auto& [cell, rows] : cells)
    data["updates"][std::to_string(cell.first) + "," + std::to_string(cell.second)] = std::move(rows);

  std::string viewer(kViewer);
  const std::string why = scenario_.pictures.vmaps_end_of_day
                              ? "no hour the robot worked in held any V"
                              : "the scenario turns them off (<code>pictures.vmaps: none</code>)";
  viewer.replace(viewer.find("@WHY@"), 5, why);
  std::string body = header(summary, scenario_) + "<main>\n" + viewer;
  body += "<div class=\"overview\">\n<div>" + summary_section(summary) + "</div>\n";
  if (fs::exists(folder / run_files::kLearningCurve))
    body += "<div><h2>Learning curve</h2>\n<img id=\"curve\" src=\"" +
            std::string(run_files::kLearningCurve) + "\" alt=\"learning curve\"></div>\n";
  body += "</div>\n";
  std::string csv(io::kDaysHeader);
  for (const mission::DayStats& d : days) csv += io::format_day(day_record(d));
  body += "<h2>Days</h2>\n" + report_html::csv_table(csv);
  body += "<h2>Files</h2>\n<ul>\n";
  for (const std::string_view name : run_files::kAll)
    if (name != run_files::kReport && fs::exists(folder / name))
      body += "<li><a href=\"" + std::string(name) + "\">" + std::string(name) + "</a></li>\n";
  body += "</ul>\n<p class=\"muted\">docs/report.md says what this page shows.</p>\n</main>\n";
  body +=
      "<script type=\"application/json\" id=\"report-data\">" +
      report_html::script_safe(data.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace)) +
      "</script>\n";
  io::write_file_atomically(
      folder / run_files::kReport,
      report_html::page(summary.at("scenario").get<std::string>() + " - groundhog report", body,
                        kRunReportScript, kRunReportStyle));
}

}  // namespace groundhog::app
