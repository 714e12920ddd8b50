// Screenshot-diff tests (docs/architecture.md §13): the Kinect's RGB and depth and the overview
// from two poses against tests/golden/*.png. SAR_UPDATE_GOLDEN=1 rewrites the goldens (from Mesa
// llvmpipe).
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "engine/sensors/camera_effects.h"
#include "image/png_io.h"
#include "render/depth_colormap.h"
#include "render/kinect_renderer.h"
#include "render/scene_renderer.h"
#include "tests/support/gl_scene.h"
#include "tests/support/golden.h"

namespace sar::test {
namespace {

struct GoldenPose {
  std::string name;
  Pose2 pose;
};

/// The start corner looking at the box's west face, the east side looking north-west, and a
/// close-up of pair 0 on the north wall (tags large enough that every cell is many pixels).
const GoldenPose kPoses[] = {
    {"start", Pose2{-4.0, -4.0, std::numbers::pi / 4}},
    {"east", Pose2{3.2, -1.5, 2.3}},
    {"closeup", Pose2{-2.0, 3.3, std::numbers::pi / 2}},
};

/// Kinect RGB goldens are held tighter than the default: llvmpipe renders them bit-exactly, and a
/// tag 5 m away covers only ~0.1 % of the frame, so the default 0.5 % would miss a changed tag id.
constexpr GoldenTolerance kKinectRgbTolerance{16, 0.0002};

/// Names the pose in test output instead of a byte dump.
void PrintTo(const GoldenPose& p, std::ostream* os) { *os << p.name; }

class RenderGolden : public ::testing::TestWithParam<GoldenPose> {};

TEST_P(RenderGolden, KinectRgbMatchesGolden) {
  EXPECT_TRUE(matches_golden(gl_scene().rgb(GetParam().pose), "rgb_" + GetParam().name,
                             kKinectRgbTolerance));
}

TEST_P(RenderGolden, KinectDepthMatchesGolden) {
  GlScene& g = gl_scene();
  sensors::RgbdFrame f;
  g.kinect->capture(GetParam().pose, f);
  const image::Image img =
      render::colorize_depth(f.depth, f.width, f.height, g.camera.depth_min, g.camera.depth_max);
  EXPECT_TRUE(matches_golden(img, "depth_" + GetParam().name));
}

TEST_P(RenderGolden, OverviewMatchesGolden) {
  EXPECT_TRUE(matches_golden(gl_scene().overview(GetParam().pose), "overview_" + GetParam().name));
}

INSTANTIATE_TEST_SUITE_P(Poses, RenderGolden, ::testing::ValuesIn(kPoses),
                         [](const auto& param_info) { return param_info.param.name; });

/// Renders a golden pose's RGB for a changed world or camera and measures it against its golden.
ImageDiff diff_against_golden(const world::World& world, const sensors::CameraModel& cam,
                              const GoldenPose& at) {
  GlScene& g = gl_scene();
  render::SceneRenderer scene(world, g.config.robot, cam);
  render::KinectRenderer kinect(scene, cam);
  sensors::RgbdFrame f;
  kinect.capture(at.pose, f);
  const image::Image actual{f.width, f.height, 3, f.rgb};
  const image::Image golden =
      image::read_png_rgba(std::string(SAR_GOLDEN_DIR) + "/rgb_" + at.name + ".png");
  return compare_images(actual, golden, kKinectRgbTolerance.channel);
}

/// The world with one tag's id replaced.
world::World with_tag_id(world::World w, int old_id, int new_id) {
  for (auto& t : w.tags)
    if (t.id == old_id) t.id = new_id;
  return w;
}

/// The Kinect RGB at a pose with camera effects (kinect.rgb): shaded when asked, then the
/// post-processing with seed 1 and the base moving with `motion`.
image::Image rgb_with_effects(const Pose2& pose, const sensors::RgbEffects& effects,
                              const sensors::Motion& motion = {}) {
  GlScene& g = gl_scene();
  g.kinect->set_shaded(effects.shading);
  sensors::RgbdFrame f;
  g.kinect->capture(pose, f);
  g.kinect->set_shaded(false);
  if (effects.post_process()) sensors::CameraEffects(effects, g.camera, 1).apply(f, motion);
  return image::Image{f.width, f.height, 3, f.rgb};
}

/// One golden per camera effect, at the start pose (tags 4 m away) or the close-up.
TEST(CameraEffectGolden, ShadingFromTheLampMatchesGolden) {
  sensors::RgbEffects e;
  e.shading = true;
  EXPECT_TRUE(matches_golden(rgb_with_effects(kPoses[0].pose, e), "rgb_effect_shading",
                             kKinectRgbTolerance));
}

TEST(CameraEffectGolden, ReadAndShotNoiseMatchGolden) {
  sensors::RgbEffects e;
  e.read_noise = 4.0;
  e.shot_noise = 0.2;
  EXPECT_TRUE(
      matches_golden(rgb_with_effects(kPoses[0].pose, e), "rgb_effect_noise", kKinectRgbTolerance));
}

TEST(CameraEffectGolden, MotionBlurOfATurnMatchesGolden) {
  sensors::RgbEffects e;
  e.exposure_time = 0.033;
  EXPECT_TRUE(matches_golden(rgb_with_effects(kPoses[2].pose, e, {0.0, 1.0}), "rgb_effect_blur",
                             kKinectRgbTolerance));
}

TEST(CameraEffectGolden, AnExposureGainMatchesGolden) {
  sensors::RgbEffects e;
  e.exposure_jitter = 0.5;  // seed 1's first frame: a gain well away from 1
  const double gain = sensors::CameraEffects(e, gl_scene().camera, 1).gain(0);
  EXPECT_GT(std::abs(std::log(gain)), 0.1) << "the golden shows a visible change (" << gain << ")";
  EXPECT_TRUE(matches_golden(rgb_with_effects(kPoses[0].pose, e), "rgb_effect_exposure",
                             kKinectRgbTolerance));
}

TEST(CameraEffectGolden, EveryEffectChangesTheCleanImage) {
  const image::Image clean = gl_scene().rgb(kPoses[0].pose);
  sensors::RgbEffects shading, noise, exposure;
  shading.shading = true;
  noise.read_noise = 4.0;
  exposure.exposure_jitter = 0.5;
  for (const sensors::RgbEffects& e : {shading, noise, exposure}) {
    const ImageDiff d =
        compare_images(rgb_with_effects(kPoses[0].pose, e), clean, kKinectRgbTolerance.channel / 4);
    EXPECT_GT(d.fraction, 0.05) << d.differing << " pixels differ";
  }
}

TEST(RenderGoldenSensitivity, ChangingOneTagIdFailsTheRgbGoldens) {
  GlScene& g = gl_scene();
  // Tag 18 is on the box's west face, 4 m from the start pose; tag 0 fills the close-up.
  const ImageDiff far = diff_against_golden(with_tag_id(g.world, 18, 300), g.camera, kPoses[0]);
  ASSERT_TRUE(far.same_size);
  EXPECT_GT(far.fraction, kKinectRgbTolerance.max_fraction) << far.differing << " pixels differ";
  const ImageDiff near = diff_against_golden(with_tag_id(g.world, 0, 300), g.camera, kPoses[2]);
  ASSERT_TRUE(near.same_size);
  EXPECT_GT(near.fraction, GoldenTolerance{}.max_fraction) << near.differing << " pixels differ";
}

TEST(RenderGoldenSensitivity, ChangingTheFieldOfViewFailsTheRgbGoldens) {
  GlScene& g = gl_scene();
  KinectConfig k = g.config.kinect;
  k.horizontal_fov_deg = 58.0;
  for (const GoldenPose& at : kPoses) {
    const ImageDiff d = diff_against_golden(g.world, sensors::CameraModel::from_config(k), at);
    ASSERT_TRUE(d.same_size);
    EXPECT_GT(d.fraction, kKinectRgbTolerance.max_fraction) << at.name << ": " << d.differing;
  }
}

TEST(RenderGoldenSensitivity, TheUnchangedSceneStillMatchesItsGoldens) {
  GlScene& g = gl_scene();
  for (const GoldenPose& at : kPoses) {
    const ImageDiff d = diff_against_golden(g.world, g.camera, at);
    ASSERT_TRUE(d.same_size);
    EXPECT_LE(d.fraction, kKinectRgbTolerance.max_fraction) << at.name << ": " << d.differing;
  }
}

}  // namespace
}  // namespace sar::test
