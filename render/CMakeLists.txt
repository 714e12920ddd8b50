# sar_render: headless EGL context, scene renderer, the RgbdSource implementation.
# It draws into whatever GL context is current; it never creates windows.
file(GLOB_RECURSE SAR_RENDER_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")

add_library(sar_render STATIC ${SAR_RENDER_SOURCES})
add_library(sar::render ALIAS sar_render)
target_link_libraries(sar_render
  PUBLIC sar::engine sar::image OpenGL::OpenGL OpenGL::EGL
  PRIVATE apriltag::apriltag)
target_compile_definitions(sar_render PUBLIC GL_GLEXT_PROTOTYPES
                                      SAR_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
sar_warnings(sar_render)
