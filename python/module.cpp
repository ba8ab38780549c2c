// The Python module `groundhog._groundhog`: the library the command-line tool uses, for Python. Nothing is
// computed here that the library does not compute; this file only carries values across (docs/python.md).
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <regex>
#include <string>
#include <vector>

#include <groundhog/conditioning/conditioning_unit.h>
#include <groundhog/conditioning/event.h>
#include <groundhog/conditioning/learning_model.h>
#include <groundhog/conditioning/rescorla_wagner_model.h>
#include <groundhog/core/input_error.h>
#include <groundhog/io/model_file.h>
#include <groundhog/mission/calendar_truth.h>
#include <groundhog/mission/evaluation.h>
#include <groundhog/mission/navigator.h>
#include <groundhog/mission/run_observer.h>
#include <groundhog/mission/weekday_runner.h>
#include <groundhog/scenario/scenario.h>
#include <groundhog/sim/simulation.h>

#include "run_command.h"
#include "run_outputs.h"

namespace py = pybind11;
using namespace groundhog;

namespace {

// --- input errors: a Python exception that carries the file, line, column and key ---

PyObject* g_input_error = nullptr;

void raise_input_error(const std::string& message, const std::vector<std::string>& overrides = {}) {
  py::object error = py::reinterpret_borrow<py::object>(g_input_error)(message);
  // "file:line:column: key: reason", "file:line: reason" or just a reason.
  static const std::regex full(R"(^(.*?):(\d+):(\d+): ([A-Za-z_][\w.\[\]]*): (.*)$)");
  static const std::regex at_column(R"(^(.*?):(\d+):(\d+): (.*)$)");
  static const std::regex line_only(R"(^(.*?):(\d+): (.*)$)");
  static const std::regex key_reason(R"(^([A-Za-z_][\w.\[\]]*): (.*)$)");
  std::smatch m;
  py::object none = py::none();
  py::object file = none, line = none, column = none, key = none, reason = py::str(message);
  // An override's problem: "--set TEXT: key: reason", TEXT known, whatever it holds.
  std::string rest;
  for (const std::string& text : overrides) {
    const std::string prefix = "--set " + text + ": ";
    if (message.rfind(prefix, 0) == 0) rest = message.substr(prefix.size());
  }
  if (!rest.empty()) {
    if (std::regex_match(rest, m, key_reason)) {
      key = py::str(m[1].str());
      reason = py::str(m[2].str());
    } else {
      reason = py::str(rest);
    }
  } else if (std::regex_match(message, m, full)) {
    file = py::str(m[1].str());
    line = py::int_(std::stoi(m[2].str()));
    column = py::int_(std::stoi(m[3].str()));
    key = py::str(m[4].str());
    reason = py::str(m[5].str());
  } else if (std::regex_match(message, m, at_column)) {
    file = py::str(m[1].str());
    line = py::int_(std::stoi(m[2].str()));
    column = py::int_(std::stoi(m[3].str()));
    reason = py::str(m[4].str());
  } else if (std::regex_match(message, m, line_only)) {
    file = py::str(m[1].str());
    line = py::int_(std::stoi(m[2].str()));
    reason = py::str(m[3].str());
  }
  error.attr("file") = file;
  error.attr("line") = line;
  error.attr("column") = column;
  error.attr("key") = key;
  error.attr("reason") = reason;
  PyErr_SetObject(g_input_error, error.ptr());
}

// --- names ---

Weekday weekday_arg(const py::object& day) {
  if (py::isinstance<py::int_>(day)) {
    const int d = day.cast<int>();
    if (d < 0 || d >= kWeekdayCount)
      throw py::value_error("a weekday is 0 (Mon) to 4 (Fri), not " + std::to_string(d));
    return static_cast<Weekday>(d);
  }
  const std::string name = py::str(day);
  if (const auto w = parse_weekday(name)) return *w;
  throw py::value_error(
      "a weekday is Mon, Tue, Wed, Thu or Fri (the calendar has no weekends), or 0 to 4, not '" + name + "'");
}

// --- scenarios ---

struct Scenario {
  std::shared_ptr<const scenario::Scenario> s;
  std::vector<std::string> overrides;  // KEY=VALUE, as given
};

std::vector<scenario::Override> parsed(const std::vector<std::string>& overrides) {
  std::vector<scenario::Override> out;
  for (const std::string& text : overrides) out.push_back(scenario::parse_override(text));
  return out;
}

Scenario load(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  try {
    return {std::make_shared<const scenario::Scenario>(
                scenario::load_scenario(std::filesystem::absolute(path), parsed(overrides))),
            overrides};
  } catch (const InputError& e) {
    raise_input_error(e.what(), overrides);
    throw py::error_already_set();
  }
}

// The scenario as it was read (not the file as it is now), with more overrides.
Scenario reread(const Scenario& s, const std::vector<std::string>& more) {
  std::vector<std::string> all = s.overrides;
  all.insert(all.end(), more.begin(), more.end());
  try {
    return {std::make_shared<const scenario::Scenario>(
                scenario::parse_scenario(s.s->resolved, s.s->file, parsed(more))),
            all};
  } catch (const InputError& e) {
    raise_input_error(e.what(), more);
    throw py::error_already_set();
  }
}

py::dict grid_dict(const conditioning::Grid& g) {
  py::dict d;
  d["origin_x"] = g.origin().x();
  d["origin_y"] = g.origin().y();
  d["cell_size_m"] = g.cell_size();
  d["cols"] = g.cols();
  d["rows"] = g.rows();
  return d;
}

// --- memories ---

// What a model learned, with the configuration it learned under; a copy of the run's, made through the
// memory file's format (saving, loading and saving again gives the same bytes).
struct Memory {
  std::shared_ptr<const scenario::Scenario> scenario;
  std::shared_ptr<const conditioning::LearningModel> model;
};

Memory copy_of(const conditioning::LearningModel& model, const std::shared_ptr<const scenario::Scenario>& s) {
  return {s, app::model_of_memory(io::format_model(model), s->name + " (memory)", s->run)};
}

py::array_t<double> dense(const conditioning::CostMap& map) {
  const conditioning::Grid& g = map.grid;
  py::array_t<double> a({static_cast<py::ssize_t>(g.rows()), static_cast<py::ssize_t>(g.cols())});
  auto v = a.mutable_unchecked<2>();
  for (py::ssize_t r = 0; r < v.shape(0); ++r)
    for (py::ssize_t c = 0; c < v.shape(1); ++c) v(r, c) = 0.0;
  for (const conditioning::CostCell& cell : map.cells) v(cell.cell.y, cell.cell.x) = cell.v;
  return a;
}

py::array_t<double> layer(const Memory& m, int hour, const py::object& weekday) {
  if (hour < 0 || hour > 23) throw py::value_error("an hour is 0 to 23, not " + std::to_string(hour));
  const conditioning::ModelKind kind = m.model->kind();
  // The models that keep the thesis's layers: its rule, and Pearce-Hall's cues with their associability.
  if (kind != conditioning::ModelKind::kRescorlaWagner && kind != conditioning::ModelKind::kPearceHall) {
    throw py::value_error(
        "the model '" + std::string(conditioning::model_name(kind)) +
        "' keeps no V layers: ask memory.cost_map(weekday, hour) for what the planner reads");
  }
  const bool by_weekday = m.scenario->run.conditioning.keying == conditioning::LayerKeying::kWeekdayHour;
  if (by_weekday && weekday.is_none())
    throw py::value_error("this memory keys its layers by weekday and hour: give the weekday");
  if (!by_weekday && !weekday.is_none())
    throw py::value_error("this memory keys its layers by the hour alone: give no weekday");
  const Weekday day = by_weekday ? weekday_arg(weekday) : Weekday::kMonday;
  if (kind == conditioning::ModelKind::kPearceHall) {
    // Its cost map is the V of the layer of that moment.
    return dense(m.model->cost_map(WeekTime{0, day, hour * kSecondsPerHour}));
  }
  const conditioning::Memory& memory = conditioning::memory_of(*m.model);
  return dense(conditioning::layer_cost_map(memory, memory.layer_of(day, hour)));
}

py::array_t<double> cost_map(const Memory& m, const py::object& weekday, double hour, std::int64_t day) {
  if (!(hour >= 0.0 && hour < 24.0)) throw py::value_error("an hour of the day is in [0, 24)");
  // 1-based, as the outputs' days, the Simulation's info and export's --day count them.
  if (day < 1) throw py::value_error("day is the calendar's 1-based day: 1 or more");
  const WeekTime when{day - 1, weekday_arg(weekday), hour * kSecondsPerHour};
  return dense(m.model->cost_map(when));
}

// --- runs ---

// A table as columns: name -> list of values, in the order of the CSV file's columns.
using Table = std::vector<std::pair<std::string, py::list>>;

py::list& column(Table& t, const std::string& name) {
  for (auto& [n, values] : t)
    if (n == name) return values;
  t.emplace_back(name, py::list());
  return t.back().second;
}

py::object optional_number(const std::optional<double>& v) {
  return v ? py::object(py::float_(*v)) : py::object(py::float_(std::nan("")));
}

// Keeps every record of a run, as the CSV files have them (docs/outputs.md), full precision.
class Collector : public mission::RunObserver {
 public:
  explicit Collector(WorkCalendar calendar) : calendar_(calendar) {}

