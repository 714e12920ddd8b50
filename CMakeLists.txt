cmake_minimum_required(VERSION 3.25)
project(sar VERSION 0.1.0 LANGUAGES C CXX)

# sar: reinforcement-learning robot search and rescue, simulator and trainer.
# Every dependency is a Debian 12 package (scripts/setup.sh installs them); none is vendored.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SAR_BUILD_TESTS "Build the GoogleTest suite and benchmarks" ON)
option(SAR_SANITIZE "Build everything with AddressSanitizer + UBSan (the asan preset)" OFF)
# Sweeps across ranks (mpirun -n N sar experiment run SPEC): Debian's Open MPI. OFF builds a sar
# that runs every sweep on one machine and refuses to start under mpirun.
option(SAR_WITH_MPI "Build with MPI (libopenmpi-dev) for distributed sweeps" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(SarTargets)
if(SAR_SANITIZE)
  sar_sanitize_everything()
endif()

find_package(Threads REQUIRED)
find_package(Simbody REQUIRED CONFIG)
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
find_package(apriltag REQUIRED CONFIG)
find_package(yaml-cpp REQUIRED CONFIG)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(glfw3 3.3 REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
if(SAR_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
endif()

# Where the program finds shaders/ and assets/ unless SAR_SHADER_DIR / SAR_ASSET_DIR say otherwise.
set(SAR_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(engine)
add_subdirectory(image)
add_subdirectory(render)
add_subdirectory(app)

if(SAR_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED CONFIG)
  find_package(benchmark REQUIRED CONFIG)
  add_subdirectory(tests)
  # tests/fuzz is a project of its own; tests/build holds fixtures the build checks compile alone.
  sar_check_sources_listed("^tests/(fuzz|build)/" engine image render app tests)
endif()
