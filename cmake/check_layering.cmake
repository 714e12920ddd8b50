# The module graph, enforced: cmake -DROOT=<source root> -P cmake/check_layering.cmake
# scans every .h/.cpp under engine/, image/, render/ and app/ for #include "..." of a repo file and
# fails, one line per offending include, when the including module may not depend on the included
# one. A module is a file's directory; it may always include itself. No python: cmake is all the
# build has (tests/CMakeLists.txt runs this as Build.LayeringHolds and Build.LayeringCheckFires).

cmake_minimum_required(VERSION 3.25)

# allow.<module>: the modules <module> may include. The engine is layered bottom-up; image is the
# GL-free PNG library; report draws figures on the CPU, so it sees no GL (render); gui and cli share
# app/common, and gui never reaches into cli.
set(engine_all engine/core engine/config engine/world engine/sim engine/sensors engine/mapping
               engine/learning engine/agents engine/experiment)
set(allow.engine/core)
set(allow.engine/config engine/core)
set(allow.engine/world engine/core engine/config)
set(allow.engine/sim engine/core engine/config engine/world)
set(allow.engine/sensors engine/core engine/config engine/world engine/sim)
set(allow.engine/mapping engine/core engine/config engine/world engine/sensors)
set(allow.engine/learning engine/core engine/config)
set(allow.engine/agents engine/core engine/config engine/world engine/sim engine/sensors
                        engine/mapping engine/learning)
set(allow.engine/experiment ${engine_all})
set(allow.image engine/core)
set(allow.render engine/core engine/config engine/world engine/sensors image)
set(allow.app/report ${engine_all} image)
set(allow.app/common ${engine_all} render image)
set(allow.app/gui app/common ${engine_all} render image)
set(allow.app/cli app/common app/gui app/report ${engine_all} render image)
# app/main.cpp: main() hands over to the CLI.
set(allow.app app/cli)

set(modules ${engine_all} image render app/report app/common app/gui app/cli app)

if(NOT DEFINED ROOT OR NOT IS_DIRECTORY "${ROOT}")
  message(FATAL_ERROR "usage: cmake -DROOT=<source root> -P check_layering.cmake")
endif()

set(sources)
foreach(top engine image render app)
  file(GLOB_RECURSE found RELATIVE "${ROOT}" "${ROOT}/${top}/*.h" "${ROOT}/${top}/*.cpp")
  list(APPEND sources ${found})
endforeach()
list(SORT sources)

# An include names a repo file when its directory is a module (whether or not the file exists:
# the compiler reports missing files) or when the file exists under ROOT (tests/, cmake/, ...,
# which no module may include). Anything else ("foo.h" of a third-party library) is not ours.
set(violations 0)
foreach(source IN LISTS sources)
  get_filename_component(module "${source}" DIRECTORY)
  if(NOT module IN_LIST modules)
    message("${source}:1: ${module} is not a module of the layering table "
            "(cmake/check_layering.cmake)")
    math(EXPR violations "${violations} + 1")
    continue()
  endif()
  file(READ "${ROOT}/${source}" text)
  # Each match starts with the newline before its line, so counting newlines gives line numbers.
  set(rest "\n${text}")
  set(line 0)
  while(TRUE)
    string(REGEX MATCH "\n[ \t]*#[ \t]*include[ \t]*\"([^\"\n]+)\"" match "${rest}")
    if(match STREQUAL "")
      break()
    endif()
    set(included "${CMAKE_MATCH_1}")
    string(FIND "${rest}" "${match}" at)
    string(SUBSTRING "${rest}" 0 ${at} before)
    string(REPLACE "\n" "" before_joined "${before}")
    string(LENGTH "${before}" before_length)
    string(LENGTH "${before_joined}" joined_length)
    math(EXPR line "${line} + ${before_length} - ${joined_length} + 1")
    string(LENGTH "${match}" match_length)
    math(EXPR after "${at} + ${match_length}")
    string(SUBSTRING "${rest}" ${after} -1 rest)

    get_filename_component(included_module "${included}" DIRECTORY)
    if(NOT included_module IN_LIST modules AND NOT EXISTS "${ROOT}/${included}")
      continue()
    endif()
    if(included_module STREQUAL module OR included_module IN_LIST allow.${module})
      continue()
    endif()
    message("${source}:${line}: ${module} must not include ${included} (${included_module})")
    math(EXPR violations "${violations} + 1")
  endwhile()
endforeach()

if(violations GREATER 0)
  message(FATAL_ERROR "${violations} include(s) run against the layering; the allowed "
                      "dependencies are the table at the top of cmake/check_layering.cmake")
endif()
list(LENGTH sources scanned)
message("layering holds: ${scanned} files")
