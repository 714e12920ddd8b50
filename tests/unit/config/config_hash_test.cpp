// config_hash: checkpoints store it, so the canonical text behind it must not change by accident.
#include "engine/config/config_hash.h"

#include <string>

#include <gtest/gtest.h>

#include "engine/config/config_loader.h"

namespace sar {
namespace {

const std::string kConfigDir = std::string(SAR_SOURCE_DIR) + "/assets/config";
const std::string kEveryField = std::string(SAR_SOURCE_DIR) + "/tests/unit/config/every_field.yaml";

// The values below were computed by canonical_text as it was before the field table
// (engine/config/config_fields.h) replaced its hand-written list, then changed once on purpose:
// learning.tag_inputs (onehot by default) was added, and a checkpoint of the 44-input network
// does not fit the 52-input default anyway. The fields added since (AddedLater) leave the
// defaults' hash alone; every_field.yaml changes them, so its pin moved when they came.
TEST(ConfigHash, OfTheDefaultsIsPinned) { EXPECT_EQ(config_hash(Config{}), 0x13A8EF21C4382555ULL); }

TEST(ConfigHash, OfPaperYamlIsPinned) {
  EXPECT_EQ(config_hash(load_config(kConfigDir + "/paper.yaml")), 0x13A8EF21C4382555ULL);
}

TEST(ConfigHash, OfAConfigChangingEveryFieldIsPinned) {
  EXPECT_EQ(config_hash(load_config(kEveryField)), 0x2281BB9231AF40DFULL);
}

TEST(ConfigHash, AFieldAddedLaterChangesTheHashOnlyAwayFromItsDefault) {
  // learning.frontier_cue and episode.train_max_steps came after checkpoints of the defaults
  // were written: at their defaults the pinned hash above still holds, away from them it moves.
  Config cue;
  cue.learning.frontier_cue = true;
  EXPECT_NE(config_hash(cue), config_hash(Config{}));
  Config capped;
  capped.episode.train_max_steps = 300;
  EXPECT_NE(config_hash(capped), config_hash(Config{}));
  EXPECT_NE(config_hash(capped), config_hash(cue));
  EXPECT_EQ(canonical_text(Config{}).find("frontier_cue"), std::string::npos);
  EXPECT_NE(canonical_text(cue).find("\nlearning.frontier_cue=1\n"), std::string::npos);
}

TEST(ConfigHash, IgnoresWhereTheConfigCameFrom) {
  Config c;
  c.source = "elsewhere.yaml";
  EXPECT_EQ(config_hash(c), config_hash(Config{}));
}

TEST(ConfigHash, CanonicalTextFormatsEachKindOfValue) {
  Config c;
  c.learning.hidden = {64, 32};
  const std::string text = canonical_text(c);
  EXPECT_NE(text.find("\nrobot.base_height=0.11\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nkinect.width=640\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nkinect.noise=0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\ndetector.family=tag36h11\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nlearning.hidden=64,32,\n"), std::string::npos) << text;
  EXPECT_EQ(text.rfind("robot.radius=0.17599999999999999\n", 0), 0U) << text;
}

}  // namespace
}  // namespace sar
