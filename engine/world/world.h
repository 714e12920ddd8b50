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

/// Which half of a (feature, target) pair a tag is.
enum class TagRole { Feature, Target };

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

  /// Side of the black square, the `tagsize` apriltag's pose estimation wants (8 of 10 cells).
  double black_size() const { return size * 0.8; }
  /// World corners of the printed square: top-left, top-right, bottom-right, bottom-left as seen
  /// from the front (image order).
  std::array<Eigen::Vector3d, 4> corners() const;
};

/// A (feature tag, target tag) pair; a valid pair stands for a victim.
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
  Eigen::AlignedBox2d bounds;       ///< floor rectangle spanning every obstacle

  /// The tag with this id, or nullptr.
  const Tag* find_tag(int id) const;
  /// Number of valid pairs (victims).
  int valid_pair_count() const;
  /// True when the floor point is inside any obstacle grown by margin.
  bool blocked(const Eigen::Vector2d& p, double margin = 0.0) const;
};

/// "+x", "-x", "+y", "-y".
const char* face_name(Face f);
/// "feature" or "target".
const char* role_name(TagRole r);

}  // namespace sar::world
