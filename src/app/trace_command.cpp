#include "trace_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <utility>

#include <nlohmann/json.hpp>

#include <groundhog/conditioning/cost_map.h>
#include <groundhog/core/input_error.h>
#include <groundhog/io/atomic_file.h>
#include <groundhog/io/text_format.h>
#include <groundhog/render/comparison_chart.h>
#include <groundhog/render/png.h>

#include "run_files.h"

namespace groundhog::app {
namespace {

namespace fs = std::filesystem;

int whole(const std::string& text, const std::string& what) {
  if (const std::optional<int> value = io::parse_number<int>(text)) return *value;
  throw InputError(what + (io::out_of_range<int>(text) ? ": out of range: '" : ": not a whole number: '") +
                   text + "'");
}

// A V of updates.csv: a finite number.
double finite(const std::string& text, const std::string& what) {
  const std::optional<double> value = io::parse_number<double>(text);
  if (!value || !std::isfinite(*value)) throw InputError(what + ": not a finite number: '" + text + "'");
  return *value;
}

// "12:30:05" [s]
double seconds_of(const std::string& clock, const std::string& where) {
  if (clock.size() != 8 || clock[2] != ':' || clock[5] != ':')
    throw InputError(where + ": not a clock: " + clock);
  return whole(clock.substr(0, 2), where) * 3600.0 + whole(clock.substr(3, 2), where) * 60.0 +
         whole(clock.substr(6, 2), where);
}

}  // namespace

int trace_cell(const TraceOptions& options) {
  const std::size_t comma = options.cell.find(',');
  if (comma == std::string::npos)
    throw InputError("--cell " + options.cell + ": give X,Y (as updates.csv's cell_x, cell_y)");
  const int cell_x = whole(options.cell.substr(0, comma), "--cell");
  const int cell_y = whole(options.cell.substr(comma + 1), "--cell");
  const fs::path folder = options.run;
  const fs::path updates_file = folder / run_files::kUpdates;
  if (!fs::exists(updates_file))
    throw InputError(folder.string() + ": no " + std::string(run_files::kUpdates) + ": not a run's folder");
  const auto records = io::parse_csv(io::read_file(updates_file));
  if (records.empty()) throw InputError(updates_file.string() + ":1: no header");
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < records[0].size(); ++i) column[records[0][i]] = i;
  for (const char* name :
       {"day", "weekday", "clock", "hour", "kind", "event", "cell_x", "cell_y", "v_before", "v_after"})
    if (!column.count(name)) throw InputError(updates_file.string() + ":1: no column " + name);
  const auto field = [&](const std::vector<std::string>& r, const char* name) -> const std::string& {
    return r.at(column.at(name));
  };
  const bool weekdays = column.count("layer_weekday") != 0;
  int days = 1;
  if (const fs::path summary = folder / run_files::kSummary; fs::exists(summary)) {
    std::optional<std::pair<int, int>> grid;  // columns and rows
    try {
      const nlohmann::json j = nlohmann::json::parse(io::read_file(summary));
      days = j.at("days").get<int>();
      grid = std::pair(j.at("grid").at("cols").get<int>(), j.at("grid").at("rows").get<int>());
    } catch (const std::exception&) {
    }
    if (grid && (cell_x < 0 || cell_y < 0 || cell_x >= grid->first || cell_y >= grid->second)) {
      throw InputError("--cell " + options.cell + ": off the run's grid of " + std::to_string(grid->first) +
                       " x " + std::to_string(grid->second) + " cells (0,0 to " +
                       std::to_string(grid->first - 1) + "," + std::to_string(grid->second - 1) + ")");
    }
  }

  // A layer's name: its hour (and weekday), or "every hour" for a cue of every hour.
  std::map<std::string, render::TraceSeries> layers;
  std::vector<std::string> order;
  std::string csv = "update,day,weekday,clock,time_s,hour,layer_weekday,kind,event,v_before,v_after\n";
  int n = 0;
  for (std::size_t r = 1; r < records.size(); ++r) {
    const auto& row = records[r];
    if (row.size() != records[0].size()) continue;
    const std::string where = updates_file.string() + ":" + std::to_string(r + 1);
    if (whole(field(row, "cell_x"), where) != cell_x || whole(field(row, "cell_y"), where) != cell_y)
      continue;
    const std::string& hour_text = field(row, "hour");
    if (options.hour && (hour_text.empty() || whole(hour_text, where) != *options.hour)) continue;
    const std::string weekday = weekdays ? row[column.at("layer_weekday")] : "";
    const int day = whole(field(row, "day"), where);
    const double time = (day - 1) * 86400.0 + seconds_of(field(row, "clock"), where);
    const std::string& kind = field(row, "kind");
    render::TracePoint p;
    p.day = time / 86400.0;
    p.v_before = finite(field(row, "v_before"), where + ": v_before");
    p.v_after = finite(field(row, "v_after"), where + ": v_after");
    p.kind = kind == "increase"   ? render::TracePoint::Kind::kIncrease
             : kind == "decrease" ? render::TracePoint::Kind::kDecrease
                                  : render::TracePoint::Kind::kErase;
    const std::string name = hour_text.empty() ? std::string("every hour")
                                               : (weekday.empty() ? "" : weekday + " ") +
                                                     conditioning::hours_text(whole(hour_text, where));
    if (!layers.count(name)) {
      order.push_back(name);
      layers[name].name = name;
    }
    layers[name].points.push_back(p);
    csv += std::to_string(++n) + ',' + field(row, "day") + ',' + field(row, "weekday") + ',' +
           field(row, "clock") + ',' + io::format_number(time) + ',' + hour_text + ',' + weekday + ',' +
           kind + ',' + field(row, "event") + ',' + field(row, "v_before") + ',' + field(row, "v_after") +
           '\n';
  }

  render::TraceChartSpec spec;
  spec.title = "V of cell " + std::to_string(cell_x) + "," + std::to_string(cell_y) +
               (options.hour ? ", " + conditioning::hours_text(*options.hour) : std::string()) + " (" +
               folder.filename().string() + ")";
  spec.days = days;
  for (const std::string& name : order) spec.series.push_back(std::move(layers[name]));
  const fs::path out = options.out.empty() ? folder : fs::path(options.out);
  std::error_code error;
  fs::create_directories(out, error);
  if (error) throw InputError("--out " + out.string() + ": cannot create the folder: " + error.message());
  std::string stem =
      std::string(run_files::kTracePrefix) + std::to_string(cell_x) + "_" + std::to_string(cell_y);
  if (options.hour) stem += "_h" + std::string(*options.hour < 10 ? "0" : "") + std::to_string(*options.hour);
  io::write_file_atomically(out / (stem + ".csv"), csv);
  io::write_file_atomically(out / (stem + ".png"), render::encode_png(render::render_trace_chart(spec)));
  std::printf("%d update%s of cell %d,%d in %zu layer%s: %s\n", n, n == 1 ? "" : "s", cell_x, cell_y,
              spec.series.size(), spec.series.size() == 1 ? "" : "s", (out / (stem + ".png")).c_str());
  return 0;
}

}  // namespace groundhog::app
