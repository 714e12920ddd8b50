#include "app/report/line_plot.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/experiment/run_statistics.h"
#include "engine/world/world_loader.h"

namespace sar::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr Rgb kRed{200, 30, 30};
constexpr Rgb kBlue{31, 119, 180};

std::vector<double> steps(int n, double dx = 1.0) {
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = i * dx;
  return x;
}

Series constant(std::string label, int n, double median, double lo, double hi, Rgb color) {
  Series s{std::move(label), steps(n), std::vector<double>(n, median), {}, {}, color};
  if (lo < hi) {
    s.lo.assign(n, lo);
    s.hi.assign(n, hi);
  }
  return s;
}

PlotSpec unit_spec() {
  PlotSpec spec;
  spec.title = "Coverage";
  spec.x_label = "time-steps";
  spec.y_label = "coverage";
  spec.y_min = 0;
  spec.y_max = 1;
  spec.width = 800;
  spec.height = 500;
  return spec;
}

Rgb pixel(const image::Image& image, Point p) {
  const int x = static_cast<int>(std::floor(p.x)), y = static_cast<int>(std::floor(p.y));
  return {image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2)};
}

bool near(Rgb a, Rgb b, int tolerance) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance &&
         std::abs(a.b - b.b) <= tolerance;
}

/// White or a neutral grey (the grid), i.e. not tinted by any series.
bool untinted(Rgb c) { return std::abs(c.r - c.b) <= 3 && std::abs(c.g - c.b) <= 3 && c.r >= 200; }

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

