# The `sar` executable: CLI subcommands (app/cli) and the Dear ImGui trainer (app/gui).
file(GLOB_RECURSE SAR_APP_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(FILTER SAR_APP_SOURCES EXCLUDE REGEX "/app/report/")

# sar_report: CPU figures (line plots with quartile bands) written as PNG by sar_image; no GL
# (its headers are refused and a test checks the binary links none), no window.
# Text comes from stb_truetype (header-only use of Debian's libstb-dev) and DejaVu Sans.
file(GLOB SAR_REPORT_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp")
find_path(SAR_STB_INCLUDE_DIR stb/stb_truetype.h REQUIRED)
add_library(sar_report STATIC ${SAR_REPORT_SOURCES})
add_library(sar::report ALIAS sar_report)
target_include_directories(sar_report SYSTEM PRIVATE "${SAR_STB_INCLUDE_DIR}")
target_link_libraries(sar_report PUBLIC sar::engine sar::image)
sar_warnings(sar_report)
sar_forbid_graphics_headers(sar_report)

add_executable(sar ${SAR_APP_SOURCES})
# Debian's libimgui-dev ships the core and its GLFW / OpenGL3 backends in one static library;
# the OpenGL3 backend loads libGL.so.1 itself at run time (docs/architecture.md §14).
target_link_libraries(sar PRIVATE sar::report sar::render sar::image sar::engine
                                  CLI11::CLI11 nlohmann_json::nlohmann_json
                                  PkgConfig::IMGUI glfw OpenGL::OpenGL Threads::Threads ${CMAKE_DL_LIBS})
sar_warnings(sar)
# `sar bench` reports the build it measured.
target_compile_definitions(sar PRIVATE SAR_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
set_target_properties(sar PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
