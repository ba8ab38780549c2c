#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>
#include <tuple>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <groundhog/core/input_error.h>
#include <groundhog/render/comparison_chart.h>

#include "pixels.h"

namespace groundhog::render {
namespace {

using pixel_probe::channel_distance;
using pixel_probe::count_in;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr Bgr kWhite{255, 255, 255};

// The band's tint on white: a fifth of the series' colour.
Bgr tint_of(Bgr colour) {
  const auto channel = [](std::uint8_t c) {
    return static_cast<std::uint8_t>(std::lround(255 + 0.2 * (c - 255)));
  };
  return {channel(colour.b), channel(colour.g), channel(colour.r)};
}

// A series of `days` days, the same mean and band on each.
BandSeries flat_series(const char* name, int days, double mean, double low, double high) {
  return {name, std::vector<double>(days, mean), std::vector<double>(days, low),
          std::vector<double>(days, high), -1};
}

BandChartSpec one_series_spec(const BandSeries& series) {
  BandChartSpec spec;
  spec.title = "test";
  spec.y_title = "value";
  spec.series = {series};
  return spec;
}

int column(double x) { return static_cast<int>(std::floor(x)); }
int row(double y) { return static_cast<int>(std::floor(y)); }

// The rows of a column, inside the plot, whose pixel is near a colour: first and last, or -1, -1.
std::pair<int, int> rows_near(const Image& image, const PixelRect& plot, int x, Bgr colour, int tolerance) {
  int top = -1;
  int bottom = -1;
  for (int y = plot.y + 1; y < plot.y + plot.height - 1; ++y) {
    if (channel_distance(image.at(x, y), colour) > tolerance) continue;
    if (top < 0) top = y;
    bottom = y;
  }
  return {top, bottom};
}

// Pixels darker than mid-grey in a rectangle: text and whiskers.
int dark_in(const Image& image, const PixelRect& rect) {
  int count = 0;
  for (int y = rect.y; y < rect.y + rect.height; ++y) {
    for (int x = rect.x; x < rect.x + rect.width; ++x) count += luma(image.at(x, y)) < 100.0;
  }
  return count;
}

// The picture is the size asked, its plot inside it and the legend right of the plot.
TEST(BandChart, HasTheSizeAsked) {
  BandChartSpec spec = one_series_spec(flat_series("a", 10, 5.0, 4.0, 6.0));
  spec.width = 800;
  spec.height = 500;
  const BandChartPicture picture = render_band_chart(spec);
  EXPECT_EQ(picture.image.width, 800);
  EXPECT_EQ(picture.image.height, 500);
  EXPECT_GE(picture.plot.x, 0);
  EXPECT_LE(picture.plot.x + picture.plot.width, 800);
  EXPECT_LE(picture.plot.y + picture.plot.height, 500);
  EXPECT_GT(picture.plot.width, 400);
  EXPECT_GT(picture.legend.x, picture.plot.x + picture.plot.width);
  EXPECT_LE(picture.legend.x + picture.legend.width, 800);
}

// A band's tint fills the rows from its high edge to its low edge, and no others.
TEST(BandChart, BandLiesBetweenLowAndHigh) {
  const BandChartPicture picture = render_band_chart(one_series_spec(flat_series("a", 10, 5.0, 3.0, 8.0)));
  const Bgr tint = tint_of(picture.colours[0]);
  for (const double day : {2.3, 4.6, 7.7}) {  // clear of the day grid lines and markers
    const auto [top, bottom] = rows_near(picture.image, picture.plot, column(picture.x_of(day)), tint, 4);
    ASSERT_GE(top, 0) << day;
    EXPECT_GE(top, row(picture.y_of(8.0)) - 1) << day;
    EXPECT_LE(top, row(picture.y_of(8.0)) + 2) << day;
    EXPECT_LE(bottom, row(picture.y_of(3.0)) + 1) << day;
    EXPECT_GE(bottom, row(picture.y_of(3.0)) - 2) << day;
  }
}

// The mean is drawn in the series' colour where it is.
TEST(BandChart, MeanShowsInItsColour) {
  BandSeries series = flat_series("a", 6, 0.0, 0.0, 0.0);
  series.mean = {1.0, 4.0, 2.0, 6.0, 3.0, 5.0};
  series.low = series.high = {};
  const BandChartPicture picture = render_band_chart(one_series_spec(series));
  for (int d = 1; d <= 6; ++d) {
    const Bgr at = picture.image.at(column(picture.x_of(d)), row(picture.y_of(series.mean[d - 1])));
    EXPECT_LE(channel_distance(at, picture.colours[0]), 30) << "day " << d;
  }
}

// Series get distinct colours, the palette's in order, unless one asks for another.
TEST(BandChart, SeriesHaveDistinctColours) {
  BandChartSpec spec;
  for (int k = 0; k < 6; ++k) spec.series.push_back(flat_series("s", 5, k, k - 0.5, k + 0.5));
  spec.series[5].colour = 0;
  const BandChartPicture picture = render_band_chart(spec);
  ASSERT_EQ(picture.colours.size(), 6u);
  std::set<std::tuple<int, int, int>> seen;
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(picture.colours[k], series_colour(k));
    seen.insert({picture.colours[k].b, picture.colours[k].g, picture.colours[k].r});
  }
  EXPECT_EQ(seen.size(), 5u);
  EXPECT_EQ(picture.colours[5], series_colour(0));
}

// The palette comes round again after its seven colours.
// Nine distinct colours, one for each learning model, then round again.
TEST(BandChart, PaletteCycles) {
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < i; ++j) EXPECT_NE(series_colour(i), series_colour(j)) << i << " " << j;
  EXPECT_EQ(series_colour(9), series_colour(0));
}

