# sar_image: the 8-bit Image and its PNG I/O (libpng). No OpenGL, EGL, GLFW or ImGui (enforced),
# so that CPU-only code (the report figures) writes PNGs without linking GL.
set(SAR_IMAGE_SOURCES
    png_io.cpp
)

add_library(sar_image STATIC ${SAR_IMAGE_SOURCES})
add_library(sar::image ALIAS sar_image)
target_include_directories(sar_image PUBLIC "${PROJECT_SOURCE_DIR}")
# sar_engine only for engine/core (sar::Error, AtomicFile); Image's interface needs neither.
target_link_libraries(sar_image PRIVATE sar::engine PNG::PNG)
sar_warnings(sar_image)
sar_forbid_graphics_headers(sar_image)
