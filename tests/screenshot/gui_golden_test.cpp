// The headless GUI panel (`sar gui --headless`) against tests/golden/gui_headless.png: the whole
// ImGui layout after a fixed run, drawn with EGL and llvmpipe. The run uses geometric sensors so
// that it is bit-identical everywhere (docs/architecture.md §12); the Kinect panel still shows a
// rendered image, a preview the UI renders at the robot's pose with the same scene renderer as the
// Kinect.
// SAR_UPDATE_GOLDEN=1 rewrites the golden.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "image/png_io.h"
#include "tests/support/golden.h"

namespace sar::test {
namespace {

/// Seed 3 after 150 steps: 62 % explored, 3 of 5 valid pairs found, the victim output's record
/// over 18 judged sightings, the feature tag of pair 4 in view at 4.7 m; every panel has content.
/// (tau decays over 150 steps in every run, so that a shorter run is the same run cut short.)
/// The config is a frozen copy of paper.yaml (tests/gui/golden_config.yaml): tuning the defaults
/// does not move the golden; a change of what the simulation or the UI does, does.
const std::string kBase =
    "gui --headless --sensors geometric --seed 3 --tau-decay 150 --width 1280 --height 800"
    " --config " SAR_SOURCE_DIR "/tests/gui/golden_config.yaml";
const std::string kRun = kBase + " --steps 150";

/// Runs sar gui headless with extra arguments into test-output/<name>.png; returns the image.
image::Image headless_panel(const std::string& args, const std::string& name, int* status) {
  const std::string out = test_output_dir() + "/" + name + ".png";
  std::remove(out.c_str());
  const std::string cmd =
      std::string(SAR_BINARY) + " " + args + " --screenshot " + out + " 2>/dev/null";
  const int st = std::system(cmd.c_str());
  *status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  if (*status != 0) return {};
  return image::read_png_rgba(out);
}

TEST(GuiHeadless, PanelMatchesGolden) {
  int status = -1;
  const image::Image img = headless_panel(kRun, "gui_headless.run", &status);
  ASSERT_EQ(status, 0);
  ASSERT_EQ(img.width, 1280);
  ASSERT_EQ(img.height, 800);
  EXPECT_TRUE(matches_golden(img, "gui_headless"));
}

TEST(GuiHeadless, SearchModeShowsCandidateGoalsOnTheCostMap) {
  // The learned searcher after 150 steps: the cost map draws its candidate goals (the map's
  // frontier clusters in this pair world) coloured by value, the chosen one ringed, and the
  // Q-values panel lists them (tests/golden/gui_headless_search.png).
  int status = -1;
  const image::Image img =
      headless_panel(kBase + " --mode search --steps 150", "gui_headless_search.run", &status);
  ASSERT_EQ(status, 0);
  ASSERT_EQ(img.width, 1280);
  ASSERT_EQ(img.height, 800);
  EXPECT_TRUE(matches_golden(img, "gui_headless_search"));
}

TEST(GuiHeadless, SameRunGivesIdenticalPixels) {
  int a_status = -1, b_status = -1;
  const image::Image a = headless_panel(kBase + " --steps 20", "gui_headless.a", &a_status);
  const image::Image b = headless_panel(kBase + " --steps 20", "gui_headless.b", &b_status);
  ASSERT_EQ(a_status, 0);
  ASSERT_EQ(b_status, 0);
  const ImageDiff d = compare_images(a, b, 0);
  ASSERT_TRUE(d.same_size);
  EXPECT_EQ(d.differing, 0) << "the headless panel is not deterministic";
}

TEST(GuiHeadless, OneStepLessFailsTheGolden) {
  // The golden is sensitive to the run: the state one step earlier is a different picture.
  if (std::getenv("SAR_UPDATE_GOLDEN") != nullptr) GTEST_SKIP() << "rewriting goldens";
  int status = -1;
  const image::Image img = headless_panel(kBase + " --steps 149", "gui_headless.149", &status);
  ASSERT_EQ(status, 0);
  const image::Image golden =
      image::read_png_rgba(std::string(SAR_GOLDEN_DIR) + "/gui_headless.png");
  const ImageDiff d = compare_images(img, golden, GoldenTolerance{}.channel);
  ASSERT_TRUE(d.same_size);
  EXPECT_GT(d.fraction, GoldenTolerance{}.max_fraction) << d.differing << " pixels differ";
}

/// The Kinect RGB image as `sar render` writes it, at `pose` (default: the start pose).
image::Image kinect_rgb(const std::string& name, const std::string& pose) {
  const std::string out = test_output_dir() + "/" + name + ".png";
  const std::string cmd = std::string(SAR_BINARY) + " render --view rgb" +
                          (pose.empty() ? "" : " --pose " + pose) + " --out " + out +
                          " 2>/dev/null";
  if (std::system(cmd.c_str()) != 0) return {};
  return image::read_png_rgba(out);
}

/// Mean absolute difference (0-255, RGB) between `frame` scaled to w x (3/4 w) with its top-left
/// corner at (x0, y0) of `shot`, on a 32 x 24 grid of samples.
double placed_difference(const image::Image& shot, const image::Image& frame, int x0, int y0,
                         int w) {
  const int h = w * 3 / 4;
  double sum = 0.0;
  int n = 0;
  for (int j = 0; j < 24; ++j)
    for (int i = 0; i < 32; ++i) {
      const double u = (i + 0.5) / 32.0, v = (j + 0.5) / 24.0;
      const int sx = x0 + static_cast<int>(u * w), sy = y0 + static_cast<int>(v * h);
      const int fx = static_cast<int>(u * frame.width), fy = static_cast<int>(v * frame.height);
      for (int c = 0; c < 3; ++c) sum += std::abs(shot.at(sx, sy, c) - frame.at(fx, fy, c));
      n += 3;
    }
  return sum / n;
}

/// The best placed_difference of `frame` over every size (from 96 px wide) and position inside
/// the box [bx0, bx1) x [by0, by1) of `shot`: how well the box shows that image somewhere.
double best_match(const image::Image& shot, const image::Image& frame, int bx0, int by0, int bx1,
                  int by1) {
  double best = 1e9;
  for (int w = 96; w <= bx1 - bx0; ++w)
    for (int y = by0; y + w * 3 / 4 <= by1; ++y)
      for (int x = bx0; x + w <= bx1; ++x)
        best = std::min(best, placed_difference(shot, frame, x, y, w));
  return best;
}

TEST(GuiHeadless, RenderedSensorsShowTheSensorFrame) {
  // The default backend: the worker thread renders the Kinect in its own EGL context while the
  // UI draws in another; a smaller UI still lays out. Before the first step the Kinect panel
  // shows the sensor's first frame, taken at the start pose: the panel must show that image, and
  // tell it from the view in another direction.
  int status = -1;
  const image::Image img = headless_panel(
      "gui --headless --sensors rendered --seed 1 --steps 0 --width 960 --height 600",
      "gui_headless.rendered", &status);
  ASSERT_EQ(status, 0);
  ASSERT_EQ(img.width, 960);
  ASSERT_EQ(img.height, 600);
  const image::Image start = kinect_rgb("gui_headless.start_rgb", "");
  const image::Image away = kinect_rgb("gui_headless.away_rgb", "-4,-4,-2.356");
  ASSERT_GT(start.width, 0);
  ASSERT_GT(away.width, 0);
  // The RGB half of the Kinect panel (app/gui/layout.cpp at 960 x 600: x from 569, y 0-174).
  const double shown = best_match(img, start, 569, 0, 569 + 200, 174);
  const double other = best_match(img, away, 569, 0, 569 + 200, 174);
  std::printf(
      "[ kinect panel ] mean difference to the start frame %.1f, to a frame facing away %.1f\n",
      shown, other);
  EXPECT_LT(shown, 12.0) << "the panel does not show the sensor's frame";
  EXPECT_GT(other, shown + 10.0) << "the match does not tell frames apart";
}

}  // namespace
}  // namespace sar::test
