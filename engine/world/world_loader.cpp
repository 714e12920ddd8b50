#include "engine/world/world_loader.h"

#include <cmath>
#include <map>
#include <optional>

#include "engine/core/error.h"
#include "engine/core/yaml_reader.h"
#include "engine/world/tag_bitmap.h"

namespace sar::world {
namespace {

constexpr double kTagProud = 0.001;    // tag centre sits 1 mm in front of its face
constexpr double kBuriedProbe = 0.01;  // corners probed 1 cm in front of the face
constexpr double kFitSlack = 1e-9;     // a tag that exactly fills its face still fits

using Numbers = std::vector<double>;

/// Calls an item by its id or name when that is readable ("tag 7"), else by its place ("tags[3]").
YamlValue name_item(const YamlValue& raw, const std::string& kind, const std::string& key,
                    bool quote) {
  if (raw.is_map()) {
    try {
      if (const auto v = raw.find(key)) {
        const std::string name = v->as_string();
        if (!name.empty()) return raw.named(kind + " " + (quote ? "'" + name + "'" : name));
      }
    } catch (const Error&) {
      // Unreadable name: fall back to the list position; the key is reported when read.
    }
  }
  return raw;
}

/// "(x, y)"; appended piece by piece because GCC 12 misreports `"(" + std::string` (-Wrestrict).
std::string point_text(double x, double y) {
  std::string s(1, '(');
  s += format_number(x);
  s += ", ";
  s += format_number(y);
  s += ')';
  return s;
}

Obstacle read_obstacle(const YamlValue& item, ObstacleKind kind) {
  item.expect_keys({"name", "center", "size", "height", "yaw", "color"});
  Obstacle o;
  o.kind = kind;
  o.name = item.at("name").as_string();
  if (o.name.empty()) item.at("name").fail("must not be empty");
  const Numbers c = item.at("center").as_numbers(2);
  const Numbers s = item.at("size").as_numbers(2, Range::positive());
  o.center = {c[0], c[1]};
  o.size = {s[0], s[1]};
  o.height = item.at("height").as_number(Range::positive());
  item.read("yaw", o.yaw);
  if (const auto color = item.find("color")) {
    const Numbers rgb = color->as_numbers(3, Range::closed(0.0, 1.0));
    o.color = {static_cast<float>(rgb[0]), static_cast<float>(rgb[1]), static_cast<float>(rgb[2])};
  }
  return o;
}

Face read_face(const YamlValue& v) {
  const std::string s = v.as_string();
  if (s == "+x") return Face::PosX;
  if (s == "-x") return Face::NegX;
  if (s == "+y") return Face::PosY;
  if (s == "-y") return Face::NegY;
  v.fail("expected one of +x, -x, +y, -y, got '" + s + "'");
}

/// Reads one tag and derives its pose; checks that it fits on its face.
Tag read_tag(const YamlValue& item, const World& world, const std::map<std::string, int>& by_name,
             double default_size, double default_z) {
  item.expect_keys({"id", "on", "face", "offset", "z", "size"});
  Tag t;
  const YamlValue id = item.at("id");
  t.id = id.as_int();
  if (t.id < 0 || t.id >= tag36h11_count())
    id.fail(std::to_string(t.id) + " is not a tag36h11 id (0.." +
            std::to_string(tag36h11_count() - 1) + ")");
  t.kind = tag_kind(t.id);
  t.feature_class = feature_class_of(t.id);
  const YamlValue on = item.at("on");
  t.surface = on.as_string();
  const auto found = by_name.find(t.surface);
  if (found == by_name.end()) {
    std::string names;
    for (const Obstacle& o : world.obstacles) names += (names.empty() ? "" : ", ") + o.name;
    on.fail("no obstacle named '" + t.surface + "' (have: " + names + ")");
  }
  const Obstacle& o = world.obstacles[static_cast<std::size_t>(found->second)];
  t.face = read_face(item.at("face"));
  t.offset = item.at("offset").as_number();
  t.z = default_z;
  item.read("z", t.z);
  t.size = default_size;
  item.read("size", t.size, Range::positive());

  const FaceFrame f = o.face(t.face);
  const std::string where = "'" + o.name + "' " + face_name(t.face);
  const double h = 0.5 * t.size;
  if (std::abs(t.offset) + h > f.half_width + kFitSlack)
    item.fail("off its surface: |offset| + size/2 = " + format_number(std::abs(t.offset) + h) +
              " m exceeds the half width " + format_number(f.half_width) + " m of face " + where);
  if (t.z - h < -kFitSlack)
    item.fail("off its surface: its bottom edge z - size/2 = " + format_number(t.z - h) +
              " m is below the floor");
  if (t.z + h > o.height + kFitSlack)
    item.fail("off its surface: its top edge z + size/2 = " + format_number(t.z + h) +
              " m is above the top of '" + o.name + "' (" + format_number(o.height) + " m)");

  const Eigen::Vector2d c = f.center + t.offset * f.right + kTagProud * f.normal;
  t.center = {c.x(), c.y(), t.z};
  t.normal = f.normal;
  t.right = f.right;
  return t;
}

/// A tag must not vanish into a neighbouring obstacle (e.g. a wall meeting its wall at a corner).
void check_not_buried(const YamlValue& item, const Tag& t, const World& world) {
  static const char* const kCorner[] = {"top-left", "top-right", "bottom-right", "bottom-left"};
  const auto corners = t.corners();
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const Eigen::Vector3d p = corners[k];
    const Eigen::Vector2d probe = p.head<2>() + (kBuriedProbe - kTagProud) * t.normal;
    for (const Obstacle& o : world.obstacles) {
      if (o.name == t.surface || p.z() >= o.height) continue;
      if (o.contains(probe, -kFitSlack))
        item.fail(std::string("buried in '") + o.name + "': its " + kCorner[k] + " corner " +
                  point_text(probe.x(), probe.y()) + " lies inside that obstacle");
    }
  }
}

void check_no_overlap(const std::vector<YamlValue>& items, const World& world, std::size_t j) {
  const Tag& b = world.tags[j];
  for (std::size_t i = 0; i < j; ++i) {
    const Tag& a = world.tags[i];
    if (a.surface != b.surface || a.face != b.face) continue;
    const double reach = 0.5 * (a.size + b.size) - kFitSlack;
    if (std::abs(a.offset - b.offset) < reach && std::abs(a.z - b.z) < reach)
      items[j].fail("overlaps tag " + std::to_string(a.id) + " (line " +
                    std::to_string(items[i].line()) + ") on face '" + a.surface + "' " +
                    face_name(a.face));
  }
}

void read_pairs(const YamlValue& root, World& world) {
  std::map<int, std::pair<int, int>> paired;  // tag id -> (pair index, line)
  for (const YamlValue& raw : root.items_of("pairs")) {
    const int index = static_cast<int>(world.pairs.size());
    const YamlValue item = raw.named("pair " + std::to_string(index));
    item.expect_keys({"feature", "target", "valid"});
    TagPair p;
    p.feature_id = item.at("feature").as_int();
    p.target_id = item.at("target").as_int();
    p.valid = item.at("valid").as_bool();
    for (const auto& [role, id] :
         {std::pair{"feature", p.feature_id}, std::pair{"target", p.target_id}}) {
      const Tag* t = world.find_tag(id);
      if (!t) item.at(role).fail("tag " + std::to_string(id) + " does not exist");
      if (t->kind != TagKind::PairTag)
        item.at(role).fail("tag " + std::to_string(id) + " is a " + kind_name(t->kind) +
                           " tag (ids 100-259 and 300-399), which is never half of a pair");
    }
    if (p.feature_id == p.target_id)
      item.fail("feature and target are the same tag (" + std::to_string(p.feature_id) + ")");
    for (const int id : {p.feature_id, p.target_id}) {
      if (const auto it = paired.find(id); it != paired.end())
        item.fail("tag " + std::to_string(id) + " is already in pair " +
                  std::to_string(it->second.first) + " (line " + std::to_string(it->second.second) +
                  ")");
      paired[id] = {index, item.line()};
    }
    for (Tag& t : world.tags) {
      if (t.id != p.feature_id && t.id != p.target_id) continue;
      t.pair = index;
      t.role = t.id == p.feature_id ? TagRole::Feature : TagRole::Target;
    }
    world.pairs.push_back(p);
  }
  // Each victim tag is a valid pair of one tag, after the listed pairs, in file order. A world's
  // victims are either valid pairs or victim tags: counted together, neither rule would hold.
  const int listed_valid = world.valid_pair_count();
  for (Tag& t : world.tags) {
    if (t.kind != TagKind::Victim) continue;
    if (listed_valid > 0)
      root.at("pairs").fail("lists " + std::to_string(listed_valid) +
                            " valid pairs, but the world has victim tags (ids 300-399, tag " +
                            std::to_string(t.id) +
                            "): its victims are either valid pairs or victim tags");
    t.pair = static_cast<int>(world.pairs.size());
    t.role = TagRole::Target;
    world.pairs.push_back({t.id, t.id, true});
  }
}

void read_bounds_and_start(const YamlValue& root, World& world, double robot_radius) {
  if (const auto b = root.find("bounds")) {
    b->expect_keys({"min", "max"});
    const Numbers lo = b->at("min").as_numbers(2), hi = b->at("max").as_numbers(2);
    if (!(lo[0] < hi[0] && lo[1] < hi[1]))
      b->fail("min " + point_text(lo[0], lo[1]) + " must be below max " + point_text(hi[0], hi[1]) +
              " in x and y");
    world.bounds =
        Eigen::AlignedBox2d(Eigen::Vector2d(lo[0], lo[1]), Eigen::Vector2d(hi[0], hi[1]));
  } else {
    world.bounds.setEmpty();
    for (const Obstacle& o : world.obstacles)
      for (const Eigen::Vector2d& c : o.corners()) world.bounds.extend(c);
  }

  const YamlValue s = root.at("start");
  s.expect_keys({"x", "y", "yaw"});
  world.start = {s.at("x").as_number(), s.at("y").as_number(), wrap_angle(s.at("yaw").as_number())};
  const Eigen::Vector2d p = world.start.position();
  const Eigen::AlignedBox2d& bb = world.bounds;
  if (!bb.contains(p))
    s.fail(point_text(p.x(), p.y()) + " is outside the world bounds [" +
           format_number(bb.min().x()) + ", " + format_number(bb.max().x()) + "] x [" +
           format_number(bb.min().y()) + ", " + format_number(bb.max().y()) + "]");
  for (const Obstacle& o : world.obstacles)
    if (o.contains(p, robot_radius))
      s.fail(point_text(p.x(), p.y()) + " is inside '" + o.name + "' grown by the robot radius " +
             format_number(robot_radius) + " m");
}

World parse(const std::string& text, const std::string& source, double robot_radius) {
  const YamlValue root = parse_yaml(text, source);
  root.expect_keys({"name", "walls", "boxes", "tag_size", "tag_z", "tags", "pairs", "start",
                    "bounds", "victim_radius"});
  World world;
  world.source = source;
  world.name = root.at("name").as_string();
  if (world.name.empty()) root.at("name").fail("must not be empty");

  std::map<std::string, int> by_name;
  std::vector<int> obstacle_lines;
  for (const auto& [key, kind] :
       {std::pair{"walls", ObstacleKind::Wall}, std::pair{"boxes", ObstacleKind::Box}}) {
    for (const YamlValue& raw : root.items_of(key)) {
      const YamlValue item =
          name_item(raw, kind == ObstacleKind::Wall ? "wall" : "box", "name", true);
      Obstacle o = read_obstacle(item, kind);
      if (const auto [it, fresh] =
              by_name.emplace(o.name, static_cast<int>(world.obstacles.size()));
          !fresh)
        item.fail("duplicate obstacle name (first at line " +
                  std::to_string(obstacle_lines[static_cast<std::size_t>(it->second)]) + ")");
      world.obstacles.push_back(std::move(o));
      obstacle_lines.push_back(item.line());
    }
  }
  if (world.obstacles.empty()) root.fail("no obstacles: give at least one wall or box");

  double tag_size = 0.5, tag_z = 0.35;
  root.read("tag_size", tag_size, Range::positive());
  root.read("tag_z", tag_z);
  std::vector<YamlValue> items;
  std::map<int, int> first_line;  // tag id -> line
  for (const YamlValue& raw : root.items_of("tags")) {
    const YamlValue item = name_item(raw, "tag", "id", false);
    Tag t = read_tag(item, world, by_name, tag_size, tag_z);
    if (const auto [it, fresh] = first_line.emplace(t.id, item.line()); !fresh)
      item.fail("duplicate id (first at line " + std::to_string(it->second) + ")");
    check_not_buried(item, t, world);
    world.tags.push_back(std::move(t));
    items.push_back(item);
    check_no_overlap(items, world, world.tags.size() - 1);
  }
  read_pairs(root, world);
  root.read("victim_radius", world.victim_radius, Range::positive());
  read_bounds_and_start(root, world, robot_radius);
  return world;
}

}  // namespace

World parse_world(const std::string& yaml_text, const std::string& source_name,
                  double robot_radius) {
  if (!std::isfinite(robot_radius) || robot_radius < 0.0)
    throw LogicError("parse_world: robot radius must be finite and >= 0, got " +
                     format_number(robot_radius));
  try {
    return parse(yaml_text, source_name, robot_radius);
  } catch (const YAML::Exception& e) {
    throw yaml_error(source_name, e);
  }
}

World load_world(const std::string& path, double robot_radius) {
  return parse_world(read_text_file(path, "world"), path, robot_radius);
}

}  // namespace sar::world
