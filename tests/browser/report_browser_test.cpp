// report.html in a real browser: headless Chromium opens a run's report, the test steps it with the keys
// and the mouse as a user would, and reads from the page's DOM what it shows (label: browser).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "app/cli_support.h"
#include "browser/chromium.h"
#include "support/output_files.h"

namespace {

using groundhog::testing::Chromium;
using groundhog::testing::groundhog;
using groundhog::testing::png_width;
using groundhog::testing::read_csv;
using groundhog::testing::Result;
using groundhog::testing::scratch;
using ::testing::HasSubstr;

namespace fs = std::filesystem;
const fs::path kScenarios = fs::path(GROUNDHOG_SOURCE_DIR) / "scenarios";

// A V-map file the run wrote: vmaps/day<D>_<Www>_h<HH>.png.
struct VMapFile {
  int day = 0;
  int hour = 0;
  std::string src;  // as the page refers to it
};

std::vector<VMapFile> vmap_files(const fs::path& run) {
  std::vector<VMapFile> files;
  for (const auto& entry : fs::directory_iterator(run / "vmaps")) {
    const std::string name = entry.path().filename().string();
    VMapFile f;
    char weekday[4] = {};
    if (std::sscanf(name.c_str(), "day%d_%3s_h%d.png", &f.day, weekday, &f.hour) != 3) continue;
    f.src = "vmaps/" + name;
    files.push_back(f);
  }
  std::sort(files.begin(), files.end(), [](const VMapFile& a, const VMapFile& b) {
    return std::tie(a.day, a.hour) < std::tie(b.day, b.hour);
  });
  return files;
}

int hour_of(const std::string& clock) { return std::stoi(clock.substr(0, 2)); }

class Report : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::optional<fs::path> binary = Chromium::find();
    if (!binary) {
      const char* ci = std::getenv("CI");
      if (ci != nullptr && std::string(ci) == "true")
        FAIL()
            << "no Chromium: tools/install-deps.sh installs Debian's chromium with GROUNDHOG_WITH_BROWSER=1";
      GTEST_SKIP() << "no Chromium on the PATH (GROUNDHOG_CHROMIUM names one)";
    }
    dir_ = scratch(::testing::UnitTest::GetInstance()->current_test_info()->name());
    run_ = dir_ / "run";
    const Result r = groundhog("run " + (kScenarios / "office_week.yaml").string() +
                               " --days 2 --quiet --out " + run_.string());
    ASSERT_EQ(r.code, 0) << r.err;
    maps_ = vmap_files(run_);
    ASSERT_GE(maps_.size(), 4u);
    browser_.emplace(*binary, dir_);
  }

  std::string url(const std::string& hash = "") const {
    return "file://" + fs::absolute(run_ / "report.html").string() + hash;
  }

  // The picture the page shows, once it has loaded.
  std::string shown_src() {
    EXPECT_TRUE(browser_->wait_for("document.getElementById('vmap').complete"));
    return browser_->eval("document.getElementById('vmap').getAttribute('src')").get<std::string>();
  }

  int events_listed() { return browser_->eval("document.querySelectorAll('#events li').length").get<int>(); }

  // The rows of events.csv the V-map of a day and hour marks: those its hour's ticks read.
  int events_in(int day, int hour) const {
    int n = 0;
    for (const auto& row : read_csv(run_ / "events.csv"))
      n += std::stoi(row.at("day")) == day && hour_of(row.at("tick_clock")) == hour ? 1 : 0;
    return n;
  }

  fs::path dir_;
  fs::path run_;
  std::vector<VMapFile> maps_;
  std::optional<Chromium> browser_;
};

TEST_F(Report, OpensOnTheFirstVMapWithItsHoursEvents) {
  browser_->open(url());
  EXPECT_EQ(shown_src(), maps_[0].src);
  EXPECT_EQ(browser_->eval("document.getElementById('vmap').naturalWidth").get<std::uint32_t>(),
            png_width(run_ / maps_[0].src));
  EXPECT_EQ(events_listed(), events_in(maps_[0].day, maps_[0].hour));
}

