# sar_engine: simulation, sensing, mapping, learning. No OpenGL, EGL, GLFW or ImGui (enforced).
# Sources are collected per module directory so that adding a file needs no edit here.
file(GLOB_RECURSE SAR_ENGINE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")

file(GLOB SAR_SIMBODY_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp")
sar_simbody_sources(${SAR_SIMBODY_SOURCES})

add_library(sar_engine STATIC ${SAR_ENGINE_SOURCES})
add_library(sar::engine ALIAS sar_engine)
target_include_directories(sar_engine PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(sar_engine
  PUBLIC Eigen3::Eigen
  PRIVATE SimTKsimbody SimTKmath SimTKcommon apriltag::apriltag apriltag::apriltag-utils
          yaml-cpp opencv_core opencv_imgproc ZLIB::ZLIB Threads::Threads)
target_compile_definitions(sar_engine PUBLIC SAR_SOURCE_DIR="${SAR_SOURCE_DIR}")
sar_warnings(sar_engine)
sar_no_ndebug(sar_engine)
sar_forbid_graphics_headers(sar_engine)
