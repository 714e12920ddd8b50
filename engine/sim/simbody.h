#pragma once
/// The one way engine code includes Simbody: refuses to compile under NDEBUG
/// (docs/architecture.md §14).
///
/// Debian 12's Simbody 3.7 is built without -DNDEBUG, and its headers lay classes out differently
/// with it: a client compiled with NDEBUG crashes in realizeTopology(). CMake's Release flags add
/// -DNDEBUG, so every target that includes this header calls sar_no_ndebug() (-UNDEBUG).
#ifdef NDEBUG
#error "Simbody must not be compiled with NDEBUG here: call sar_no_ndebug(<target>) in CMake"
#endif

#if __cplusplus > 201703L
#error "Simbody's headers do not compile as C++20: list this file in sar_simbody_sources() (CMake)"
#endif

#include <Simbody.h>
