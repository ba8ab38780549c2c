// report.html in a real browser: headless Chromium opens a run's report, the test steps it with the keys
// and the mouse as a user would, and reads from the page's DOM what it shows (label: browser).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "app/cli_support.h"
#include "browser/chromium.h"
#include "support/output_files.h"

namespace {

using groundhog::testing::Chromium;
using groundhog::testing::groundhog;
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

// A PNG's width from its IHDR chunk [px].
int png_width(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  unsigned char header[24] = {};
  in.read(reinterpret_cast<char*>(header), sizeof header);
  return (header[16] << 24) | (header[17] << 16) | (header[18] << 8) | header[19];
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
  EXPECT_EQ(browser_->eval("document.getElementById('vmap').naturalWidth").get<int>(),
            png_width(run_ / maps_[0].src));
  EXPECT_EQ(events_listed(), events_in(maps_[0].day, maps_[0].hour));
}

TEST_F(Report, ArrowRightShowsTheNextHour) {
  browser_->open(url());
  ASSERT_EQ(shown_src(), maps_[0].src);
  browser_->press("ArrowRight");
  EXPECT_EQ(shown_src(), maps_[1].src);
  EXPECT_EQ(browser_->eval("document.getElementById('vmap').naturalWidth").get<int>(),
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

// A click on a cell of the V-map shows that cell's V over the run, every one of its updates. Where to click
// is worked out here from the picture's scale and origin, the way the renderer placed the cell.
TEST_F(Report, ClickOnACellShowsItsTrace) {
  const auto updates = read_csv(run_ / "updates.csv");
  ASSERT_FALSE(updates.empty());
  const std::string cell_x = updates[0].at("cell_x");
  const std::string cell_y = updates[0].at("cell_y");
  const int day = std::stoi(updates[0].at("day"));
  const int hour = std::stoi(updates[0].at("hour"));
  const auto count = std::count_if(updates.begin(), updates.end(), [&](const auto& row) {
    return row.at("cell_x") == cell_x && row.at("cell_y") == cell_y;
  });
  browser_->open(url("#day=" + std::to_string(day) + "&hour=" + std::to_string(hour)));
  ASSERT_THAT(shown_src(), HasSubstr("_h" + std::string(hour < 10 ? "0" : "") + std::to_string(hour)));
  const nlohmann::json grid =
      nlohmann::json::parse(groundhog::testing::slurp(run_ / "summary.json")).at("grid");
  const nlohmann::json m = browser_->eval(
      "(() => { const D = JSON.parse(document.getElementById('report-data').textContent);"
      " const img = document.getElementById('vmap'); const r = img.getBoundingClientRect();"
      " const m = D.maps.find((m) => img.getAttribute('src') === m.src);"
      " return {view: m.view, w: m.w, left: r.left, top: r.top, width: r.width}; })()");
  const double x =
      grid.at("origin_x").get<double>() + (std::stoi(cell_x) + 0.5) * grid.at("cell_size_m").get<double>();
  const double y =
      grid.at("origin_y").get<double>() + (std::stoi(cell_y) + 0.5) * grid.at("cell_size_m").get<double>();
  const auto& view = m.at("view");
  const double scale = m.at("width").get<double>() / m.at("w").get<double>();
  const double px = view[3].get<double>() + (x - view[0].get<double>()) * view[2].get<double>();
  const double py = view[4].get<double>() + (view[1].get<double>() - y) * view[2].get<double>();
  browser_->click(m.at("left").get<double>() + px * scale, m.at("top").get<double>() + py * scale);
  ASSERT_TRUE(browser_->wait_for("document.getElementById('trace').dataset.cell"));
  EXPECT_EQ(browser_->eval("document.getElementById('trace').dataset.cell").get<std::string>(),
            cell_x + "," + cell_y);
  EXPECT_EQ(browser_->eval("Number(document.getElementById('trace').dataset.updates)").get<long>(), count);
  EXPECT_TRUE(browser_->eval("document.querySelector('#trace svg path') !== null").get<bool>());
  // The clicked cell is outlined where it was clicked, on the picture (the page may have scrolled since).
  const nlohmann::json box = browser_->eval(
      "(() => { const r = document.getElementById('cell-box').getBoundingClientRect();"
      " const i = document.getElementById('vmap').getBoundingClientRect();"
      " return [r.left + r.width / 2 - i.left, r.top + r.height / 2 - i.top]; })()");
  EXPECT_NEAR(box[0].get<double>(), px * scale, 2.0);
  EXPECT_NEAR(box[1].get<double>(), py * scale, 2.0);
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
