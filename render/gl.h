#pragma once
/// The one place render/ and app/ get OpenGL declarations from (GLVND's libOpenGL, GL 3.3 core).

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
