# sar_render: headless EGL context, scene renderer, the RgbdSource implementation.
# It draws into whatever GL context is current; it never creates windows.
set(SAR_RENDER_SOURCES
    color_target.cpp
    depth_colormap.cpp
    egl_context.cpp
    framebuffer.cpp
    kinect_renderer.cpp
    mesh_builder.cpp
    orbit_camera.cpp
    overlay_renderer.cpp
    overview_renderer.cpp
    scene_renderer.cpp
    shader_program.cpp
    texture2d.cpp
    view_camera.cpp
)

add_library(sar_render STATIC ${SAR_RENDER_SOURCES})
add_library(sar::render ALIAS sar_render)
target_link_libraries(sar_render
  PUBLIC sar::engine sar::image OpenGL::OpenGL OpenGL::EGL
  PRIVATE apriltag::apriltag)
target_compile_definitions(sar_render PUBLIC GL_GLEXT_PROTOTYPES
                                      SAR_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
sar_warnings(sar_render)