  // Called on the run's own thread alone, as every observer is.
  void on_update(const conditioning::Update& u) override { updates_.push_back(u); }
  void on_event(const mission::PlacedEvent& e) override { events_.push_back(e); }
  void on_errand(const mission::ErrandRecord& r) override { errands_.push_back(r); }
  void on_day_end(const mission::DayStats& d) override { days_.push_back(d); }

  // Converted with the GIL held.
  py::dict tables() const {
    py::dict out;
    out["days"] = columns(days_table());
    out["errands"] = columns(errands_table());
    out["events"] = columns(events_table());
    out["updates"] = columns(updates_table());
    return out;
  }

 private:
  static py::dict columns(const Table& t) {
    py::dict d;
    for (const auto& [name, values] : t) d[py::str(name)] = values;
    return d;
  }
  static void put_time(Table& t, const WeekTime& time, const char* clock) {
    column(t, "day").append(time.day + 1);
    column(t, "weekday").append(std::string(weekday_name(time.weekday)));
    column(t, clock).append(app::clock_text(time.second_of_day));
  }

  Table days_table() const {
    Table t;
    for (const char* name : {"day", "weekday", "errands", "errands_ok", "bumps", "dangers", "approaches",
                             "distance_m", "approached", "timeouts", "mean_errand_s", "path_over_shortest",
                             "replans", "updates", "off_grid_events"})
      column(t, name);
    for (const mission::DayStats& d : days_) {
      const io::DayRecord r = app::day_record(d);
      column(t, "day").append(r.day + 1);
      column(t, "weekday").append(std::string(weekday_name(r.weekday)));
      column(t, "errands").append(r.errands);
      column(t, "errands_ok").append(r.errands_ok);
      column(t, "bumps").append(r.bumps);
      column(t, "dangers").append(r.dangers);
      column(t, "approaches").append(r.approaches);
      column(t, "distance_m").append(r.distance);
      column(t, "approached").append(r.approached);
      column(t, "timeouts").append(r.timeouts);
      column(t, "mean_errand_s").append(optional_number(r.mean_errand_time));
      column(t, "path_over_shortest").append(optional_number(r.path_over_shortest));
      column(t, "replans").append(r.replans);
      column(t, "updates").append(r.updates);
      column(t, "off_grid_events").append(r.off_grid_events);
    }
    return t;
  }