// The legend shows each series' colour in a row of its own, with its name in dark text.
TEST(BandChart, LegendNamesEverySeries) {
  BandChartSpec spec;
  spec.series = {flat_series("first", 5, 1.0, 0.5, 1.5), flat_series("second", 5, 2.0, 1.5, 2.5),
                 flat_series("third", 5, 3.0, 2.5, 3.5)};
  const BandChartPicture picture = render_band_chart(spec);
  const PixelRect& legend = picture.legend;
  ASSERT_GT(legend.height, 0);
  const int row_height = (legend.height - 12) / 3;
  for (int k = 0; k < 3; ++k) {
    const PixelRect entry{legend.x, legend.y + 6 + k * row_height, legend.width, row_height};
    EXPECT_GT(count_in(picture.image, entry, picture.colours[k]), 20) << k;
    const PixelRect name{legend.x + 40, entry.y, legend.width - 40, entry.height};
    EXPECT_GT(dark_in(picture.image, name), 30) << k;
  }
}

// A series whose bands are all undefined draws just what a series without bands does: its mean alone.
TEST(BandChart, UndefinedBandDrawsNone) {
  BandSeries undefined = flat_series("a", 8, 5.0, kNaN, kNaN);
  BandSeries bare = undefined;
  bare.low = bare.high = {};
  const BandChartPicture picture = render_band_chart(one_series_spec(undefined));
  EXPECT_EQ(picture.image, render_band_chart(one_series_spec(bare)).image);
  EXPECT_GT(count_in(picture.image, picture.plot, picture.colours[0]), 200);
  const BandChartPicture banded = render_band_chart(one_series_spec(flat_series("a", 8, 5.0, 4.0, 6.0)));
  EXPECT_GT(count_in(banded.image, banded.plot, tint_of(banded.colours[0]), 3), 2000);
}

// A day whose band stands alone gets a whisker from its low to its high end, in its column only.
TEST(BandChart, LoneBandDayGetsWhisker) {
  BandSeries series = flat_series("a", 7, 5.0, kNaN, kNaN);
  series.low[3] = 2.0;
  series.high[3] = 9.0;
  const BandChartPicture picture = render_band_chart(one_series_spec(series));
  const int x = column(picture.x_of(4.0));
  int whisker = 0;
  for (int y = row(picture.y_of(9.0)) + 2; y < row(picture.y_of(2.0)) - 1; ++y) {
    const Bgr c = picture.image.at(x, y);
    whisker += c != kWhite && channel_distance(c, picture.colours[0]) < 140;
  }
  EXPECT_GT(whisker, 0.8 * (picture.y_of(2.0) - picture.y_of(9.0)));
  const int elsewhere = column(picture.x_of(6.0));
  const auto [top, bottom] = rows_near(picture.image, picture.plot, elsewhere, picture.colours[0], 60);
  EXPECT_LT(bottom - top, 12);  // the mean's line and marker only
}

