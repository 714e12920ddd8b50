#pragma once
/// World: the static scene of one search-and-rescue map (walls, boxes, AprilTags, tag pairs,
/// start).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "engine/core/pose2.h"

namespace sar::world {

/// What an obstacle is, for drawing and reporting; physics treats both alike.
enum class ObstacleKind { Wall, Box };

/// A vertical face of an obstacle, named by its outward normal in the obstacle's own frame.
enum class Face { PosX, NegX, PosY, NegY };

/// One face of an obstacle in world coordinates.
struct FaceFrame {
  Eigen::Vector2d center;   ///< middle of the face on the floor plane
  Eigen::Vector2d normal;   ///< outward unit normal (horizontal)
  Eigen::Vector2d right;    ///< unit tangent pointing right for a viewer facing the face
  double half_width = 0.0;  ///< half the face's horizontal extent
};

/// An axis-aligned-in-its-own-frame box standing on the floor: a wall segment or an obstacle.
struct Obstacle {
  std::string name;
  ObstacleKind kind = ObstacleKind::Wall;
  Eigen::Vector2d center{0.0, 0.0};            ///< metres, world frame
  Eigen::Vector2d size{1.0, 1.0};              ///< full extents along the obstacle's local x and y
  double yaw = 0.0;                            ///< radians
  double height = 1.0;                         ///< metres
  Eigen::Vector3f color{0.88f, 0.86f, 0.80f};  ///< RGB in [0, 1] (default: light wall paint)

  /// The four floor corners, counter-clockwise.
  std::array<Eigen::Vector2d, 4> corners() const;
  /// True when the floor point lies inside the footprint grown by margin.
  bool contains(const Eigen::Vector2d& p, double margin = 0.0) const;
  /// The given face in world coordinates.
  FaceFrame face(Face f) const;
};

/// Which half of a (feature, target) pair a tag is. A victim tag is the target of its own pair.
enum class TagRole { Feature, Target };

/// What a tag stands for, fixed by its id in every world (docs/architecture.md §5, "Search
/// worlds"), so that what is learned in one world means the same in the next:
/// - ids 100-259: a **feature** of one of kFeatureClasses (blood, clothing, paint, rubble);
/// - ids 300-399: a **victim**, found when its tag is detected;
/// - every other id: a **pair tag**, half of a (feature, target) pair listed under `pairs:` (the
///   paper's worlds).
enum class TagKind { PairTag, Feature, Victim };

/// A class of feature tags: the ids it owns and whether a victim lies near its features in the
/// search sets (the generator's rule, assets/worlds/sets/search_*.yaml).
struct FeatureClass {
  const char* name;
  int first_id;
  int last_id;
  bool predictive;  ///< in the search sets, a victim lies near it with the set's probability
};

/// The four feature classes, by class number. Two predict a victim nearby, two are decoys.
inline constexpr FeatureClass kFeatureClasses[] = {
    {"blood", 100, 139, true},
    {"clothing", 140, 179, true},
    {"paint", 180, 219, false},
    {"rubble", 220, 259, false},
};
inline constexpr int kFeatureClassCount = 4;
static_assert(sizeof kFeatureClasses / sizeof kFeatureClasses[0] == kFeatureClassCount);
inline constexpr int kFirstVictimId = 300;
inline constexpr int kLastVictimId = 399;

/// The kind of tag id.
TagKind tag_kind(int id);
/// The feature class of tag id (index into kFeatureClasses), -1 when it is no feature.
int feature_class_of(int id);
/// "pair tag", "feature" or "victim".
const char* kind_name(TagKind k);

/// A printed tag36h11 AprilTag stuck upright on one face of an obstacle.
struct Tag {
  int id = 0;
  double size = 0.5;       ///< printed square including the white ring (10 cells), metres
  std::string surface;     ///< name of the obstacle it is on
  Face face = Face::PosX;  ///< which face of that obstacle
  double offset = 0.0;     ///< along the face, to the right as seen from the front, metres
  double z = 0.35;         ///< height of the tag's centre above the floor, metres

  // Derived by the loader:
  Eigen::Vector3d center{0, 0, 0};  ///< world position of the tag's centre (1 mm proud of the face)
  Eigen::Vector2d normal{1, 0};     ///< outward horizontal unit normal: the direction it faces
  Eigen::Vector2d right{0, 1};      ///< image +x direction as seen from the front
  int pair = -1;                    ///< index into World::pairs, -1 when unpaired
  TagRole role = TagRole::Feature;
  TagKind kind = TagKind::PairTag;  ///< tag_kind(id)
  int feature_class = -1;           ///< feature_class_of(id)

  /// Side of the black square, the `tagsize` apriltag's pose estimation wants (8 of 10 cells).
  double black_size() const { return size * 0.8; }
  /// World corners of the printed square: top-left, top-right, bottom-right, bottom-left as seen
  /// from the front (image order).
  std::array<Eigen::Vector3d, 4> corners() const;
};

/// A (feature tag, target tag) pair; a valid pair stands for a victim. A victim tag is a valid
/// pair of one tag (feature_id == target_id): it is found when that tag is detected, by the same
/// rule ("both tags of the pair in one frame") that finds a pair.
struct TagPair {
  int feature_id = 0;
  int target_id = 1;
  bool valid = false;
};

/// The static world. Shared read-only by every episode that runs in it.
struct World {
  std::string name;                 ///< from the file's `name:` key
  std::string source;               ///< path it was loaded from ("" when built in code)
  std::vector<Obstacle> obstacles;  ///< walls first, then boxes, in file order
  std::vector<Tag> tags;            ///< in file order
  std::vector<TagPair> pairs;       ///< in file order; a pair's index is its number
  Pose2 start;                      ///< where every episode begins
  /// m: a search world's "near" (its set's radius): a victim tag within it of a predictive
  /// feature lies near it. 0 in the paper's worlds (`victim_radius:` absent).
  double victim_radius = 0.0;
  Eigen::AlignedBox2d bounds;  ///< floor rectangle spanning every obstacle

  /// The tag with this id, or nullptr.
  const Tag* find_tag(int id) const;
  /// Number of valid pairs (victims).
  int valid_pair_count() const;
  /// True when the world's victims are victim tags (a search world) rather than tag pairs.
  bool has_victim_tags() const;
  /// Victim tags whose centre lies within radius (on the floor plane) of tag t's centre.
  int victims_near(const Tag& t, double radius) const;
  /// True when the floor point is inside any obstacle grown by margin.
  bool blocked(const Eigen::Vector2d& p, double margin = 0.0) const;
};

/// "+x", "-x", "+y", "-y".
const char* face_name(Face f);
/// "feature" or "target".
const char* role_name(TagRole r);

}  // namespace sar::world