TEST_F(Report, ArrowRightShowsTheNextHour) {
  browser_->open(url());
  ASSERT_EQ(shown_src(), maps_[0].src);
  browser_->press("ArrowRight");
  EXPECT_EQ(shown_src(), maps_[1].src);
  EXPECT_EQ(browser_->eval("document.getElementById('vmap').naturalWidth").get<std::uint32_t>(),
            png_width(run_ / maps_[1].src));
  char hours[32];
  std::snprintf(hours, sizeof hours, "%02d:00-%02d:00", maps_[1].hour, maps_[1].hour + 1);
  EXPECT_THAT(browser_->eval("document.getElementById('shown').textContent").get<std::string>(),
              HasSubstr(hours));
  EXPECT_EQ(events_listed(), events_in(maps_[1].day, maps_[1].hour));
  browser_->press("ArrowLeft");
  EXPECT_EQ(shown_src(), maps_[0].src);
}

TEST_F(Report, ArrowRightAfterADaysLastHourShowsTheNextDay) {
  const auto last =
      std::find_if(maps_.begin(), maps_.end(), [](const VMapFile& f) { return f.day == 2; }) - 1;
  ASSERT_GE(last - maps_.begin(), 0);
  browser_->open(url("#day=1&hour=" + std::to_string(last->hour)));
  ASSERT_EQ(shown_src(), last->src);
  browser_->press("ArrowRight");
  EXPECT_EQ(shown_src(), (last + 1)->src);
}

TEST_F(Report, ArrowDownShowsTheSameHourOfTheNextDay) {
  browser_->open(url());
  browser_->press("ArrowDown");
  const auto same = std::find_if(maps_.begin(), maps_.end(),
                                 [&](const VMapFile& f) { return f.day == 2 && f.hour == maps_[0].hour; });
  ASSERT_NE(same, maps_.end());
  EXPECT_EQ(shown_src(), same->src);
  browser_->press("ArrowUp");
  EXPECT_EQ(shown_src(), maps_[0].src);
}

// The slider takes the keys itself while it has the focus: one hour a press, not two.
TEST_F(Report, HourSliderStepsOneHourAPress) {
  browser_->open(url());
  browser_->eval("document.getElementById('hour-slider').focus()");
  browser_->press("ArrowRight");
  EXPECT_EQ(shown_src(), maps_[1].src);
}

TEST_F(Report, OpensAtTheDayAndHourItsLinkNames) {
  const VMapFile& chosen = maps_[maps_.size() - 2];
  browser_->open(url("#day=" + std::to_string(chosen.day) + "&hour=" + std::to_string(chosen.hour)));
  EXPECT_EQ(shown_src(), chosen.src);
  EXPECT_EQ(events_listed(), events_in(chosen.day, chosen.hour));
}

// The first update's cell, the day and hour of its V-map, and how many updates the cell has.
struct UpdatedCell {
  std::string x, y;
  int day = 0;
  int hour = 0;
  long updates = 0;
};

UpdatedCell first_updated_cell(const fs::path& run) {
  const auto updates = read_csv(run / "updates.csv");
  UpdatedCell c;
  if (updates.empty()) return c;
  c.x = updates[0].at("cell_x");
  c.y = updates[0].at("cell_y");
  c.day = std::stoi(updates[0].at("day"));
  c.hour = std::stoi(updates[0].at("hour"));
  c.updates = std::count_if(updates.begin(), updates.end(), [&](const auto& row) {
    return row.at("cell_x") == c.x && row.at("cell_y") == c.y;
  });
  return c;
}

// Where a cell's centre is drawn on the shown V-map: its pixel in the picture, worked out here from the
// picture's scale and origin as the renderer placed it; and, the map's frame scrolled to it, on the screen.
struct CellPoint {
  double picture_x = 0.0;  // [px of the displayed picture, from its corner]
  double picture_y = 0.0;
  double screen_x = 0.0;  // [CSS px of the viewport]
  double screen_y = 0.0;
};

CellPoint cell_point(Chromium& browser, const fs::path& run, const UpdatedCell& cell) {
  const nlohmann::json grid =
      nlohmann::json::parse(groundhog::testing::slurp(run / "summary.json")).at("grid");
  const nlohmann::json m = browser.eval(
      "(() => { const D = JSON.parse(document.getElementById('report-data').textContent);"
      " const img = document.getElementById('vmap');"
      " const m = D.maps.find((m) => img.getAttribute('src') === m.src);"
      " return {view: m.view, w: m.w, width: img.getBoundingClientRect().width}; })()");
  const double size = grid.at("cell_size_m").get<double>();
  const double x = grid.at("origin_x").get<double>() + (std::stoi(cell.x) + 0.5) * size;
  const double y = grid.at("origin_y").get<double>() + (std::stoi(cell.y) + 0.5) * size;
  const auto& view = m.at("view");
  const double scale = m.at("width").get<double>() / m.at("w").get<double>();
  CellPoint p;
  p.picture_x = (view[3].get<double>() + (x - view[0].get<double>()) * view[2].get<double>()) * scale;
  p.picture_y = (view[4].get<double>() + (view[1].get<double>() - y) * view[2].get<double>()) * scale;
  const nlohmann::json corner = browser.eval(
      "(() => { const f = document.getElementById('frame'); f.scrollLeft = " + std::to_string(p.picture_x) +
      " - f.clientWidth / 2; f.scrollTop = " + std::to_string(p.picture_y) +
      " - f.clientHeight / 2; f.scrollIntoView({block: 'nearest'});"
      " const r = document.getElementById('vmap').getBoundingClientRect(); return [r.left, r.top]; })()");
  p.screen_x = corner[0].get<double>() + p.picture_x;
  p.screen_y = corner[1].get<double>() + p.picture_y;
  return p;
}

