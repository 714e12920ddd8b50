# libFuzzer targets for the three file readers (scripts/check_sanitizers.sh builds and runs them).
# A project of its own, configured with clang++ into build-fuzz:
#   cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++
# It compiles only the engine sources the readers need: no Simbody, OpenGL or OpenCV. The world
# loader asks apriltag how many tag36h11 codes there are (engine/world/tag_bitmap.cpp), so
# world_fuzz links the uninstrumented libapriltag and libapriltag-utils; yaml-cpp is uninstrumented
# too, so coverage guidance sees only our code.
cmake_minimum_required(VERSION 3.25)
project(sar_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

get_filename_component(SAR_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
list(APPEND CMAKE_MODULE_PATH "${SAR_ROOT}/cmake")
include(SarTargets)

find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(yaml-cpp REQUIRED CONFIG)
find_package(apriltag REQUIRED CONFIG)
find_package(ZLIB REQUIRED)

# Asserts stay on (no NDEBUG). The engine sources get coverage instrumentation (fuzzer-no-link),
# the targets also the libFuzzer main.
set(SAR_FUZZ_SANITIZERS address,undefined)
add_compile_options(-O1 -g -UNDEBUG -fno-omit-frame-pointer -fno-sanitize-recover=undefined)

function(sar_fuzz_library name)
  list(TRANSFORM ARGN PREPEND "${SAR_ROOT}/" OUTPUT_VARIABLE sources)
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC "${SAR_ROOT}")
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer-no-link,${SAR_FUZZ_SANITIZERS})
  target_link_libraries(${name} PUBLIC Eigen3::Eigen)
  sar_warnings(${name})
endfunction()

sar_fuzz_library(sar_fuzz_yaml engine/core/yaml_reader.cpp engine/core/bounded_read.cpp
                 engine/core/resource_limits.cpp)
target_link_libraries(sar_fuzz_yaml PUBLIC yaml-cpp)
sar_fuzz_library(sar_fuzz_config engine/config/config_loader.cpp engine/config/config_hash.cpp
                 engine/config/config_fields.cpp)
target_link_libraries(sar_fuzz_config PUBLIC sar_fuzz_yaml)
sar_fuzz_library(sar_fuzz_world engine/world/world_loader.cpp engine/world/world.cpp
                 engine/world/tag_bitmap.cpp)
target_link_libraries(sar_fuzz_world PUBLIC sar_fuzz_yaml apriltag::apriltag apriltag::apriltag-utils)
sar_fuzz_library(sar_fuzz_checkpoint engine/learning/checkpoint.cpp engine/learning/crc32.cpp
                 engine/learning/mlp.cpp engine/learning/tabular_q.cpp engine/learning/boltzmann.cpp
                 engine/learning/q_learner.cpp engine/learning/replay_buffer.cpp
                 engine/core/atomic_file.cpp engine/core/bounded_read.cpp
                 engine/core/resource_limits.cpp engine/core/unfinished_outputs.cpp
                 engine/experiment/episode_snapshot.cpp)
target_link_libraries(sar_fuzz_checkpoint PUBLIC ZLIB::ZLIB)

foreach(reader config world checkpoint)
  add_executable(${reader}_fuzz ${reader}_fuzz.cpp)
  target_link_libraries(${reader}_fuzz PRIVATE sar_fuzz_${reader})
  target_compile_options(${reader}_fuzz PRIVATE -fsanitize=fuzzer,${SAR_FUZZ_SANITIZERS})
  target_link_options(${reader}_fuzz PRIVATE -fsanitize=fuzzer,${SAR_FUZZ_SANITIZERS})
  sar_warnings(${reader}_fuzz)
endforeach()
