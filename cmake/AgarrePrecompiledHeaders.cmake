# Precompiled headers shared by every target of the build (docs/building.md).
#
# Most translation units parse the same heavy third-party headers: the standard library,
# OpenCV (core, imgproc), Eigen and, in the tests, Catch2; parsing them was most of a TU's
# compile time. Shared precompiled headers hold them, each compiled once per build tree:
#   agarre_pch_*        the standard library, OpenCV and Eigen: libraries, plugins, tools,
#                       benchmarks
#   agarre_pch_tests_*  the same and Catch2: the targets under tests/
# agarre_use_precompiled_headers() (called once, after every target exists) makes every C++20
# target reuse one of them.
#
# Why these headers and no others: g++ refuses a precompiled header when a macro it tests is
# defined differently where it is used. These headers test none of the macros that targets
# define (spdlog's SPDLOG_*/FMT_*, Boost's BOOST_*, Bullet's BT_USE_DOUBLE_PRECISION are left
# out on purpose). -Winvalid-pch, an error under AGARRE_WERROR, makes a refused header fail
# the build instead of silently compiling slowly. The headers are named with <...>, so the
# generated cmake_pch.hxx holds no path of the source tree and compiles to the same cache
# entry from any clone (AgarreBuildTools.cmake).
#
# Left out: targets without agarre's warning flags (agarre_set_warnings), targets in a folder
# that changes CMAKE_CXX_FLAGS, targets compiled as C++17 (the Boost.MSM machines, docs/platform-notes.md), and sources
# that define CATCH_CONFIG_MAIN or CATCH_CONFIG_RUNNER (Catch2 must see the macro before its
# header, which the precompiled header would include first).

include_guard(GLOBAL)

if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(agarre_pch_default ON)
else()
  set(agarre_pch_default OFF)
endif()
option(AGARRE_PCH "Share precompiled headers of the standard library, OpenCV, Eigen and Catch2" ${agarre_pch_default})

set(AGARRE_PCH_HEADERS
  <algorithm> <array> <atomic> <chrono> <cmath> <cstddef> <cstdint> <cstdio> <cstdlib> <cstring>
  <deque> <exception> <filesystem> <fstream> <functional> <iomanip> <iostream> <limits> <map>
  <memory> <mutex> <numeric> <optional> <ostream> <random> <set> <sstream> <stdexcept> <string>
  <string_view> <thread> <tuple> <type_traits> <unordered_map> <unordered_set> <utility>
  <variant> <vector>
  <opencv2/core.hpp> <opencv2/imgproc.hpp>
  <Eigen/Core> <Eigen/Dense> <Eigen/Geometry>)

# The host targets: a static library each, of one empty source, whose only product the build
# needs is the precompiled header itself. g++ refuses a header compiled with -fPIC in an
# executable's TU (-fPIE) and the other way round, so there is a host for each:
#   agarre_pch_pic, agarre_pch_pie              libraries and plugins; executables
#   agarre_pch_tests_pic, agarre_pch_tests_pie  the same under tests/, with Catch2
function(agarre_add_pch_host name headers)
  add_library(${name} STATIC ${PROJECT_SOURCE_DIR}/cmake/pch_host.cpp)
  target_link_libraries(${name} PRIVATE opencv_core opencv_imgproc Eigen3::Eigen ${ARGN})
  target_precompile_headers(${name} PRIVATE ${headers})
  if(name MATCHES "_pie$")
    set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE OFF)
    target_compile_options(${name} PRIVATE -fPIE)
  else()
    set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
  # The consumers' warning flags: -Wpedantic changes the predefined macros (g++ defines
  # __cpp_runtime_arrays without it), which g++ checks when it loads the header.
  agarre_set_warnings(${name})
endfunction()

function(agarre_add_pch_hosts)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
  foreach(code pic pie)
    agarre_add_pch_host(agarre_pch_${code} "${AGARRE_PCH_HEADERS}")
    if(AGARRE_BUILD_TESTS)
      agarre_add_pch_host(agarre_pch_tests_${code} "${AGARRE_PCH_HEADERS};<catch2/catch.hpp>" Catch2::Catch2)
    endif()
  endforeach()
endfunction()

# agarre_collect_targets(<out-var> <dir>): every target defined in <dir> and below.
function(agarre_collect_targets out dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    agarre_collect_targets(sub_targets ${sub})
    list(APPEND targets ${sub_targets})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

# agarre_pch_left_out(<out-var> <target>): why a compiled C++ target cannot reuse a shared
# header, or empty.
function(agarre_pch_left_out out target)
  get_target_property(standard ${target} CXX_STANDARD)
  get_target_property(options ${target} COMPILE_OPTIONS)
  get_target_property(target_dir ${target} SOURCE_DIR)
  get_directory_property(dir_flags DIRECTORY ${target_dir} DEFINITION CMAKE_CXX_FLAGS)
  set(why "")
  if(standard AND NOT standard EQUAL 20)
    set(why "C++${standard}")
  elseif(NOT options MATCHES "-Wpedantic")
    # Only targets with agarre's warning flags (agarre_set_warnings), which the hosts have.
    set(why "without agarre's warning flags")
  elseif(NOT dir_flags STREQUAL CMAKE_CXX_FLAGS)
    # ViSP's package adds -fopenmp to its folder's CMAKE_CXX_FLAGS: a header compiled with the
    # top-level flags does not load there.
    set(why "its folder changes CMAKE_CXX_FLAGS")
  endif()
  set(${out} "${why}" PARENT_SCOPE)
endfunction()

function(agarre_use_precompiled_headers)
  if(NOT AGARRE_PCH)
    return()
  endif()
  agarre_collect_targets(targets ${PROJECT_SOURCE_DIR})
  agarre_add_pch_hosts()
  set(left_out "")
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(target MATCHES "^agarre_pch" OR NOT type MATCHES "^(EXECUTABLE|STATIC_LIBRARY|SHARED_LIBRARY|MODULE_LIBRARY|OBJECT_LIBRARY)$")
      continue()
    endif()
    get_target_property(sources ${target} SOURCES)
    set(cxx_sources ${sources})
    list(FILTER cxx_sources INCLUDE REGEX "\\.(cpp|cc|cxx)$")
    if(NOT cxx_sources)
      continue()
    endif()
    agarre_pch_left_out(why ${target})
    if(why)
      list(APPEND left_out "${target} (${why})")
      continue()
    endif()
    get_target_property(target_dir ${target} SOURCE_DIR)
    set(host agarre_pch)
    if(target_dir MATCHES "^${PROJECT_SOURCE_DIR}/tests(/|$)" AND AGARRE_BUILD_TESTS)
      set(host agarre_pch_tests)
    endif()
    if(type STREQUAL "EXECUTABLE")
      string(APPEND host _pie)
    else()
      string(APPEND host _pic)
    endif()
    target_precompile_headers(${target} REUSE_FROM ${host})
    target_compile_options(${target} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-Winvalid-pch>)
    # Catch2's main must define its configuration macro before the header is included.
    foreach(source IN LISTS cxx_sources)
      if(NOT IS_ABSOLUTE ${source})
        set(source ${target_dir}/${source})
      endif()
      if(EXISTS ${source})
        file(STRINGS ${source} catch_config REGEX "^#define CATCH_CONFIG_(MAIN|RUNNER)")
        if(catch_config)
          set_source_files_properties(${source} TARGET_DIRECTORY ${target} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
        endif()
      endif()
    endforeach()
  endforeach()
  list(JOIN left_out ", " left_out_text)
  message(STATUS "agarre: shared precompiled headers in every target but ${left_out_text}")
endfunction()