// A click on a cell of the V-map shows that cell's V over the run, every one of its updates.
TEST_F(Report, ClickOnACellShowsItsTrace) {
  const UpdatedCell cell = first_updated_cell(run_);
  ASSERT_GT(cell.updates, 0);
  browser_->open(url("#day=" + std::to_string(cell.day) + "&hour=" + std::to_string(cell.hour)));
  ASSERT_THAT(shown_src(),
              HasSubstr("_h" + std::string(cell.hour < 10 ? "0" : "") + std::to_string(cell.hour)));
  const CellPoint p = cell_point(*browser_, run_, cell);
  browser_->click(p.screen_x, p.screen_y);
  ASSERT_TRUE(browser_->wait_for("document.getElementById('trace').dataset.cell"));
  EXPECT_EQ(browser_->eval("document.getElementById('trace').dataset.cell").get<std::string>(),
            cell.x + "," + cell.y);
  EXPECT_EQ(browser_->eval("Number(document.getElementById('trace').dataset.updates)").get<long>(),
            cell.updates);
  EXPECT_TRUE(browser_->eval("document.querySelector('#trace svg path') !== null").get<bool>());
  // A marker an update, each with its tooltip.
  EXPECT_EQ(browser_->eval("document.querySelectorAll('#trace svg title').length").get<long>(), cell.updates);
  // The clicked cell is outlined where it was clicked, on the picture (the page may have scrolled since).
  const nlohmann::json box = browser_->eval(
      "(() => { const r = document.getElementById('cell-box').getBoundingClientRect();"
      " const i = document.getElementById('vmap').getBoundingClientRect();"
      " return [r.left + r.width / 2 - i.left, r.top + r.height / 2 - i.top]; })()");
  EXPECT_NEAR(box[0].get<double>(), p.picture_x, 2.0);
  EXPECT_NEAR(box[1].get<double>(), p.picture_y, 2.0);
}

// Zoomed in, the picture is drawn four times its size in a frame that scrolls, and a click still finds its
// cell.
TEST_F(Report, ZoomedInAClickStillFindsItsCell) {
  const UpdatedCell cell = first_updated_cell(run_);
  ASSERT_GT(cell.updates, 0);
  browser_->open(url("#day=" + std::to_string(cell.day) + "&hour=" + std::to_string(cell.hour)));
  shown_src();
  browser_->eval(
      "(() => { const z = document.getElementById('zoom'); z.value = '4';"
      " z.dispatchEvent(new Event('change')); })()");
  EXPECT_EQ(browser_->eval("document.getElementById('vmap').getBoundingClientRect().width").get<double>(),
            4.0 * png_width(run_ / browser_->eval("document.getElementById('vmap').getAttribute('src')")
                                       .get<std::string>()));
  const CellPoint p = cell_point(*browser_, run_, cell);
  browser_->click(p.screen_x, p.screen_y);
  ASSERT_TRUE(browser_->wait_for("document.getElementById('trace').dataset.cell"));
  EXPECT_EQ(browser_->eval("document.getElementById('trace').dataset.cell").get<std::string>(),
            cell.x + "," + cell.y);
}

