// The world loader: the paper room's geometry, and one located error for each kind of bad input.
#include "engine/world/world_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/core/yaml_reader.h"
#include "tests/support/error_message.h"
#include "tests/support/fuzz_inputs.h"

namespace sar::world {
namespace {

const std::string kPaperRoom = std::string(SAR_SOURCE_DIR) + "/assets/worlds/paper_room.yaml";
const std::string kName = "paper_room.yaml";

std::string paper_text() { return read_text_file(kPaperRoom); }

/// 1-based line of the first line of text containing needle (0 when none does).
int line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  if (pos == std::string::npos) return 0;
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

/// The text with the whole line containing needle replaced by line (which must exist).
std::string replace_line(std::string text, const std::string& needle, const std::string& line) {
  const auto pos = text.find(needle);
  EXPECT_NE(pos, std::string::npos) << needle;
  if (pos == std::string::npos) return text;
  const auto begin = text.rfind('\n', pos) + 1;
  const auto end = text.find('\n', pos);
  return text.replace(begin, end - begin, line);
}

/// Where a located message for the line containing needle starts: "paper_room.yaml:23: ".
std::string at(const std::string& text, const std::string& needle) {
  return kName + ":" + std::to_string(line_of(text, needle)) + ": ";
}

/// The message of the sar::Error that parsing text throws ("" plus a failure when none).
std::string error_of(const std::string& text, double robot_radius = kDefaultRobotRadius) {
  return test::error_message_of([&] { parse_world(text, kName, robot_radius); }, text);
}

std::string load_error_of(const std::string& path) {
  return test::error_message_of([&] { load_world(path); }, path);
}

::testing::AssertionResult starts_with(const std::string& text, const std::string& prefix) {
  if (text.rfind(prefix, 0) == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "\n  message: " << text << "\n  expected prefix: " << prefix;
}

::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "\n  message: " << text << "\n  expected to contain: " << part;
}

/// A fresh directory for files a test writes.
std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::path(testing::TempDir()) / ("sar_world_loader_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

const std::string kTag7 = "{id: 7, on: east";

// ---- The paper room -------------------------------------------------------------------------

TEST(WorldLoader, LoadsThePaperRoom) {
  const World w = load_world(kPaperRoom);
  EXPECT_EQ(w.name, "paper_room");
  EXPECT_EQ(w.source, kPaperRoom);
  ASSERT_EQ(w.obstacles.size(), 5u);
  int walls = 0;
  for (const Obstacle& o : w.obstacles) walls += o.kind == ObstacleKind::Wall ? 1 : 0;
  EXPECT_EQ(walls, 4);
  EXPECT_EQ(w.obstacles.back().name, "centre_box");
  EXPECT_EQ(w.obstacles.back().kind, ObstacleKind::Box);
  EXPECT_NEAR(w.obstacles.back().color.x(), 0.62f, 1e-6f);
  EXPECT_EQ(w.tags.size(), 20u);
  EXPECT_EQ(w.pairs.size(), 10u);
  EXPECT_EQ(w.valid_pair_count(), 5);
  EXPECT_NEAR(w.start.x, -4.0, 1e-12);
  EXPECT_NEAR(w.start.y, -4.0, 1e-12);
  EXPECT_NEAR(w.start.yaw, 0.785398, 1e-12);
  for (int id = 0; id < 20; ++id) EXPECT_NE(w.find_tag(id), nullptr) << id;
}

TEST(WorldLoader, PaperRoomInnerWallFacesAreFiveMetresFromTheCentre) {
  const World w = load_world(kPaperRoom);
  struct Expect {
    const char* wall;
    Face face;
    Eigen::Vector2d normal;
  };
  for (const auto& e : {Expect{"north", Face::NegY, {0, -1}}, Expect{"south", Face::PosY, {0, 1}},
                        Expect{"east", Face::NegX, {-1, 0}}, Expect{"west", Face::PosX, {1, 0}}}) {
    const Obstacle* o = nullptr;
    for (const Obstacle& ob : w.obstacles) o = ob.name == e.wall ? &ob : o;
    ASSERT_NE(o, nullptr) << e.wall;
    const FaceFrame f = o->face(e.face);
    EXPECT_NEAR((f.normal - e.normal).norm(), 0.0, 1e-12) << e.wall;
    // The inner face lies on the line |x| = 5 or |y| = 5, facing the origin.
    EXPECT_NEAR(-f.center.dot(f.normal), 5.0, 1e-12) << e.wall;
    EXPECT_GE(f.half_width, 5.0) << e.wall;
  }
}

TEST(WorldLoader, PaperRoomTagsSitOnTheirFacesAtTagHeightFacingIntoTheRoom) {
  const World w = load_world(kPaperRoom);
  for (const Tag& t : w.tags) {
    SCOPED_TRACE("tag " + std::to_string(t.id));
    EXPECT_DOUBLE_EQ(t.size, 0.5);
    EXPECT_DOUBLE_EQ(t.z, 0.35);
    EXPECT_DOUBLE_EQ(t.center.z(), 0.35);
    const Obstacle* o = nullptr;
    for (const Obstacle& ob : w.obstacles) o = ob.name == t.surface ? &ob : o;
    ASSERT_NE(o, nullptr);
    const FaceFrame f = o->face(t.face);
    const Eigen::Vector2d c = t.center.head<2>();
    EXPECT_NEAR((c - f.center).dot(f.normal), 0.001, 1e-12);  // 1 mm proud of the face
    EXPECT_NEAR((c - f.center).dot(f.right), t.offset, 1e-12);
    EXPECT_NEAR((t.normal - f.normal).norm(), 0.0, 1e-12);
    EXPECT_NEAR((t.right - f.right).norm(), 0.0, 1e-12);
    // Wall tags face the origin; box tags face away from it, out into the room.
    const double towards_origin = t.normal.dot(-c);
    if (o->kind == ObstacleKind::Wall)
      EXPECT_GT(towards_origin, 0.0);
    else
      EXPECT_LT(towards_origin, 0.0);
    EXPECT_FALSE(w.blocked(c + 0.01 * t.normal));
  }
}

TEST(WorldLoader, PaperRoomTagCornersAreInImageOrder) {
  const World w = load_world(kPaperRoom);
  const Tag* t0 = w.find_tag(0);  // north wall, facing south: its right is east
  ASSERT_NE(t0, nullptr);
  const auto c0 = t0->corners();
  EXPECT_NEAR(c0[0].x(), t0->center.x() - 0.25, 1e-12);
  EXPECT_NEAR(c0[0].z(), 0.6, 1e-12);
  EXPECT_NEAR(c0[1].x(), t0->center.x() + 0.25, 1e-12);
  EXPECT_NEAR(c0[2].z(), 0.1, 1e-12);
  for (const Tag& t : w.tags) {
    const auto c = t.corners();
    const Eigen::Vector3d across = c[1] - c[0], down = c[3] - c[0];
    EXPECT_NEAR(across.head<2>().dot(t.right), t.size, 1e-12) << t.id;
    EXPECT_NEAR(down.z(), -t.size, 1e-12) << t.id;
    EXPECT_NEAR((c[2] - c[1] - down).norm(), 0.0, 1e-12) << t.id;
    // Image order is clockwise seen from the front: right x down points into the face.
    const Eigen::Vector3d n = across.cross(down);
    EXPECT_LT(n.head<2>().dot(t.normal), 0.0) << t.id;
  }
}

TEST(WorldLoader, PairsGiveTheirTagsARoleAndAnIndex) {
  const World w = load_world(kPaperRoom);
  EXPECT_TRUE(w.pairs[0].valid);
  EXPECT_FALSE(w.pairs[1].valid);
  for (std::size_t i = 0; i < w.pairs.size(); ++i) {
    const Tag* f = w.find_tag(w.pairs[i].feature_id);
    const Tag* t = w.find_tag(w.pairs[i].target_id);
    ASSERT_TRUE(f && t);
    EXPECT_EQ(f->pair, static_cast<int>(i));
    EXPECT_EQ(t->pair, static_cast<int>(i));
    EXPECT_EQ(f->role, TagRole::Feature);
    EXPECT_EQ(t->role, TagRole::Target);
  }
}

TEST(WorldLoader, BoundsDefaultToTheObstacleCorners) {
  const World w = load_world(kPaperRoom);
  EXPECT_NEAR(w.bounds.min().x(), -5.2, 1e-12);
  EXPECT_NEAR(w.bounds.min().y(), -5.2, 1e-12);
  EXPECT_NEAR(w.bounds.max().x(), 5.2, 1e-12);
  EXPECT_NEAR(w.bounds.max().y(), 5.2, 1e-12);
}

TEST(WorldLoader, ReadsExplicitBoundsOptionalKeysAndNoTags) {
  const World w = parse_world(
      "name: tiny\n"
      "boxes:\n"
      "  - {name: b, center: [1, 0], size: [1, 1], height: 0.5, yaw: 0.5}\n"
      "bounds: {min: [-3, -2], max: [3, 2]}\n"
      "start: {x: -2, y: 0, yaw: 7.0}\n",
      "tiny.yaml");
  EXPECT_EQ(w.tags.size(), 0u);
  EXPECT_EQ(w.pairs.size(), 0u);
  EXPECT_DOUBLE_EQ(w.obstacles[0].yaw, 0.5);
  EXPECT_NEAR(w.bounds.max().y(), 2.0, 1e-12);
  EXPECT_NEAR(w.start.yaw, 7.0 - 2.0 * std::numbers::pi, 1e-12);  // wrapped to (-pi, pi]
}

TEST(WorldLoader, TagSizeAndHeightFallBackToTheFileDefaultsAndCanBeOverridden) {
  const std::string text = replace_line(
      paper_text(), kTag7, "  - {id: 7, on: east, face: -x, offset: 2.3, z: 0.5, size: 0.3}");
  const World w = parse_world(text, kName);
  EXPECT_DOUBLE_EQ(w.find_tag(7)->size, 0.3);
  EXPECT_DOUBLE_EQ(w.find_tag(7)->center.z(), 0.5);
  EXPECT_DOUBLE_EQ(w.find_tag(6)->size, 0.5);
}

// ---- Bad files ------------------------------------------------------------------------------

TEST(WorldLoader, RejectsAnEmptyFile) { EXPECT_EQ(error_of(""), kName + ": empty file"); }

TEST(WorldLoader, RejectsAFileOfOnlyComments) {
  EXPECT_TRUE(starts_with(error_of("# a world\n\n# nothing here\n"), kName + ": empty file"));
}

TEST(WorldLoader, RejectsBinaryGarbageNamingThePath) {
  const auto path = (temp_dir("binary") / "garbage.yaml").string();
  std::ofstream(path, std::ios::binary) << std::string(
      "\x7f"
      "ELF\x02\x01\x01\0\0\0",
      10);
  EXPECT_TRUE(starts_with(load_error_of(path), path + ":1: not a text file"));
}

TEST(WorldLoader, RejectsAMissingFileNamingThePath) {
  const auto path = (temp_dir("missing") / "nowhere.yaml").string();
  EXPECT_EQ(load_error_of(path), path + ": no such file");
}

TEST(WorldLoader, RejectsAnEndlessDeviceWithoutReadingIt) {
  EXPECT_EQ(load_error_of("/dev/zero"),
            "/dev/zero: is not a regular file (a character device): give a world file");
}

TEST(WorldLoader, RejectsADirectory) {
  const auto dir = temp_dir("dir").string();
  EXPECT_TRUE(contains(load_error_of(dir), dir + ": is a directory"));
}

TEST(WorldLoader, LoadWorldNamesThePathInLocatedErrors) {
  const auto path = (temp_dir("located") / "room.yaml").string();
  std::ofstream(path) << replace_line(paper_text(), kTag7,
                                      "  - {id: 7, on: east, face: -x, offset: 9}");
  EXPECT_TRUE(contains(
      load_error_of(path),
      path + ":" + std::to_string(line_of(paper_text(), kTag7)) + ": tag 7: off its surface"));
}

TEST(WorldLoader, RejectsTruncatedYaml) {
  const std::string text = paper_text();
  const std::string cut = text.substr(0, text.find(kTag7) + kTag7.size() - 2);  // "{id: 7, on: ea"
  EXPECT_TRUE(
      starts_with(error_of(cut), at(text, kTag7) + "YAML error: end of map flow not found"));
}

TEST(WorldLoader, RejectsAYamlSyntaxError) {
  const std::string text = replace_line(paper_text(), "name: paper_room", "name: paper: room");
  EXPECT_TRUE(
      starts_with(error_of(text), at(text, "name: paper: room") + "YAML error: illegal map value"));
}

TEST(WorldLoader, RejectsBadIndentation) {
  const std::string text = replace_line(paper_text(), "tag_z: 0.35", " tag_z: 0.35");
  EXPECT_TRUE(starts_with(error_of(text), at(text, " tag_z: 0.35")));
}

TEST(WorldLoader, RejectsAStringWhereANumberBelongs) {
  const std::string text =
      replace_line(paper_text(), "{name: north,",
                   "  - {name: north, center: [0.0, 5.1], size: [10.4, 0.2], height: tall}");
  EXPECT_EQ(error_of(text),
            at(text, "{name: north,") + "wall 'north': height: expected a number, got 'tall'");
}

TEST(WorldLoader, RejectsAQuotedNumber) {
  const std::string text =
      replace_line(paper_text(), kTag7, "  - {id: 7, on: east, face: -x, offset: \"2.3\"}");
  EXPECT_TRUE(starts_with(error_of(text),
                          at(text, kTag7) + "tag 7: offset: expected a number, got the string"));
}

TEST(WorldLoader, RejectsAMappingWhereAListBelongs) {
  const std::string paper = paper_text();
  const std::string text =
      paper.substr(0, paper.find("pairs:")) +
      "pairs: {feature: 0, target: 1, valid: true}\nstart: {x: -4.0, y: -4.0, yaw: 0.785398}\n";
  EXPECT_EQ(error_of(text), at(text, "pairs:") + "pairs: expected a sequence, got a mapping");
}

TEST(WorldLoader, RejectsAListOfTheWrongLength) {
  const std::string text =
      replace_line(paper_text(), "{name: south,",
                   "  - {name: south, center: [0.0, -5.1, 0], size: [10.4, 0.2], height: 1.0}");
  EXPECT_TRUE(starts_with(error_of(text),
                          at(text, "{name: south,") +
                              "wall 'south': center: expected a list of 2 numbers, got 3 items"));
}

TEST(WorldLoader, RejectsAnUnknownTopLevelKey) {
  const std::string text = replace_line(paper_text(), "tag_z: 0.35", "tag_z: 0.35\ncolour: red");
  EXPECT_TRUE(starts_with(
      error_of(text), at(text, "colour: red") + "unknown key 'colour' (expected one of: name,"));
}

TEST(WorldLoader, RejectsAnUnknownKeyInATag) {
  const std::string text =
      replace_line(paper_text(), kTag7, "  - {id: 7, on: east, face: -x, offset: 2.3, rot: 1}");
  EXPECT_EQ(error_of(text),
            at(text, kTag7) +
                "tag 7: unknown key 'rot' (expected one of: id, on, face, offset, z, size)");
}

TEST(WorldLoader, RejectsADuplicateKey) {
  const std::string text =
      replace_line(paper_text(), kTag7, "  - {id: 7, on: east, face: -x, offset: 2.3, face: +x}");
  EXPECT_TRUE(starts_with(error_of(text), at(text, kTag7) + "tag 7: duplicate key 'face'"));
}

TEST(WorldLoader, RejectsAMissingRequiredKey) {
  const std::string text = replace_line(paper_text(), "start:", "");
  EXPECT_EQ(error_of(text), at(text, "name: paper_room") + "missing key 'start'");
}

TEST(WorldLoader, RejectsDuplicateTagIds) {
  const std::string text =
      replace_line(paper_text(), kTag7, "  - {id: 6, on: east, face: -x, offset: 2.3}");
  EXPECT_EQ(error_of(text), at(text, "{id: 6, on: east, face: -x, offset: 2.3}") +
                                "tag 6: duplicate id (first at line " +
                                std::to_string(line_of(text, "{id: 6,")) + ")");
}

TEST(WorldLoader, RejectsATagIdOutsideTag36h11) {
  const std::string text =
      replace_line(paper_text(), kTag7, "  - {id: 587, on: east, face: -x, offset: 2.3}");
  EXPECT_TRUE(starts_with(
      error_of(text), at(text, "{id: 587,") + "tag 587: id: 587 is not a tag36h11 id (0..586)"));
}

/// The paper room without its pairs, with tags 0 and 1 turned into a feature (blood) and a small
/// victim tag, and tag 2 into a decoy.
std::string search_text() {
  std::string text = paper_text();
  text.erase(text.find("pairs:"), text.find("# South-west corner") - text.find("pairs:"));
  text = replace_line(text, "{id: 0,", "  - {id: 100, on: north, face: -y, offset: -2.3}");
  text = replace_line(text, "{id: 1,",
                      "  - {id: 300, on: north, face: -y, offset: -1.7, size: 0.1, z: 0.12}");
  return replace_line(text, "{id: 2,", "  - {id: 180, on: north, face: -y, offset: 1.7}");
}

TEST(WorldLoader, GivesEachTagItsKindAndEachVictimTagAValidPairOfItsOwn) {
  const World w = parse_world(search_text(), kName);
  const Tag* feature = w.find_tag(100);
  const Tag* victim = w.find_tag(300);
  const Tag* decoy = w.find_tag(180);
  ASSERT_TRUE(feature && victim && decoy);
  EXPECT_EQ(feature->kind, TagKind::Feature);
  EXPECT_EQ(feature->feature_class, 0);
  EXPECT_EQ(feature->pair, -1);
  EXPECT_EQ(decoy->feature_class, 2);
  EXPECT_EQ(victim->kind, TagKind::Victim);
  EXPECT_DOUBLE_EQ(victim->size, 0.1);
  EXPECT_DOUBLE_EQ(victim->center.z(), 0.12);
  ASSERT_EQ(w.pairs.size(), 1u);  // the victim's, one tag found by being seen
  EXPECT_EQ(victim->pair, 0);
  EXPECT_EQ(victim->role, TagRole::Target);
  EXPECT_EQ(w.pairs[0].feature_id, 300);
  EXPECT_EQ(w.pairs[0].target_id, 300);
  EXPECT_TRUE(w.pairs[0].valid);
  EXPECT_EQ(w.valid_pair_count(), 1);
  EXPECT_TRUE(w.has_victim_tags());
  // The paper's tags keep their kind.
  EXPECT_EQ(w.find_tag(3)->kind, TagKind::PairTag);
}

TEST(WorldLoader, RejectsAFeatureOrVictimTagInAPair) {
  const std::string text = search_text() + "pairs:\n  - {feature: 100, target: 3, valid: false}\n";
  EXPECT_EQ(error_of(text), at(text, "{feature: 100,") +
                                "pair 0: feature: tag 100 is a feature tag (ids 100-259 and "
                                "300-399), which is never half of a pair");
}

TEST(WorldLoader, RejectsValidPairsBesideVictimTags) {
  const std::string text = search_text() + "pairs:\n  - {feature: 3, target: 4, valid: true}\n";
  EXPECT_TRUE(starts_with(error_of(text), at(text, "pairs:") + "pairs: lists 1 valid pairs, but "
                                                               "the world has victim tags"));
}

TEST(WorldLoader, RejectsATagSlidOffTheEndOfItsFace) {
  const std::string text =
      replace_line(paper_text(), "{id: 17,", "  - {id: 17, on: centre_box, face: +x, offset: 0.9}");
  EXPECT_TRUE(
      starts_with(error_of(text), at(text, "{id: 17,") +
                                      "tag 17: off its surface: |offset| + size/2 = 1.15 m"
                                      " exceeds the half width 1 m of face 'centre_box' +x"));
}

TEST(WorldLoader, AcceptsATagThatExactlyReachesTheEndOfItsFace) {
  const std::string text = replace_line(paper_text(), "{id: 17,",
                                        "  - {id: 17, on: centre_box, face: +x, offset: 0.75}");
  EXPECT_NEAR(parse_world(text, kName).find_tag(17)->corners()[1].y(), 1.0, 1e-12);
}

TEST(WorldLoader, RejectsATagAboveTheTopOfItsObstacle) {
  const std::string text =
      replace_line(paper_text(), kTag7, "  - {id: 7, on: east, face: -x, offset: 2.3, z: 0.9}");
  EXPECT_TRUE(
      starts_with(error_of(text), at(text, kTag7) + "tag 7: off its surface: its top edge"));
}

TEST(WorldLoader, RejectsATagBelowTheFloor) {
  const std::string text =
      replace_line(paper_text(), kTag7, "  - {id: 7, on: east, face: -x, offset: 2.3, z: 0.1}");
  EXPECT_TRUE(
      starts_with(error_of(text), at(text, kTag7) + "tag 7: off its surface: its bottom edge"));
}

TEST(WorldLoader, RejectsATagBuriedInTheNeighbouringWallAtACorner) {
  // The north wall runs 10.4 m, through the east wall's end: offset 4.9 fits the face but its
  // right edge (x = 5.15) is inside the east wall.
  const std::string text =
      replace_line(paper_text(), "{id: 3,", "  - {id: 3, on: north, face: -y, offset: 4.9}");
  EXPECT_TRUE(starts_with(error_of(text),
                          at(text, "{id: 3,") + "tag 3: buried in 'east': its top-right corner"));
}

TEST(WorldLoader, RejectsOverlappingTagsOnOneFace) {
  const std::string text =
      replace_line(paper_text(), "{id: 1,", "  - {id: 1, on: north, face: -y, offset: -2.0}");
  EXPECT_EQ(error_of(text), at(text, "{id: 1,") + "tag 1: overlaps tag 0 (line " +
                                std::to_string(line_of(text, "{id: 0,")) + ") on face 'north' -y");
}

TEST(WorldLoader, RejectsAPairNamingAMissingTag) {
  const std::string text =
      replace_line(paper_text(), "{feature: 2,", "  - {feature: 2, target: 42, valid: false}");
  EXPECT_EQ(error_of(text), at(text, "{feature: 2,") + "pair 1: target: tag 42 does not exist");
}

TEST(WorldLoader, RejectsATagInTwoPairs) {
  const std::string text =
      replace_line(paper_text(), "{feature: 2,", "  - {feature: 2, target: 1, valid: false}");
  EXPECT_EQ(error_of(text), at(text, "{feature: 2,") + "pair 1: tag 1 is already in pair 0 (line " +
                                std::to_string(line_of(text, "{feature: 0,")) + ")");
}

TEST(WorldLoader, RejectsAPairWhoseFeatureIsItsTarget) {
  const std::string text =
      replace_line(paper_text(), "{feature: 2,", "  - {feature: 2, target: 2, valid: false}");
  EXPECT_EQ(error_of(text),
            at(text, "{feature: 2,") + "pair 1: feature and target are the same tag (2)");
}

TEST(WorldLoader, RejectsAPairValidityThatIsNotABoolean) {
  const std::string text =
      replace_line(paper_text(), "{feature: 2,", "  - {feature: 2, target: 3, valid: yes}");
  EXPECT_EQ(error_of(text),
            at(text, "{feature: 2,") + "pair 1: valid: expected true or false, got 'yes'");
}

TEST(WorldLoader, RejectsNaN) {
  const std::string text =
      replace_line(paper_text(), "{name: east,",
                   "  - {name: east, center: [5.1, 0.0], size: [0.2, 10.4], height: .nan}");
  EXPECT_EQ(error_of(text),
            at(text, "{name: east,") + "wall 'east': height must be a finite number, got '.nan'");
}

TEST(WorldLoader, RejectsInfinity) {
  const std::string text =
      replace_line(paper_text(), kTag7, "  - {id: 7, on: east, face: -x, offset: -.inf}");
  EXPECT_EQ(error_of(text), at(text, kTag7) + "tag 7: offset must be a finite number, got '-.inf'");
}

TEST(WorldLoader, RejectsANegativeObstacleSize) {
  const std::string text =
      replace_line(paper_text(), "{name: north,",
                   "  - {name: north, center: [0.0, 5.1], size: [-10.4, 0.2], height: 1.0}");
  EXPECT_EQ(error_of(text),
            at(text, "{name: north,") + "wall 'north': size[0] must be > 0, got -10.4");
}

TEST(WorldLoader, RejectsANonPositiveTagSize) {
  const std::string text =
      replace_line(paper_text(), kTag7, "  - {id: 7, on: east, face: -x, offset: 2.3, size: 0}");
  EXPECT_EQ(error_of(text), at(text, kTag7) + "tag 7: size must be > 0, got 0");
}

TEST(WorldLoader, RejectsADuplicateObstacleName) {
  const std::string text =
      replace_line(paper_text(), "{name: west,",
                   "  - {name: east, center: [-5.1, 0.0], size: [0.2, 10.4], height: 1.0}");
  EXPECT_EQ(error_of(text), at(text, "{name: east, center: [-5.1") +
                                "wall 'east': duplicate obstacle name (first at line " +
                                std::to_string(line_of(text, "{name: east,")) + ")");
}

TEST(WorldLoader, RejectsAnEmptyObstacleName) {
  const std::string text =
      replace_line(paper_text(), "{name: west,",
                   "  - {name: '', center: [-5.1, 0.0], size: [0.2, 10.4], height: 1.0}");
  EXPECT_EQ(error_of(text), at(text, "{name: '',") + "walls[3].name: must not be empty");
}

TEST(WorldLoader, RejectsATagOnAMissingObstacle) {
  const std::string text =
      replace_line(paper_text(), kTag7, "  - {id: 7, on: eats, face: -x, offset: 2.3}");
  EXPECT_EQ(error_of(text),
            at(text, "{id: 7,") +
                "tag 7: on: no obstacle named 'eats' (have: north, south, east, west, centre_box)");
}

TEST(WorldLoader, RejectsABadFaceName) {
  const std::string text =
      replace_line(paper_text(), kTag7, "  - {id: 7, on: east, face: west, offset: 2.3}");
  EXPECT_EQ(error_of(text),
            at(text, kTag7) + "tag 7: face: expected one of +x, -x, +y, -y, got 'west'");
}

TEST(WorldLoader, RejectsAStartInsideTheBox) {
  const std::string text = replace_line(paper_text(), "start:", "start: {x: 0.5, y: -0.5, yaw: 0}");
  EXPECT_EQ(error_of(text),
            at(text, "start:") +
                "start: (0.5, -0.5) is inside 'centre_box' grown by the robot radius 0.176 m");
}

TEST(WorldLoader, RejectsAStartCloserToTheBoxThanTheRobotRadius) {
  const std::string text = replace_line(paper_text(), "start:", "start: {x: 1.1, y: 0, yaw: 0}");
  EXPECT_TRUE(contains(error_of(text), "is inside 'centre_box' grown by the robot radius"));
  EXPECT_NO_THROW(parse_world(text, kName, 0.05));
}

TEST(WorldLoader, RejectsAStartOutsideTheBounds) {
  const std::string text = replace_line(paper_text(), "start:", "start: {x: 9.0, y: 0, yaw: 0}");
  EXPECT_EQ(
      error_of(text),
      at(text, "start:") + "start: (9, 0) is outside the world bounds [-5.2, 5.2] x [-5.2, 5.2]");
}

TEST(WorldLoader, RejectsAStartOutsideExplicitBounds) {
  const std::string text = paper_text() + "bounds: {min: [-3, -3], max: [3, 3]}\n";
  EXPECT_TRUE(starts_with(
      error_of(text), at(text, "start:") + "start: (-4, -4) is outside the world bounds [-3, 3]"));
}

TEST(WorldLoader, RejectsInvertedBounds) {
  const std::string text = paper_text() + "bounds: {min: [6, -6], max: [-6, 6]}\n";
  EXPECT_TRUE(
      starts_with(error_of(text), at(text, "bounds:") + "bounds: min (6, -6) must be below max"));
}

TEST(WorldLoader, RejectsAWorldWithoutObstacles) {
  EXPECT_EQ(error_of("name: void\nstart: {x: 0, y: 0, yaw: 0}\n"),
            kName + ":1: no obstacles: give at least one wall or box");
}

TEST(WorldLoader, RejectsANonMappingDocument) {
  EXPECT_EQ(error_of("- just\n- a list\n"), kName + ":1: expected a mapping, got a sequence");
}

TEST(WorldLoader, NeverLetsAYamlExceptionEscape) {
  // Every prefix of the paper room either loads or fails with a located sar::Error.
  const std::string text = paper_text();
  for (std::size_t n = 0; n < text.size(); n += 7) {
    try {
      parse_world(text.substr(0, n), kName);
    } catch (const Error& e) {
      EXPECT_TRUE(starts_with(e.what(), kName + ":")) << "prefix " << n;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "prefix " << n << ": " << e.what();
    }
  }
}

TEST(WorldLoader, InputsKeptFromFuzzingLoadOrFailWithALocatedError) {
  // tests/fuzz/regressions/world: inputs that once crashed or hung world_fuzz.
  for (const auto& [name, text] : test::fuzz_inputs("regressions/world")) {
    try {
      parse_world(text, name);
    } catch (const Error& e) {
      EXPECT_TRUE(starts_with(e.what(), name + ":")) << name << ": " << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << name << ": not a sar::Error: " << e.what();
    }
  }
}

}  // namespace
}  // namespace sar::world
