// Screenshot-diff tests of the generated example worlds (assets/worlds/generated/, written by
// `sar world generate`): the overview with the robot at the start against
// tests/golden/overview_gen_<set>.png, as the paper room's overviews are tested.
// SAR_UPDATE_GOLDEN=1 rewrites the goldens (from Mesa llvmpipe).
#include <string>

#include <gtest/gtest.h>

#include "render/overview_renderer.h"
#include "tests/support/gl_scene.h"
#include "tests/support/golden.h"

namespace sar::test {
namespace {

class GeneratedWorldGolden : public ::testing::TestWithParam<std::string> {};

TEST_P(GeneratedWorldGolden, OverviewMatchesGolden) {
  const GlWorld& w = gl_world("generated/" + GetParam() + "_example");
  EXPECT_TRUE(matches_golden(render::render_overview(*w.scene, w.world.start, 800, 600),
                             "overview_gen_" + GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Sets, GeneratedWorldGolden,
                         ::testing::Values("small", "medium", "large", "search_medium"),
                         [](const auto& param_info) { return param_info.param; });

}  // namespace
}  // namespace sar::test