  Table errands_table() const {
    Table t;
    for (const char* name : {"day", "weekday", "start", "end", "place", "status", "duration_s", "distance_m",
                             "shortest_m", "bumps", "replans"})
      column(t, name);
    for (const mission::ErrandRecord& r : errands_) {
      put_time(t, app::errand_start(calendar_, r), "start");
      column(t, "end").append(app::errand_end_text(r));
      column(t, "place").append(r.place);
      column(t, "status").append(std::string(mission::errand_status_name(r.status)));
      column(t, "duration_s").append(r.end - r.start);
      column(t, "distance_m").append(r.distance);
      column(t, "shortest_m").append(r.shortest);
      column(t, "bumps").append(r.bumps);
      column(t, "replans").append(r.replans);
    }
    return t;
  }

  Table events_table() const {
    Table t;
    for (const char* name : {"day", "weekday", "clock", "second", "event", "robot_x", "robot_y",
                             "robot_theta_deg", "tick_clock", "event_x", "event_y", "cell_x", "cell_y"})
      column(t, name);
    for (const mission::PlacedEvent& e : events_) {
      put_time(t, e.event.time, "clock");
      column(t, "second").append(e.event.time.second_of_day);
      column(t, "event").append(std::string(conditioning::event_name(e.event.type)));
      column(t, "robot_x").append(e.event.robot.x());
      column(t, "robot_y").append(e.event.robot.y());
      column(t, "robot_theta_deg").append(rad_to_deg(e.event.robot.theta));
      column(t, "tick_clock").append(app::clock_text(e.tick.second_of_day));
      column(t, "event_x").append(e.placed.position.x());
      column(t, "event_y").append(e.placed.position.y());
      column(t, "cell_x").append(e.placed.cell ? e.placed.cell->x : -1);
      column(t, "cell_y").append(e.placed.cell ? e.placed.cell->y : -1);
    }
    return t;
  }