std::string output_dir() {
  const std::string dir = std::string(SAR_TEST_OUTPUT_DIR) + "/report";
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(LinePlot, RendersAnRgbImageOfTheRequestedSize) {
  const std::vector<Series> series{constant("a", 50, 0.3, 0.2, 0.4, kRed),
                                   constant("b", 50, 0.6, 0.5, 0.7, kBlue)};
  const image::Image image = render_line_plot(unit_spec(), series);
  EXPECT_EQ(image.width, 800);
  EXPECT_EQ(image.height, 500);
  EXPECT_EQ(image.channels, 3);
  EXPECT_EQ(image.pixels.size(), 800u * 500u * 3u);
  EXPECT_EQ(pixel(image, {2, 2}), (Rgb{255, 255, 255}));  // white background
}

TEST(LinePlot, TheMedianLineHasTheSeriesColourWhereTheDataMapsTo) {
  Series rising{"rising", steps(11, 10.0), {}, {}, {}, kRed};
  for (double x : rising.x) rising.median.push_back(0.1 + 0.006 * x);
  const std::vector<Series> series{rising};
  const PlotSpec spec = unit_spec();
  const image::Image image = render_line_plot(spec, series);
  const PlotLayout layout = line_plot_layout(spec, series);
  for (const double x : {25.0, 50.0, 75.0})
    EXPECT_TRUE(near(pixel(image, layout.to_pixel(x, 0.1 + 0.006 * x)), kRed, 12)) << "x = " << x;
  // Well off the line there is no red.
  EXPECT_TRUE(untinted(pixel(image, layout.to_pixel(50, 0.8))));
}

TEST(LinePlot, DataMapIntoTheAxesWithYUpAndXRight) {
  Series high{"", steps(11, 10.0), std::vector<double>(11, 0.9), {}, {}, kRed};
  const PlotSpec spec = unit_spec();
  const PlotLayout layout = line_plot_layout(spec, {high});
  EXPECT_DOUBLE_EQ(layout.x_min, 0);  // x fits the data tightly
  EXPECT_DOUBLE_EQ(layout.x_max, 100);
  EXPECT_DOUBLE_EQ(layout.to_pixel(0, 0).x, layout.axes.x0);
  EXPECT_DOUBLE_EQ(layout.to_pixel(0, 0).y, layout.axes.y1);
  EXPECT_DOUBLE_EQ(layout.to_pixel(100, 1).x, layout.axes.x1);
  EXPECT_DOUBLE_EQ(layout.to_pixel(100, 1).y, layout.axes.y0);
  // Independently of to_pixel: the red line at 90 % of the range lies a tenth down the axes.
  const image::Image image = render_line_plot(spec, {high});
  const int column = static_cast<int>((layout.axes.x0 + layout.axes.x1) / 2);
  int first_red = -1;
  for (int y = 0; y < image.height && first_red < 0; ++y)
    if (near(pixel(image, {column + 0.5, y + 0.5}), kRed, 12)) first_red = y;
  const double expected = layout.axes.y0 + 0.1 * (layout.axes.y1 - layout.axes.y0);
  EXPECT_NEAR(first_red, expected, 2.0);
}

TEST(LinePlot, TheBandIsShadedBetweenLoAndHiAndNowhereElse) {
  const std::vector<Series> series{constant("arm", 100, 0.5, 0.3, 0.7, kBlue)};
  const PlotSpec spec = unit_spec();
  const image::Image image = render_line_plot(spec, series);
  const PlotLayout layout = line_plot_layout(spec, series);
  for (const double x : {13.0, 47.0, 81.0}) {
    for (const double y : {0.35, 0.42, 0.6, 0.66}) {
      const Rgb c = pixel(image, layout.to_pixel(x, y));
      EXPECT_GT(c.b - c.r, 20) << "inside the band at " << x << ", " << y;
      EXPECT_GT(c.r, 150) << "a translucent band, not the line, at " << x << ", " << y;
    }
    for (const double y : {0.1, 0.25, 0.75, 0.9})
      EXPECT_TRUE(untinted(pixel(image, layout.to_pixel(x, y)))) << "outside at " << x << ", " << y;
  }
}

TEST(LinePlot, TheLegendHoldsTheLabelsAndColourSwatches) {
  const std::vector<Series> series{constant("RL after 250 steps", 50, 0.6, 0.55, 0.65, kRed),
                                   constant("random walk", 50, 0.8, 0.75, 0.85, kBlue)};
  const PlotSpec spec = unit_spec();
  const image::Image image = render_line_plot(spec, series);
  const PlotLayout layout = line_plot_layout(spec, series);
  ASSERT_TRUE(layout.legend.has_value());
  const Rect r = *layout.legend;
  EXPECT_GE(r.x0, layout.axes.x0);
  EXPECT_LE(r.x1, layout.axes.x1);
  // The data sit high, so the legend takes the empty lower right corner.
  EXPECT_GT(r.x0, (layout.axes.x0 + layout.axes.x1) / 2);
  EXPECT_GT(r.y0, (layout.axes.y0 + layout.axes.y1) / 2);
  int dark = 0, red = 0, blue = 0;
  for (int y = static_cast<int>(r.y0) + 1; y < static_cast<int>(r.y1) - 1; ++y) {
    for (int x = static_cast<int>(r.x0) + 1; x < static_cast<int>(r.x1) - 1; ++x) {
      const Rgb c = pixel(image, {x + 0.5, y + 0.5});
      dark += c.r < 128 && c.g < 128 && c.b < 128;
      red += near(c, kRed, 8);
      blue += near(c, kBlue, 8);
    }
  }
  EXPECT_GT(dark, 100) << "text pixels in the legend";
  EXPECT_GT(red, 20);
  EXPECT_GT(blue, 20);
}

TEST(LinePlot, UnlabelledSeriesMakeNoLegend) {
  const std::vector<Series> series{constant("", 10, 0.5, 0, 0, kRed)};
  EXPECT_FALSE(line_plot_layout(unit_spec(), series).legend.has_value());
  PlotSpec outside = unit_spec();
  outside.legend = LegendPlace::outside_right;
  const std::vector<Series> labelled{constant("frontier", 10, 0.5, 0, 0, kRed)};
  const PlotLayout layout = line_plot_layout(outside, labelled);
  ASSERT_TRUE(layout.legend.has_value());
  EXPECT_GT(layout.legend->x0, layout.axes.x1);
  EXPECT_LE(layout.legend->x1, outside.width);
}

TEST(LinePlot, NonFiniteValuesLeaveGapsAndEmptySeriesAreSkipped) {
  Series gappy = constant("gappy", 5, 0.5, 0.4, 0.6, kRed);
  gappy.median[2] = kNaN;
  gappy.lo[2] = kNaN;
  Series all_nan{"nothing", steps(5), std::vector<double>(5, kNaN), {}, {}, kBlue};
  const std::vector<Series> series{gappy, Series{"empty", {}, {}, {}, {}, {}}, all_nan};
  const PlotSpec spec = unit_spec();
  const image::Image image = render_line_plot(spec, series);
  const PlotLayout layout = line_plot_layout(spec, series);
  EXPECT_TRUE(near(pixel(image, layout.to_pixel(0.5, 0.5)), kRed, 12));
  EXPECT_TRUE(near(pixel(image, layout.to_pixel(3.5, 0.5)), kRed, 12));
  EXPECT_TRUE(untinted(pixel(image, layout.to_pixel(2.0, 0.5)))) << "the NaN is a gap in the line";
  EXPECT_TRUE(untinted(pixel(image, layout.to_pixel(2.0, 0.45)))) << "and in the band";
  EXPECT_FALSE(untinted(pixel(image, layout.to_pixel(0.5, 0.45))));

  // Nothing finite at all still draws a frame.
  const image::Image blank = render_line_plot(PlotSpec{}, {all_nan});
  EXPECT_EQ(blank.width, 1000);
}

TEST(LinePlot, MalformedInputIsAnErrorNamingTheSeries) {
  Series bad = constant("RL after 500 steps", 5, 0.5, 0.4, 0.6, kRed);
  bad.hi.pop_back();
  try {
    render_line_plot(unit_spec(), {bad});
    FAIL() << "no error";
  } catch (const LogicError& e) {  // the figures are built by sar itself: a bad spec is a bug
    EXPECT_NE(std::string(e.what()).find("RL after 500 steps"), std::string::npos) << e.what();
  }
  PlotSpec tiny = unit_spec();
  tiny.width = 10;
  EXPECT_THROW(render_line_plot(tiny, {}), LogicError);
  PlotSpec inverted = unit_spec();
  inverted.y_min = 2;
  EXPECT_THROW(render_line_plot(inverted, {}), LogicError);
}

TEST(LinePlot, ASmallFigureWithAWideLegendStillRenders) {
  PlotSpec spec = unit_spec();
  spec.width = 200;
  spec.height = 150;
  spec.legend = LegendPlace::outside_right;
  const image::Image image = render_line_plot(
      spec, {constant("a label far wider than the figure itself", 5, 0.5, 0.4, 0.6, kRed)});
  EXPECT_EQ(image.width, 200);
  EXPECT_EQ(image.height, 150);
}

TEST(LinePlot, AMissingFontIsARuntimeFailureNamingThePathAndThePackage) {
  PlotSpec spec = unit_spec();
  spec.font_path = "/nonexistent/DejaVuSans.ttf";
  try {
    render_line_plot(spec, {});
    FAIL() << "no error";
  } catch (const RuntimeFailure& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/nonexistent/DejaVuSans.ttf"), std::string::npos) << what;
    EXPECT_NE(what.find("fonts-dejavu-core"), std::string::npos) << what;
  }
}

TEST(LinePlot, WritingIntoAMissingDirectoryIsAnError) {
  const std::string path = output_dir() + "/no/such/dir/plot.png";
  EXPECT_THROW(write_line_plot_png(path, unit_spec(), {constant("a", 5, 0.5, 0, 0, kRed)}), Error);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(LinePlot, TheSameInputGivesTheSameBytes) {
  const std::vector<Series> series{constant("a", 40, 0.3, 0.2, 0.4, kRed),
                                   constant("b", 40, 0.6, 0.5, 0.7, kBlue)};
  const std::string dir = output_dir();
  write_line_plot_png(dir + "/same_1.png", unit_spec(), series);
  write_line_plot_png(dir + "/same_2.png", unit_spec(), series);
  const std::string a = read_bytes(dir + "/same_1.png"), b = read_bytes(dir + "/same_2.png");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.substr(1, 3), "PNG");
}

/// The two figures of `sar experiment paper` (app/cli/experiment_command.cpp): one spec, its
/// y range and labels changed for (b); series keep their position, so their tab10 colour.
struct PaperFigures {
  PlotSpec exploration, victims;
};

PaperFigures paper_figures(int valid_pairs) {
  PaperFigures f;
  f.exploration.title = "Exploration (geometric sensors, 20 seeds): median and quartiles";
  f.exploration.x_label = "time-steps";
  f.exploration.y_label = "coverage of the free space";
  f.exploration.y_min = 0.0;
  f.exploration.y_max = 1.0;
  f.victims = f.exploration;
  f.victims.title = "Victims found (geometric sensors, 20 seeds): median and quartiles";
  f.victims.y_label = "valid pairs discovered";
  f.victims.y_max = valid_pairs + 0.25;
  return f;
}

int paper_valid_pairs() {
  return world::load_world(std::string(SAR_SOURCE_DIR) + "/assets/worlds/paper_room.yaml")
      .valid_pair_count();
}

/// A victims-found curve over steps 1..n (x = t + 1, as the experiment has it): 0 until
/// step at[0], 1 until at[1], ...: integer values only.
std::vector<double> found_curve(int n, const std::vector<int>& at) {
  std::vector<double> v(static_cast<std::size_t>(n));
  for (int t = 0; t < n; ++t)
    v[static_cast<std::size_t>(t)] =
        static_cast<double>(std::count_if(at.begin(), at.end(), [t](int s) { return t + 1 >= s; }));
  return v;
}

Series victims_series(std::string label, int n, const std::vector<int>& median_at) {
  Series s{std::move(label), steps(n), found_curve(n, median_at), {}, {}, std::nullopt};
  for (std::size_t i = 0; i < s.x.size(); ++i) s.x[i] += 1;
  s.lo = s.median;
  s.hi = s.median;
  for (double& v : s.lo) v = std::max(0.0, v - 1);
  return s;
}

TEST(LinePlot, TheVictimsFigureRunsFromZeroToAQuarterAboveTheValidPairsWithIntegerTicks) {
  const int pairs = paper_valid_pairs();
  ASSERT_EQ(pairs, 5);  // the paper room's victims
  const PaperFigures f = paper_figures(pairs);
  const std::vector<Series> series{victims_series("rl", 300, {20, 60, 100, 130, 150}),
                                   victims_series("random", 300, {80, 200})};
  const PlotLayout layout = line_plot_layout(f.victims, series);
  // The given range exactly: not padded like a fitted one, not rounded to a nice 6.
  EXPECT_DOUBLE_EQ(layout.y_min, 0.0);
  EXPECT_DOUBLE_EQ(layout.y_max, pairs + 0.25);
  EXPECT_DOUBLE_EQ(layout.x_min, 1.0);
  EXPECT_DOUBLE_EQ(layout.x_max, 300.0);
  // A count of victims reads off whole-number ticks, one per victim.
  EXPECT_EQ(layout.y_ticks.step, 1.0);
  std::vector<std::string> expected;
  for (int k = 0; k <= pairs; ++k) expected.push_back(std::to_string(k));
  EXPECT_EQ(layout.y_ticks.labels, expected);
}

TEST(LinePlot, TheVictimsFigureDrawsEveryIntegerLevelAndAMedianAtTheMaximumStaysVisible) {
  const int pairs = paper_valid_pairs();
  const PaperFigures f = paper_figures(pairs);
  // rl finds all five victims by step 150 and its median stays at the maximum to the end.
  const std::vector<Series> series{victims_series("rl", 300, {20, 60, 100, 130, 150}),
                                   victims_series("random", 300, {80, 200})};
  const image::Image image = render_line_plot(f.victims, series);
  const PlotLayout layout = line_plot_layout(f.victims, series);
  const Rgb rl = tab10(0), random = tab10(1);

  // The line at the maximum lies well inside the axes, below the top spine.
  const Point top = layout.to_pixel(250, pairs);
  EXPECT_GT(top.y - layout.axes.y0, 4 * f.victims.line_width);
  int checked = 0;
  for (const double x : {170.0, 210.0, 250.0, 290.0}) {
    const Point p = layout.to_pixel(x, pairs);
    if (layout.legend && layout.legend->contains(p)) continue;
    ++checked;
    EXPECT_TRUE(near(pixel(image, p), rl, 12)) << "rl at its maximum, x = " << x;
    // Above the line, between it and the top of the axes, nothing is tinted.
    EXPECT_TRUE(untinted(pixel(image, layout.to_pixel(x, pairs + 0.15)))) << "x = " << x;
  }
  EXPECT_GE(checked, 2) << "the legend hides the line at the maximum";

  // Every plateau of the step curves sits at its integer level.
  const std::vector<std::pair<double, int>> rl_plateaus{{40, 1}, {80, 2}, {115, 3}, {140, 4}};
  for (const auto& [x, level] : rl_plateaus)
    EXPECT_TRUE(near(pixel(image, layout.to_pixel(x, level)), rl, 12)) << "rl at " << x;
  for (const auto& [x, level] : std::vector<std::pair<double, int>>{{140, 1}, {250, 2}})
    EXPECT_TRUE(near(pixel(image, layout.to_pixel(x, level)), random, 12)) << "random at " << x;
}

TEST(LinePlot, AnArmHasTheSameColourInTheExplorationAndTheVictimsFigure) {
  const PaperFigures f = paper_figures(paper_valid_pairs());
  std::vector<Series> exploration, victims;
  for (int k = 0; k < 3; ++k) {
    const std::string name = "arm " + std::to_string(k);
    exploration.push_back(constant(name, 300, 0.2 + 0.25 * k, 0, 0, kRed));
    exploration.back().color.reset();
    victims.push_back(
        victims_series(name, 300, std::vector<int>(static_cast<std::size_t>(k + 1), 5)));
    for (double& x : exploration.back().x) x += 1;
  }
  const image::Image a = render_line_plot(f.exploration, exploration);
  const image::Image b = render_line_plot(f.victims, victims);
  const PlotLayout la = line_plot_layout(f.exploration, exploration);
  const PlotLayout lb = line_plot_layout(f.victims, victims);
  for (int k = 0; k < 3; ++k) {
    int checked = 0;
    for (const double x : {40.0, 120.0, 200.0, 280.0}) {
      const Point pa = la.to_pixel(x, 0.2 + 0.25 * k), pb = lb.to_pixel(x, k + 1);
      if ((la.legend && la.legend->contains(pa)) || (lb.legend && lb.legend->contains(pb)))
        continue;
      ++checked;
      EXPECT_TRUE(near(pixel(a, pa), tab10(static_cast<std::size_t>(k)), 12)) << "(a) arm " << k;
      EXPECT_TRUE(near(pixel(b, pb), tab10(static_cast<std::size_t>(k)), 12)) << "(b) arm " << k;
    }
    EXPECT_GE(checked, 2) << "arm " << k;
  }
}

/// Coverage-like curves for n runs: saturating growth with a per-run rate, held per step.
std::vector<std::vector<double>> fake_runs(int n, int length, double ceiling, double rate,
                                           std::mt19937& rng) {
  std::lognormal_distribution<double> spread(0.0, 0.35);
  std::vector<std::vector<double>> runs(n);
  for (auto& run : runs) {
    const double r = rate * spread(rng), c = ceiling * std::min(1.0, 0.85 + 0.1 * spread(rng));
    for (int t = 0; t <= length; ++t) run.push_back(c * (1 - std::exp(-r * t)));
  }
  return runs;
}

// Not a check of pixels: writes the figure a person looks at (test-output/report/).
TEST(LinePlot, WritesTheSampleFigure) {
  std::mt19937 rng(7);
  const int length = 1000;
  const std::vector<std::pair<std::string, std::pair<double, double>>> arms{
      {"RL after 250 training steps", {0.55, 0.0025}},
      {"RL after 500 training steps", {0.7, 0.0035}},
      {"RL after 1000 training steps", {0.85, 0.0045}},
      {"random walk", {0.45, 0.0015}},
      {"frontier", {0.95, 0.006}}};
  std::vector<Series> series;
  for (const auto& [label, shape] : arms) {
    const auto curves = experiment::quartile_curves(
        fake_runs(20, length, shape.first, shape.second, rng), length + 1);
    series.push_back({label, steps(length + 1), curves.median, curves.q1, curves.q3, {}});
  }
  PlotSpec spec;
  spec.title = "(a) Coverage against time-steps";
  spec.x_label = "time-steps";
  spec.y_label = "coverage (fraction of free cells)";
  spec.y_min = 0;
  spec.y_max = 1;
  const std::string path = output_dir() + "/line_plot_sample.png";
  write_line_plot_png(path, spec, series);
  EXPECT_TRUE(std::filesystem::exists(path));

  // (b): victims found, a step count per run, with the legend outside the axes.
  std::exponential_distribution<double> wait(1.0);
  std::vector<Series> victims;
  for (const auto& [label, shape] : arms) {
    std::vector<std::vector<double>> runs(20);
    for (auto& run : runs) {
      std::vector<double> times;
      for (int v = 0; v < 5; ++v) times.push_back(wait(rng) / (shape.second * shape.first * 1.5));
      for (int t = 0; t <= length; ++t)
        run.push_back(static_cast<double>(
            std::count_if(times.begin(), times.end(), [t](double w) { return w <= t; })));
    }
    const auto curves = experiment::quartile_curves(runs, length + 1);
    victims.push_back({label, steps(length + 1), curves.median, curves.q1, curves.q3, {}});
  }
  PlotSpec b;
  b.title = "(b) Victims found against time-steps";
  b.x_label = "time-steps";
  b.y_label = "victims found";
  b.legend = LegendPlace::outside_right;
  write_line_plot_png(output_dir() + "/line_plot_sample_b.png", b, victims);
}

}  // namespace
}  // namespace sar::report
