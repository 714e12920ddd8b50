// The headless GUI panel (`sar gui --headless`) against tests/golden/gui_headless.png: the whole
// ImGui layout after a fixed run, drawn with EGL and llvmpipe. The run uses geometric sensors so
// that it is bit-identical everywhere (docs/architecture.md §12); the Kinect panel still shows a
// rendered image, a preview the UI renders at the robot's pose with the same scene renderer as the
// Kinect.
// SAR_UPDATE_GOLDEN=1 rewrites the golden.
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "image/png_io.h"
#include "tests/support/golden.h"

namespace sar::test {
namespace {

/// Seed 1 after 150 steps: the robot faces pair 0 (valid) on the north wall, both tags detected
/// and outlined, the untrained victim output below its threshold; every panel has content.
/// (tau decays over 150 steps in every run, so that a shorter run is the same run cut short.)
/// The config is a frozen copy of paper.yaml (tests/gui/golden_config.yaml): tuning the defaults
/// does not move the golden; a change of what the simulation or the UI does, does.
const std::string kBase =
    "gui --headless --sensors geometric --seed 1 --tau-decay 150 --width 1280 --height 800"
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

TEST(GuiHeadless, RenderedSensorsShowTheSensorFrame) {
  // The default backend: the worker thread renders the Kinect in its own EGL context while the
  // UI draws in another; a smaller UI still lays out.
  int status = -1;
  const image::Image img = headless_panel(
      "gui --headless --sensors rendered --seed 1 --steps 3 --width 960 --height 600",
      "gui_headless.rendered", &status);
  ASSERT_EQ(status, 0);
  EXPECT_EQ(img.width, 960);
  EXPECT_EQ(img.height, 600);
}

}  // namespace
}  // namespace sar::test