  Table updates_table() const {
    Table t;
    for (const char* name : {"day", "weekday", "clock", "hour", "kind", "event", "cell_x", "cell_y",
                             "v_before", "v_after", "robot_x", "robot_y", "robot_theta_deg"})
      column(t, name);
    for (const conditioning::Update& u : updates_) {
      put_time(t, u.time, "clock");
      column(t, "hour").append(u.hour ? *u.hour : -1);
      column(t, "kind").append(std::string(conditioning::update_kind_name(u.kind)));
      column(t, "event").append(u.event ? std::string(conditioning::event_name(*u.event)) : std::string());
      column(t, "cell_x").append(u.cell.x);
      column(t, "cell_y").append(u.cell.y);
      column(t, "v_before").append(u.v_before);
      column(t, "v_after").append(u.v_after);
      column(t, "robot_x").append(u.robot.x());
      column(t, "robot_y").append(u.robot.y());
      column(t, "robot_theta_deg").append(rad_to_deg(u.robot.theta));
    }
    return t;
  }

  WorkCalendar calendar_;
  std::vector<conditioning::Update> updates_;
  std::vector<mission::PlacedEvent> events_;
  std::vector<mission::ErrandRecord> errands_;
  std::vector<mission::DayStats> days_;
};

py::dict run(const Scenario& scenario, std::optional<int> days, std::optional<std::uint64_t> seed,
             std::optional<std::filesystem::path> out, const Memory* memory) {
  // The scenario as it was read, then days and seed.
  std::vector<std::string> more;
  if (days) more.push_back("run.days=" + std::to_string(*days));
  if (seed) more.push_back("seed=" + std::to_string(*seed));
  const Scenario s = more.empty() ? scenario : reread(scenario, more);
  Collector collector(s.s->run.calendar());
  std::shared_ptr<const conditioning::LearningModel> learned;
  int code = 0;
  if (out) {
    app::RunOptions options;
    options.loaded = s.s;
    options.out = out->string();
    options.quiet = true;
    options.observer = &collector;
    options.on_finish = [&](const conditioning::LearningModel& model) {
      learned = copy_of(model, s.s).model;
    };
    if (memory) {
      options.memory_in_model = memory->model.get();
      options.memory_in_name = "(a groundhog.Memory given to run)";
    }
    py::gil_scoped_release release;
    code = app::run_scenario(options);
  } else {
    std::unique_ptr<conditioning::LearningModel> start;
    if (memory) start = app::model_of_memory(io::format_model(*memory->model), "memory", s.s->run);
    mission::WeekdayRunner runner(s.s->run, std::move(start));
    runner.set_observer(&collector);
    {
      py::gil_scoped_release release;
      runner.run();
    }
    learned = copy_of(runner.model(), s.s).model;
  }
  py::dict result = collector.tables();
  result["memory"] = py::cast(Memory{s.s, learned});
  result["scenario"] = py::cast(s);
  result["exit_code"] = code;
  return result;
}

// --- stepping ---

// One simulated robot, driven step by step by the caller's commands, learning as a run does (the
// conditioning unit ticks at every whole second with the events sensed since the last tick).
class Environment {
 public:
  Environment(const Scenario& scenario, double episode_s, int patch_radius)
      : scenario_(scenario), episode_s_(episode_s), patch_radius_(patch_radius) {
    if (!(episode_s > 0.0)) throw py::value_error("episode_s must be > 0");
    if (patch_radius < 0 || patch_radius > 100) throw py::value_error("patch_radius must be 0 to 100");
  }

