#include "render/scene_renderer.h"

#include <cstddef>
#include <vector>

#include "engine/world/tag_bitmap.h"
#include "render/mesh_builder.h"

namespace sar::render {
namespace {

const Eigen::Vector3f kFloorColor{0.50f, 0.52f, 0.54f};
const Eigen::Vector3f kTagPaper{1.0f, 1.0f, 1.0f};

void add_floor(MeshBuilder& mb, const world::World& w) {
  const Eigen::Vector2d lo = w.bounds.min(), hi = w.bounds.max();
  mb.quad({Eigen::Vector3d(lo.x(), hi.y(), 0), Eigen::Vector3d(hi.x(), hi.y(), 0),
           Eigen::Vector3d(hi.x(), lo.y(), 0), Eigen::Vector3d(lo.x(), lo.y(), 0)},
          kFloorColor, MeshBuilder::kFloor);
}

void add_obstacles(MeshBuilder& mb, const world::World& w) {
  for (const auto& o : w.obstacles) {
    mb.box(Eigen::Vector3d(o.center.x(), o.center.y(), 0.5 * o.height),
           Eigen::Vector3d(0.5 * o.size.x(), 0.5 * o.size.y(), 0.5 * o.height), o.yaw, o.color);
  }
}

void add_tags(MeshBuilder& mb, const world::World& w) {
  for (std::size_t i = 0; i < w.tags.size(); ++i)
    mb.quad(w.tags[i].corners(), kTagPaper, static_cast<float>(i));
}

/// TurtleBot 2: Kobuki base, three plates on posts, the Kinect, and a heading marker.
void add_robot(MeshBuilder& mb, const RobotConfig& r, const sensors::CameraModel& cam) {
  const Eigen::Vector3f base{0.16f, 0.16f, 0.17f}, plate{0.10f, 0.10f, 0.10f};
  const Eigen::Vector3f post{0.75f, 0.75f, 0.78f}, kinect{0.05f, 0.05f, 0.05f};
  const Eigen::Vector3f top{0.86f, 0.86f, 0.84f}, heading{0.85f, 0.12f, 0.10f};
  mb.cylinder(0, 0, 0.01, r.base_height, r.radius, 40, base);
  for (double z : {0.15, 0.26}) mb.cylinder(0, 0, z, z + 0.012, r.radius - 0.01, 40, plate);
  // A light top plate with a red arrow on it, so the heading reads in a view from above.
  const double z_top = 0.40;
  mb.cylinder(0, 0, z_top, z_top + 0.012, r.radius - 0.01, 40, top);
  const double za = z_top + 0.0125;
  mb.quad({Eigen::Vector3d(0.14, 0.0, za), Eigen::Vector3d(-0.07, -0.09, za),
           Eigen::Vector3d(-0.02, 0.0, za), Eigen::Vector3d(-0.07, 0.09, za)},
          heading, MeshBuilder::kPlain);
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0})
      mb.cylinder(0.08 * sx, 0.11 * sy, r.base_height, z_top, 0.008, 8, post);
  const Eigen::Vector3d m = cam.mount;
  mb.box({m.x() - 0.02, m.y(), m.z()}, {0.03, 0.14, 0.02}, 0.0, kinect);
  mb.box({m.x() - 0.02, m.y(), m.z() - 0.03}, {0.02, 0.02, 0.01}, 0.0, kinect);
}

}  // namespace

SceneRenderer::Mesh SceneRenderer::upload(const std::vector<Vertex>& v) {
  Mesh m;
  glGenVertexArrays(1, &m.vao);
  glGenBuffers(1, &m.vbo);
  glBindVertexArray(m.vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(Vertex)), v.data(),
               GL_STATIC_DRAW);
  float_attrib(0, 3, sizeof(Vertex), offsetof(Vertex, position));
  float_attrib(1, 3, sizeof(Vertex), offsetof(Vertex, normal));
  float_attrib(2, 3, sizeof(Vertex), offsetof(Vertex, color));
  float_attrib(3, 2, sizeof(Vertex), offsetof(Vertex, uv));
  float_attrib(4, 1, sizeof(Vertex), offsetof(Vertex, layer));
  glBindVertexArray(0);
  m.count = static_cast<GLsizei>(v.size());
  return m;
}

void SceneRenderer::destroy(Mesh& m) {
  glDeleteBuffers(1, &m.vbo);
  glDeleteVertexArrays(1, &m.vao);
  m = {};
}

