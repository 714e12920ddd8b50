#include "render/shader_program.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "engine/core/error.h"

namespace sar::render {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RuntimeFailure("cannot read shader " + path + " (set SAR_SHADER_DIR?)");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The source with `defines` after its first line (the #version line, which must come first).
std::string with_defines(const std::string& src, const std::string& defines) {
  if (defines.empty()) return src;
  const std::size_t eol = src.find('\n');
  if (eol == std::string::npos) return src + "\n" + defines;
  return src.substr(0, eol + 1) + defines + src.substr(eol + 1);
}

GLuint compile(GLenum kind, const std::string& path, const std::string& defines) {
  const std::string src = with_defines(read_text(path), defines);
  GLuint s = glCreateShader(kind);
  const char* text = src.c_str();
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(static_cast<std::size_t>(len) + 1, '\0');
    glGetShaderInfoLog(s, len, nullptr, log.data());
    glDeleteShader(s);
    throw RuntimeFailure(path + ": shader does not compile: " + log.data());
  }
  return s;
}

}  // namespace

std::string shader_dir() {
  if (const char* d = std::getenv("SAR_SHADER_DIR"); d != nullptr && *d != '\0') return d;
  return SAR_SHADER_DIR;
}

ShaderProgram::ShaderProgram(const std::string& vert_name, const std::string& frag_name,
                             const std::string& defines) {
  const std::string dir = shader_dir();
  GLuint vs = compile(GL_VERTEX_SHADER, dir + "/" + vert_name, defines);
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, dir + "/" + frag_name, defines);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glLinkProgram(id_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetProgramInfoLog(id_, sizeof log, nullptr, log);
    glDeleteProgram(id_);
    throw RuntimeFailure(vert_name + " + " + frag_name + ": program does not link: " + log);
  }
}

ShaderProgram::~ShaderProgram() {
  if (id_ != 0) glDeleteProgram(id_);
}

void ShaderProgram::use() const { glUseProgram(id_); }

GLint ShaderProgram::uniform(const char* name) const { return glGetUniformLocation(id_, name); }

void ShaderProgram::set(const char* name, const Eigen::Matrix4f& m) const {
  glUniformMatrix4fv(uniform(name), 1, GL_FALSE, m.data());
}
void ShaderProgram::set(const char* name, const Eigen::Vector3f& v) const {
  glUniform3f(uniform(name), v.x(), v.y(), v.z());
}
void ShaderProgram::set(const char* name, float v) const { glUniform1f(uniform(name), v); }
void ShaderProgram::set(const char* name, int v) const { glUniform1i(uniform(name), v); }

}  // namespace sar::render