// Two series with a lone whisker on the same day stand side by side, each visible in a column of its own.
TEST(BandChart, LoneWhiskersOfTwoSeriesStandApart) {
  BandChartSpec spec;
  spec.y_title = "value";
  spec.series = {{"a", {5.0}, {2.0}, {9.0}, -1}, {"b", {4.0}, {1.0}, {8.0}, -1}};
  const BandChartPicture picture = render_band_chart(spec);
  const int y = row(picture.y_of(6.5));  // above both means, within both whiskers
  std::vector<int> columns[2];
  for (int x = picture.plot.x + 1; x < picture.plot.x + picture.plot.width - 1; ++x) {
    for (int k = 0; k < 2; ++k) {
      if (channel_distance(picture.image.at(x, y), picture.colours[static_cast<std::size_t>(k)]) < 140 &&
          picture.image.at(x, y) != kWhite)
        columns[k].push_back(x);
    }
  }
  ASSERT_FALSE(columns[0].empty());
  ASSERT_FALSE(columns[1].empty());
  EXPECT_LT(columns[0].back(), columns[1].front());       // the first series' left of the second's
  EXPECT_LT(columns[1].back() - columns[0].front(), 40);  // both by their day
}

// With a floor, an interval reaching below it is cut there and the axis goes no lower; without, it reaches.
TEST(BandChart, FloorCutsTheBandAndTheAxis) {
  BandChartSpec spec = one_series_spec(flat_series("a", 1, 10.0, -30.0, 50.0));
  EXPECT_LE(render_band_chart(spec).y_lo, -30.0);
  spec.y_floor = 0.0;
  const BandChartPicture cut = render_band_chart(spec);
  EXPECT_GT(cut.y_lo, -5.0);
  EXPECT_LE(cut.y_lo, 0.0);
  // The whisker runs down to 0, and there is no cap across its cut end, where an interval ending at 0 has
  // one.
  const int x = column(cut.x_of(1.0));
  EXPECT_LT(channel_distance(cut.image.at(x, row(cut.y_of(1.0))), cut.colours[0]), 140);
  EXPECT_EQ(cut.image.at(x + 4, row(cut.y_of(0.0)) - 1), kWhite);
  const BandChartPicture ending = render_band_chart(one_series_spec(flat_series("a", 1, 10.0, 0.0, 50.0)));
  ASSERT_EQ(ending.y_of(0.0), cut.y_of(0.0));
  EXPECT_NE(ending.image.at(x + 4, row(ending.y_of(0.0)) - 1), kWhite);
}

// A missing mean breaks the line: nothing of the series between the days either side.
TEST(BandChart, MissingMeanBreaksLine) {
  BandSeries series = flat_series("a", 9, 5.0, kNaN, kNaN);
  series.mean[4] = kNaN;  // day 5
  const BandChartPicture picture = render_band_chart(one_series_spec(series));
  EXPECT_EQ(rows_near(picture.image, picture.plot, column(picture.x_of(5.0)), picture.colours[0], 60).first,
            -1);
  EXPECT_GE(rows_near(picture.image, picture.plot, column(picture.x_of(3.5)), picture.colours[0], 60).first,
            0);
}

// A day marker draws a dashed line down its column and its label above the plot.
TEST(BandChart, DayMarkerDrawnWithLabel) {
  BandChartSpec spec = one_series_spec(flat_series("a", 10, 5.0, kNaN, kNaN));
  spec.markers = {{5.5, "schedule changes"}};
  const BandChartPicture picture = render_band_chart(spec);
  const int x = column(picture.x_of(5.5));
  int dashes = 0;
  for (int y = picture.plot.y + 1; y < picture.plot.y + picture.plot.height - 1; ++y) {
    dashes += luma(picture.image.at(x, y)) < 160.0;
  }
  EXPECT_GT(dashes, picture.plot.height / 3);
  EXPECT_LT(dashes, picture.plot.height);  // dashed, not solid
  const PixelRect label{x + 2, picture.plot.y - 18, 140, 16};
  EXPECT_GT(dark_in(picture.image, label), 40);
  const BandChartPicture plain = render_band_chart(one_series_spec(flat_series("a", 10, 5.0, kNaN, kNaN)));
  EXPECT_GT(picture.plot.y, plain.plot.y);  // the label's row
}

