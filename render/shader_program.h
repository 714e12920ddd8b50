#pragma once
/// ShaderProgram: a linked GLSL program built from files in the shader directory.

#include <string>

#include <Eigen/Core>

#include "render/gl.h"

namespace sar::render {

/// The directory shaders are read from: $SAR_SHADER_DIR, else the source tree's shaders/.
std::string shader_dir();

/// A vertex + fragment program; compile and link errors throw RuntimeFailure with the GLSL log.
class ShaderProgram {
 public:
  /// Builds from shader_dir()/<vert_name> and shader_dir()/<frag_name>; `defines` (lines such as
  /// "#define X 1\n") is inserted into both after their #version line.
  ShaderProgram(const std::string& vert_name, const std::string& frag_name,
                const std::string& defines = "");
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  /// glUseProgram.
  void use() const;
  /// Uniform location by name (cached by GL); -1 when the uniform is unused.
  GLint uniform(const char* name) const;
  /// Sets a mat4 uniform (column-major, as Eigen stores it).
  void set(const char* name, const Eigen::Matrix4f& m) const;
  /// Sets a vec3 uniform.
  void set(const char* name, const Eigen::Vector3f& v) const;
  /// Sets a float uniform.
  void set(const char* name, float v) const;
  /// Sets an int (or sampler) uniform.
  void set(const char* name, int v) const;

 private:
  GLuint id_ = 0;
};

}  // namespace sar::render
