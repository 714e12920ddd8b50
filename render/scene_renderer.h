#pragma once
/// SceneRenderer: draws a World (floor, walls, boxes, textured tags) and the robot into the current
/// GL context. It owns GPU buffers only; the caller owns the context and the target framebuffer.

#include <memory>
#include <optional>

#include "engine/config/config.h"
#include "engine/core/pose2.h"
#include "engine/sensors/camera_model.h"
#include "engine/world/world.h"
#include "render/gl.h"
#include "render/mesh_builder.h"
#include "render/shader_program.h"
#include "render/view_camera.h"

namespace sar::render {

/// The Kinect's lamp (kinect.rgb shading): its light has fallen to half at this distance, m.
inline constexpr float kKinectLampReach = 2.5f;

/// Colour of everything that is not geometry (what the Kinect sees above the walls).
inline constexpr float kBackground[3] = {0.72f, 0.78f, 0.84f};

/// GPU copy of one static world plus the robot model. Build once, draw many frames.
class SceneRenderer {
 public:
  /// Uploads the world's meshes and tag textures; needs a current GL 3.3 context.
  SceneRenderer(const world::World& world, const RobotConfig& robot,
                const sensors::CameraModel& camera);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Draws the world, and the robot at `robot` when given, into the bound framebuffer.
  /// cull_back_faces skips faces seen from behind (every closed mesh's far side); a view from
  /// inside the room, as the Kinect's, looks the same either way and draws a quarter faster.
  /// shaded lights the scene from a lamp at the eye (shaders/scene.frag's SHADED): faces and
  /// distance change brightness, as in a camera's image; the lamp's light has fallen to half at
  /// lamp_reach metres.
  void draw(const ViewCamera& camera, const std::optional<Pose2>& robot,
            bool cull_back_faces = false, bool shaded = false,
            float lamp_reach = kKinectLampReach) const;

  /// The world this renderer was built for.
  const world::World& world() const { return world_; }

 private:
  struct Mesh {
    GLuint vao = 0;
    GLuint vbo = 0;
    GLsizei count = 0;
  };
  static Mesh upload(const std::vector<Vertex>& vertices);
  static void destroy(Mesh& m);
  /// Sets the per-frame uniforms of one program.
  void prepare(const ShaderProgram& program, const ViewCamera& camera, float lamp_reach) const;
  /// Draws one mesh with u_model = model.
  static void draw_mesh(const ShaderProgram& program, const Mesh& mesh,
                        const Eigen::Matrix4f& model);

  const world::World& world_;
  // One program per kind of surface (shaders/scene.frag's SURFACE), each drawing its own batch,
  // so no fragment pays for another kind's shading.
  // The same three with SHADED lighting, index 1 of each.
  ShaderProgram flat_program_[2];
  ShaderProgram floor_program_[2];
  ShaderProgram tag_program_[2];
  Mesh floor_mesh_;
  Mesh obstacle_mesh_;
  Mesh tag_mesh_;
  Mesh robot_mesh_;
  GLuint tag_textures_ = 0;
};

}  // namespace sar::render