  py::tuple reset(std::optional<std::uint64_t> seed, bool keep_memory) {
    const mission::RunConfig& run = scenario_.s->run;
    // A scenario's seed is at most the largest signed 64-bit number, as its file and outputs hold it.
    if (seed && *seed > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
      throw py::value_error("seed must be in 0.." + std::to_string(std::numeric_limits<std::int64_t>::max()) +
                            ", not " + std::to_string(*seed));
    }
    const std::uint64_t used = seed.value_or(run.seed);
    if (!unit_ || !keep_memory) {
      unit_ = std::make_unique<conditioning::ConditioningUnit>(
          run.conditioning, run.learning.pass, mission::make_run_model(run), run.learning.explore);
    } else {
      unit_->reset_robot_track();
    }
    sim_ = std::make_unique<sim::Simulation>(run.sim, used, run.calendar(), run.start());
    start_ = run.start();
    next_tick_ = std::ceil(start_);
    pending_.clear();
    refresh_cost();
    seed_ = used;
    return py::make_tuple(observation(), info({}));
  }

  py::tuple step(double v, double omega) {
    if (!sim_) throw py::value_error("call reset() before step()");
    if (!std::isfinite(v) || !std::isfinite(omega)) throw py::value_error("a command must be finite");
    std::vector<conditioning::Event> raised;
    {
      py::gil_scoped_release release;
      sim_->step({v, omega});
      const auto events = sim_->events();
      raised.assign(events.begin(), events.end());
      pending_.insert(pending_.end(), events.begin(), events.end());
      while (sim_->time() + 1e-9 >= next_tick_) {
        if (scenario_.s->run.learns())
          unit_->tick({scenario_.s->run.calendar().at(next_tick_), sim_->pose(), pending_});
        pending_.clear();
        next_tick_ += 1.0;
        refresh_cost();
      }
    }
    int hurt = 0;
    for (const conditioning::Event& e : raised)
      if (mission::hurts(e.type)) ++hurt;
    const bool truncated = sim_->time() - start_ >= episode_s_ - 1e-9;
    const double reward = hurt > 0 ? -static_cast<double>(hurt) : 0.0;  // not -0.0
    return py::make_tuple(observation(), reward, false, truncated, info(raised));
  }

  Memory memory() const {
    if (!unit_) throw py::value_error("call reset() first");
    return copy_of(unit_->model(), scenario_.s);
  }

 private:
  void refresh_cost() { cost_ = unit_->cost_map(sim_->now()); }

  py::dict observation() const {
    py::dict o;
    const Pose2 p = sim_->pose();
    o["pose"] = py::array_t<double>(3, std::array<double, 3>{p.x(), p.y(), p.theta}.data());
    const auto bumpers = sim_->world().bumpers();
    o["bumpers"] = py::array_t<bool>(3, bumpers.data());
    const auto wheels = sim_->world().wheels_over_hazard();
    o["wheel_drop"] = wheels[0] || wheels[1];
    const sim::DepthScan& scan = sim_->last_scan();
    o["depth"] = py::array_t<double>(static_cast<py::ssize_t>(scan.range.size()), scan.range.data());
    // V around the robot's cell in the map of this moment, rows of y, columns of x; outside the grid 0.
    const int side = 2 * patch_radius_ + 1;
    py::array_t<double> patch({side, side});
    auto a = patch.mutable_unchecked<2>();
    const conditioning::Grid& g = cost_.grid;
    const auto centre = g.cell_of(p.p_W);
    for (int r = 0; r < side; ++r)
      for (int c = 0; c < side; ++c) a(r, c) = 0.0;
    if (centre) {
      for (const conditioning::CostCell& cell : cost_.cells) {
        const int r = cell.cell.y - centre->y + patch_radius_;
        const int c = cell.cell.x - centre->x + patch_radius_;
        if (r >= 0 && r < side && c >= 0 && c < side) a(r, c) = cell.v;
      }
    }
    o["v_patch"] = patch;
    return o;
  }

  py::dict info(const std::vector<conditioning::Event>& raised) const {
    py::dict i;
    i["time_s"] = sim_->time();
    const WeekTime now = sim_->now();
    i["day"] = now.day + 1;
    i["weekday"] = std::string(weekday_name(now.weekday));
    i["clock"] = app::clock_text(now.second_of_day);
    py::list events;
    for (const conditioning::Event& e : raised) events.append(std::string(conditioning::event_name(e.type)));
    i["events"] = events;
    const Pose2 t = sim_->true_pose();
    i["true_pose"] = py::array_t<double>(3, std::array<double, 3>{t.x(), t.y(), t.theta}.data());
    i["seed"] = seed_;
    return i;
  }