// Labels of markers close together go in rows of their own, so the plot starts lower.
TEST(BandChart, CloseMarkerLabelsStack) {
  BandChartSpec spec = one_series_spec(flat_series("a", 10, 5.0, kNaN, kNaN));
  spec.markers = {{5.5, "schedule changes"}};
  const int one_row = render_band_chart(spec).plot.y;
  spec.markers.push_back({6.0, "doors locked"});
  EXPECT_GT(render_band_chart(spec).plot.y, one_row);
}

// Values of 10 to 20 reach down to 0 by default, and fill the axis when asked not to.
TEST(BandChart, ValueAxisFromZeroOrFitted) {
  BandChartSpec spec = one_series_spec(flat_series("a", 5, 15.0, 10.0, 20.0));
  EXPECT_LE(render_band_chart(spec).y_lo, 0.0);
  spec.y_from_zero = false;
  const BandChartPicture fitted = render_band_chart(spec);
  EXPECT_GT(fitted.y_lo, 5.0);
  EXPECT_LE(fitted.y_lo, 10.0);
  EXPECT_GE(fitted.y_hi, 20.0);
}

// No series, or series of nothing, still give a framed plot.
TEST(BandChart, NothingStillDrawsAxes) {
  const BandChartPicture picture = render_band_chart(BandChartSpec{});
  EXPECT_FALSE(picture.image.empty());
  EXPECT_GT(picture.plot.width, 0);
  EXPECT_NE(picture.image.at(picture.plot.x, picture.plot.y + picture.plot.height / 2), kWhite);
}

// A very long series name is cut short in the legend and leaves the plot most of the width.
TEST(BandChart, LongNamesLeaveRoomForThePlot) {
  const BandChartPicture picture =
      render_band_chart(one_series_spec(flat_series(std::string(300, 'x').c_str(), 5, 1.0, 0.0, 2.0)));
  EXPECT_GT(picture.plot.width, picture.image.width / 2);
  EXPECT_LE(picture.legend.x + picture.legend.width, picture.image.width);
}

// A picture too small for a plot is refused, saying so.
TEST(BandChart, RefusesTinyPictures) {
  BandChartSpec spec = one_series_spec(flat_series("a", 5, 1.0, 0.0, 2.0));
  spec.width = 200;
  EXPECT_THAT([&] { render_band_chart(spec); },
              testing::ThrowsMessage<InputError>(testing::HasSubstr("200 x 540 px is too small")));
}

BarChartSpec three_bars() {
  BarChartSpec spec;
  spec.title = "test";
  spec.value_title = "value";
  spec.bars = {
      {"a", 10.0, 8.0, 12.0, -1}, {"b", 20.0, 15.0, 26.0, -1}, {"c", 5.0, std::nullopt, std::nullopt, -1}};
  return spec;
}

// Each bar runs from 0 to its mean, in its colour.
TEST(BarChart, BarsRunFromZeroToMean) {
  const BarChartPicture picture = render_bar_chart(three_bars());
  ASSERT_EQ(picture.bars.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const PixelRect& bar = picture.bars[k];
    EXPECT_NEAR(bar.x, picture.x_of(0.0), 1.0) << k;
    EXPECT_NEAR(bar.x + bar.width, picture.x_of(three_bars().bars[k].mean), 1.0) << k;
    EXPECT_EQ(picture.image.at(bar.x + bar.width - 3, bar.y + 2), picture.colours[k]) << k;
  }
  EXPECT_GT(picture.bars[0].y + picture.bars[0].height, 0);
  EXPECT_LT(picture.bars[0].y, picture.bars[1].y);  // top to bottom in order
}

