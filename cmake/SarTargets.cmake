# Helpers shared by every sar target.

# Warnings for our own code (not for third-party headers, which are SYSTEM includes).
function(sar_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Wcast-align -Woverloaded-virtual
                                           -Wnull-dereference -Wdouble-promotion)
endfunction()

# Debian 12's Simbody 3.7 is built without -DNDEBUG; its headers change layout under NDEBUG and a
# client compiled with it crashes in realizeTopology() (docs/architecture.md §14). Every target
# whose sources include Simbody headers calls this; engine/sim/simbody.h also refuses to compile
# under NDEBUG.
function(sar_no_ndebug target)
  target_compile_options(${target} PRIVATE -UNDEBUG)
endfunction()

# engine/ must never see OpenGL, EGL, GLFW or ImGui. The guard directory shadows those headers with
# ones that stop the build with #error, so the layering is enforced by the compiler, not by review.
function(sar_forbid_graphics_headers target)
  target_include_directories(${target} BEFORE PRIVATE "${PROJECT_SOURCE_DIR}/cmake/engine_guard")
endfunction()

# Simbody 3.7's headers do not compile as C++20 (its index types' operator== overloads become
# ambiguous with C++20's reversed comparison candidates), so the few translation units that include
# engine/sim/simbody.h compile as C++17. They sit behind a Simbody-free interface (pimpl), and the
# engine headers they include stay C++17-clean. GCC takes the last -std flag, which is this one.
function(sar_simbody_sources)
  set_source_files_properties(${ARGN} PROPERTIES COMPILE_OPTIONS "-std=c++17")
endfunction()

# SAR_SANITIZE: every target of this directory and below compiles and links with ASan + UBSan, and
# any undefined behaviour aborts (scripts/check_sanitizers.sh). Simbody, yaml-cpp, OpenCV and
# apriltag stay uninstrumented shared libraries: ASan still sees their heap through malloc.
function(sar_sanitize_everything)
  set(flags -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_options(${flags})
  add_link_options(${flags})
endfunction()

# Source lists are written out in each CMakeLists.txt. This stops the configuration when a .cpp
# file tracked under one of the directories given (relative to the project) is built by no
# target of the directories below them — a file added and not listed — or when a listed one is
# missing. `exclude` is a regex of project-relative paths that are built elsewhere.
function(sar_check_sources_listed exclude)
  set(built "")
  set(dirs "${PROJECT_SOURCE_DIR}")
  while(dirs)
    list(POP_FRONT dirs dir)
    get_property(subdirs DIRECTORY "${dir}" PROPERTY SUBDIRECTORIES)
    list(APPEND dirs ${subdirs})
    get_property(targets DIRECTORY "${dir}" PROPERTY BUILDSYSTEM_TARGETS)
    foreach(target IN LISTS targets)
      get_target_property(type ${target} TYPE)
      if(type STREQUAL "INTERFACE_LIBRARY")
        continue()
      endif()
      get_target_property(sources ${target} SOURCES)
      get_target_property(source_dir ${target} SOURCE_DIR)
      foreach(source IN LISTS sources)
        get_filename_component(path "${source}" ABSOLUTE BASE_DIR "${source_dir}")
        if(NOT EXISTS "${path}" AND NOT source MATCHES "^\\$<")
          message(FATAL_ERROR "${target} lists ${source}, which does not exist")
        endif()
        list(APPEND built "${path}")
      endforeach()
    endforeach()
  endwhile()
  foreach(top IN LISTS ARGN)
    file(GLOB_RECURSE found RELATIVE "${PROJECT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/${top}/*.cpp")
    foreach(file IN LISTS found)
      if(file MATCHES "${exclude}")
        continue()
      endif()
      if(NOT "${PROJECT_SOURCE_DIR}/${file}" IN_LIST built)
        message(FATAL_ERROR "${file} is built by no target: add it to its directory's source list")
      endif()
    endforeach()
  endforeach()
endfunction()
