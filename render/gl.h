#pragma once
/// The one place render/ and app/ get OpenGL declarations from (GLVND's libOpenGL, GL 3.3 core).

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstddef>

namespace sar::render {

/// Enables vertex attribute `index` of the bound vertex array as `components` floats at byte
/// `offset` of each `stride`-byte vertex in the bound GL_ARRAY_BUFFER.
inline void float_attrib(GLuint index, GLint components, std::size_t stride, std::size_t offset) {
  glEnableVertexAttribArray(index);
  glVertexAttribPointer(index, components, GL_FLOAT, GL_FALSE, static_cast<GLsizei>(stride),
                        reinterpret_cast<const void*>(offset));
}

}  // namespace sar::render