SceneRenderer::SceneRenderer(const world::World& world, const RobotConfig& robot,
                             const sensors::CameraModel& camera)
    : world_(world),
      flat_program_{{"scene.vert", "scene.frag", "#define SURFACE 1\n"},
                    {"scene.vert", "scene.frag", "#define SURFACE 1\n#define SHADED 1\n"}},
      floor_program_{{"scene.vert", "scene.frag", "#define SURFACE 2\n"},
                     {"scene.vert", "scene.frag", "#define SURFACE 2\n#define SHADED 1\n"}},
      tag_program_{{"scene.vert", "scene.frag", "#define SURFACE 3\n"},
                   {"scene.vert", "scene.frag", "#define SURFACE 3\n#define SHADED 1\n"}} {
  MeshBuilder floor, obstacles, tags;
  add_floor(floor, world);
  add_obstacles(obstacles, world);
  add_tags(tags, world);
  floor_mesh_ = upload(floor.vertices());
  obstacle_mesh_ = upload(obstacles.vertices());
  tag_mesh_ = upload(tags.vertices());
  MeshBuilder rb;
  add_robot(rb, robot, camera);
  robot_mesh_ = upload(rb.vertices());

  // One texture layer per tag: its real tag36h11 bitmap, sampled with nearest filtering so that
  // cell edges stay sharp at every distance the detector can read.
  const int n = std::max<int>(1, static_cast<int>(world.tags.size()));
  const int cells = world::tag36h11_bitmap(0).size;
  std::vector<std::uint8_t> texels(static_cast<std::size_t>(cells) * cells * n, 255);
  for (std::size_t i = 0; i < world.tags.size(); ++i) {
    const world::TagBitmap b = world::tag36h11_bitmap(world.tags[i].id);
    std::copy(b.cells.begin(), b.cells.end(),
              texels.begin() + static_cast<std::ptrdiff_t>(i * b.cells.size()));
  }
  glGenTextures(1, &tag_textures_);
  glBindTexture(GL_TEXTURE_2D_ARRAY, tag_textures_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_R8, cells, cells, n, 0, GL_RED, GL_UNSIGNED_BYTE,
               texels.data());
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

SceneRenderer::~SceneRenderer() {
  destroy(floor_mesh_);
  destroy(obstacle_mesh_);
  destroy(tag_mesh_);
  destroy(robot_mesh_);
  glDeleteTextures(1, &tag_textures_);
}

void SceneRenderer::prepare(const ShaderProgram& program, const ViewCamera& camera,
                            float lamp_reach) const {
  program.use();
  program.set("u_view", camera.view);
  program.set("u_projection", camera.projection);
  program.set("u_light_dir", Eigen::Vector3f(0.35f, 0.55f, 0.76f).normalized().eval());
  program.set("u_tags", 0);
  const Eigen::Matrix4f eye_from_world = camera.view;
  const Eigen::Vector3f eye =
      -eye_from_world.topLeftCorner<3, 3>().transpose() * eye_from_world.topRightCorner<3, 1>();
  program.set("u_eye", eye);
  program.set("u_lamp_reach", lamp_reach);
}

void SceneRenderer::draw_mesh(const ShaderProgram& program, const Mesh& mesh,
                              const Eigen::Matrix4f& model) {
  if (mesh.count == 0) return;
  program.set("u_model", model);
  glBindVertexArray(mesh.vao);
  glDrawArrays(GL_TRIANGLES, 0, mesh.count);
}

void SceneRenderer::draw(const ViewCamera& camera, const std::optional<Pose2>& robot,
                         bool cull_back_faces, bool shaded, float lamp_reach) const {
  const int lit = shaded ? 1 : 0;
  const ShaderProgram& flat = flat_program_[lit];
  const ShaderProgram& floor = floor_program_[lit];
  const ShaderProgram& tags = tag_program_[lit];
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  if (cull_back_faces) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);  // MeshBuilder winds every face counter-clockwise seen from outside
  } else {
    glDisable(GL_CULL_FACE);
  }
  glDisable(GL_BLEND);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D_ARRAY, tag_textures_);

  // The order of the single mesh this once was (floor, obstacles, tags), so that depth ties
  // resolve as they always did.
  const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
  prepare(floor, camera, lamp_reach);
  draw_mesh(floor, floor_mesh_, identity);
  prepare(flat, camera, lamp_reach);
  draw_mesh(flat, obstacle_mesh_, identity);
  prepare(tags, camera, lamp_reach);
  draw_mesh(tags, tag_mesh_, identity);
  if (robot) {
    Eigen::Affine3f model = Eigen::Affine3f::Identity();
    model.translate(Eigen::Vector3f(static_cast<float>(robot->x), static_cast<float>(robot->y), 0));
    model.rotate(Eigen::AngleAxisf(static_cast<float>(robot->yaw), Eigen::Vector3f::UnitZ()));
    flat.use();  // its view and projection are set above
    draw_mesh(flat, robot_mesh_, model.matrix());
  }
  glBindVertexArray(0);
  glDisable(GL_CULL_FACE);
}

}  // namespace sar::render