  Scenario scenario_;
  double episode_s_;
  int patch_radius_;
  std::unique_ptr<conditioning::ConditioningUnit> unit_;
  std::unique_ptr<sim::Simulation> sim_;
  std::vector<conditioning::Event> pending_;
  conditioning::CostMap cost_;
  double start_ = 0.0;
  double next_tick_ = 0.0;
  std::uint64_t seed_ = 0;
};

}  // namespace

PYBIND11_MODULE(_groundhog, m) {
  m.doc() = "groundhog: a mobile robot that learns by classical conditioning where and when it gets hurt";
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  g_input_error = input_error.ptr();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise_input_error(e.what());
    }
  });

  py::class_<Scenario>(m, "Scenario")
      .def_property_readonly("name", [](const Scenario& s) { return s.s->name; })
      .def_property_readonly("file", [](const Scenario& s) { return s.s->file.string(); })
      .def_property_readonly("days", [](const Scenario& s) { return s.s->run.days; })
      .def_property_readonly("seed", [](const Scenario& s) { return s.s->run.seed; })
      .def_property_readonly("overrides", [](const Scenario& s) { return s.overrides; })
      .def_property_readonly("resolved", [](const Scenario& s) { return s.s->resolved; })
      .def_property_readonly("grid", [](const Scenario& s) { return grid_dict(s.s->run.grid); })
      .def_property_readonly(
          "model",
          [](const Scenario& s) { return std::string(conditioning::model_name(s.s->run.learning.model)); })
      .def_property_readonly("places",
                             [](const Scenario& s) {
                               py::dict d;
                               for (const auto& [name, pose] : s.s->places)
                                 d[py::str(name)] =
                                     py::make_tuple(pose.x(), pose.y(), rad_to_deg(pose.theta));
                               return d;
                             })
      .def("__repr__", [](const Scenario& s) {
        return "<groundhog.Scenario '" + s.s->name + "' from " + s.s->file.string() + ">";
      });

  py::class_<Memory>(m, "Memory")
      .def_property_readonly(
          "model", [](const Memory& mem) { return std::string(conditioning::model_name(mem.model->kind())); })
      .def_property_readonly("grid", [](const Memory& mem) { return grid_dict(mem.scenario->run.grid); })
      .def_property_readonly("keying",
                             [](const Memory& mem) {
                               return mem.scenario->run.conditioning.keying ==
                                              conditioning::LayerKeying::kHourOfDay
                                          ? "hour_of_day"
                                          : "weekday_hour";
                             })
      .def_property_readonly("stored_count", [](const Memory& mem) { return mem.model->stored_count(); })
      .def("layer", &layer, py::arg("hour"), py::arg("weekday") = py::none())
      .def("cost_map", &cost_map, py::arg("weekday"), py::arg("hour"), py::arg("day") = 1)
      .def("save",
           [](const Memory& mem, const std::filesystem::path& path) { io::save_model(*mem.model, path); })
      .def("__repr__", [](const Memory& mem) {
        return "<groundhog.Memory of " + std::string(conditioning::model_name(mem.model->kind())) + ", " +
               std::to_string(mem.model->stored_count()) + " cells>";
      });

  m.def("_load_scenario", &load, py::arg("path"), py::arg("overrides"));
  m.def(
      "_load_memory",
      [](const std::filesystem::path& path, const Scenario& s) {
        const mission::RunConfig& run = s.s->run;
        return Memory{
            s.s, io::load_model(path, run.learning, run.conditioning, run.grid, mission::model_truth(run))};
      },
      py::arg("path"), py::arg("scenario"));
  m.def("_run", &run, py::arg("scenario"), py::arg("days"), py::arg("seed"), py::arg("out"),
        py::arg("memory"));

  py::class_<Environment>(m, "_Environment")
      .def(py::init<const Scenario&, double, int>(), py::arg("scenario"), py::arg("episode_s"),
           py::arg("patch_radius"))
      .def("reset", &Environment::reset, py::arg("seed"), py::arg("keep_memory"))
      .def("step", &Environment::step, py::arg("v"), py::arg("omega"))
      .def("memory", &Environment::memory);
}