// A whisker spans low to high across the bar's middle row, with caps at its ends, and no further.
TEST(BarChart, WhiskerSpansTheInterval) {
  const BarChartPicture picture = render_bar_chart(three_bars());
  const PixelRect& bar = picture.bars[1];
  const int y = bar.y + bar.height / 2;
  for (const double v : {15.5, 18.0, 22.0, 25.5})
    EXPECT_LT(luma(picture.image.at(column(picture.x_of(v)), y)), 90.0) << v;
  EXPECT_GT(luma(picture.image.at(column(picture.x_of(27.5)), y)), 200.0);
  EXPECT_LT(luma(picture.image.at(column(picture.x_of(26.0)), y - 5)), 120.0);  // the cap
}

// An interval of no width is a cap across the bar's end, not a line along it.
TEST(BarChart, IntervalOfNoWidthIsACap) {
  BarChartSpec spec = three_bars();
  spec.bars[1].low = 20.0;
  spec.bars[1].high = 20.0;
  const BarChartPicture picture = render_bar_chart(spec);
  const PixelRect& bar = picture.bars[1];
  const int x = column(picture.x_of(20.0));
  const int y = bar.y + bar.height / 2;
  EXPECT_LT(luma(picture.image.at(x, y - 5)), 120.0);
  EXPECT_LT(luma(picture.image.at(x, y + 5)), 120.0);
  EXPECT_GT(luma(picture.image.at(x + 5, y)), 200.0);  // nothing past the bar's end
}

// A bar without an interval has no whisker.
TEST(BarChart, NoIntervalNoWhisker) {
  const BarChartPicture picture = render_bar_chart(three_bars());
  const PixelRect& bar = picture.bars[2];
  const PixelRect beyond{bar.x + bar.width + 2, bar.y,
                         picture.plot.x + picture.plot.width - bar.x - bar.width - 4, bar.height};
  EXPECT_EQ(dark_in(picture.image, beyond), 0);
}

// A negative mean goes left of 0, and the axis reaches it.
TEST(BarChart, NegativeMeanGoesLeft) {
  BarChartSpec spec = three_bars();
  spec.bars[0].mean = -7.0;
  spec.bars[0].low = -9.0;
  spec.bars[0].high = -4.0;
  const BarChartPicture picture = render_bar_chart(spec);
  EXPECT_LE(picture.v_lo, -9.0);
  EXPECT_NEAR(picture.bars[0].x, picture.x_of(-7.0), 1.0);
  EXPECT_NEAR(picture.bars[0].x + picture.bars[0].width, picture.x_of(0.0), 1.0);
}

// A bar without a mean is left out, and its rectangle is empty.
TEST(BarChart, MissingMeanDrawsNoBar) {
  BarChartSpec spec = three_bars();
  spec.bars[1].mean = kNaN;
  const BarChartPicture picture = render_bar_chart(spec);
  EXPECT_EQ(picture.bars[1], PixelRect{});
  EXPECT_EQ(count_in(picture.image, picture.plot, picture.colours[1], 0), 0);
}

// The height follows the number of bars unless given; the width is as asked.
TEST(BarChart, HeightFollowsBars) {
  BarChartSpec spec = three_bars();
  const int three = render_bar_chart(spec).image.height;
  spec.bars.push_back({"d", 1.0, std::nullopt, std::nullopt, -1});
  spec.bars.push_back({"e", 2.0, std::nullopt, std::nullopt, -1});
  const Image five = render_bar_chart(spec).image;
  EXPECT_GT(five.height, three);
  EXPECT_EQ(five.width, 720);
  spec.height = 300;
  spec.width = 500;
  const Image fixed = render_bar_chart(spec).image;
  EXPECT_EQ(fixed.height, 300);
  EXPECT_EQ(fixed.width, 500);
}

// A very long name is cut short and leaves the plot most of the width.
TEST(BarChart, LongNamesLeaveRoomForThePlot) {
  BarChartSpec spec = three_bars();
  spec.bars[0].name = std::string(200, 'x');
  const BarChartPicture picture = render_bar_chart(spec);
  EXPECT_LE(picture.plot.x, spec.width / 2);
}

// A picture too small for a plot is refused.
TEST(BarChart, RefusesTinyPictures) {
  BarChartSpec spec = three_bars();
  spec.width = 150;
  EXPECT_THROW(render_bar_chart(spec), InputError);
}

}  // namespace
}  // namespace groundhog::render