// Under the mouse, the page names the cell and its V in the shown V-map's layer: its last update's before
// the end of that V-map's day.
TEST_F(Report, HoverNamesTheCellAndItsV) {
  const UpdatedCell cell = first_updated_cell(run_);
  ASSERT_GT(cell.updates, 0);
  std::string v;
  for (const auto& row : read_csv(run_ / "updates.csv"))
    if (row.at("cell_x") == cell.x && row.at("cell_y") == cell.y && std::stoi(row.at("hour")) == cell.hour &&
        std::stoi(row.at("day")) <= cell.day)
      v = row.at("v_after");
  browser_->open(url("#day=" + std::to_string(cell.day) + "&hour=" + std::to_string(cell.hour)));
  shown_src();
  const CellPoint p = cell_point(*browser_, run_, cell);
  browser_->call("Input.dispatchMouseEvent", {{"type", "mouseMoved"}, {"x", p.screen_x}, {"y", p.screen_y}});
  char expected[64];
  std::snprintf(expected, sizeof expected, "cell %s,%s, V %.1f", cell.x.c_str(), cell.y.c_str(),
                std::stod(v));
  ASSERT_TRUE(browser_->wait_for("document.getElementById('hover').textContent.startsWith('cell')"));
  EXPECT_EQ(browser_->eval("document.getElementById('hover').textContent").get<std::string>(), expected);
}

// The cells most updated: ten at most, the most updated first, as updates.csv counts them.
TEST_F(Report, ListsTheCellsMostUpdated) {
  std::map<std::string, long> counts;
  for (const auto& row : read_csv(run_ / "updates.csv")) ++counts[row.at("cell_x") + "," + row.at("cell_y")];
  long most = 0;
  for (const auto& [cell, n] : counts) most = std::max(most, n);
  browser_->open(url());
  EXPECT_EQ(browser_->eval("document.querySelectorAll('#busiest tr').length - 1").get<std::size_t>(),
            std::min<std::size_t>(10, counts.size()));
  const std::string first =
      browser_->eval("document.querySelector('#busiest tr:nth-child(2) button').textContent")
          .get<std::string>();
  ASSERT_TRUE(first.starts_with("cell "));
  EXPECT_EQ(counts[first.substr(5)], most);
}

// Typing a link's view into the address bar of a loaded page shows it.
TEST_F(Report, FollowsAnAddressEditedOnThePage) {
  browser_->open(url());
  ASSERT_EQ(shown_src(), maps_[0].src);
  const VMapFile& chosen = maps_.back();
  browser_->eval("location.hash = '#day=" + std::to_string(chosen.day) +
                 "&hour=" + std::to_string(chosen.hour) + "'");
  ASSERT_TRUE(
      browser_->wait_for("document.getElementById('vmap').getAttribute('src') === '" + chosen.src + "'"));
  EXPECT_EQ(shown_src(), chosen.src);
}

// The events table lists every event of the run, whatever hours were drawn.
TEST_F(Report, ListsEveryEventOfTheRun) {
  browser_->open(url());
  EXPECT_EQ(browser_->eval("document.querySelectorAll('#event-table tr').length - 1").get<std::size_t>(),
            read_csv(run_ / "events.csv").size());
  browser_->eval(
      "(() => { const s = document.getElementById('event-scope'); s.value = 'hour';"
      " s.dispatchEvent(new Event('change')); })()");
  EXPECT_EQ(browser_->eval("document.querySelectorAll('#event-table tr').length - 1").get<int>(),
            events_in(maps_[0].day, maps_[0].hour));
}

// A cell typed off the grid is named as such, not traced as a cell without updates.
TEST_F(Report, SaysWhenATypedCellIsOffTheGrid) {
  browser_->open(url());
  browser_->eval(
      "(() => { document.getElementById('cell-input').value = '999 -3';"
      " document.getElementById('cell-form').requestSubmit(); })()");
  ASSERT_TRUE(browser_->wait_for("document.getElementById('cell-note').textContent !== ''"));
  EXPECT_THAT(browser_->eval("document.getElementById('cell-note').textContent").get<std::string>(),
              HasSubstr("999,-3 is off the grid"));
}

// Everything the page loads, stepping through every hour, comes from the run's folder.
TEST_F(Report, LoadsNothingFromOutsideItsFolder) {
  browser_->call("Network.enable");
  browser_->open(url());
  for (std::size_t i = 1; i < maps_.size(); ++i) browser_->press("ArrowRight");
  EXPECT_EQ(shown_src(), maps_.back().src);
  const std::string folder = "file://" + fs::absolute(run_).string() + "/";
  int requests = 0;
  for (const auto& e : browser_->take_events()) {
    if (e.at("method") != "Network.requestWillBeSent") continue;
    const std::string u = e.at("params").at("request").at("url");
    ++requests;
    EXPECT_TRUE(u.starts_with(folder)) << u;
  }
  EXPECT_GE(requests, static_cast<int>(maps_.size()));  // the page and its pictures
}

}  // namespace
