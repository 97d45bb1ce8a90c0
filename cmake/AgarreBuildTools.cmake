# The tools that make a build cheap: a compiler cache and a fast linker. Each is used when it
# is installed and the build works the same without it (docs/building.md).
#
#   AGARRE_CCACHE=ON  compile through ccache, configured so that a clone of the repository in
#                     another folder hits the entries an earlier build made: base_dir is the
#                     source root (absolute paths on the command line become relative), the
#                     build folder is not hashed, and debug information names the source root
#                     as "." (-ffile-prefix-map), so an object does not depend on where it was
#                     compiled. CI builds a fresh clone on the machine the session just built on.
#   AGARRE_LINKER=auto  link with mold, else lld, else the compiler's default (ld.bfd);
#                     or name one of mold, lld, gold, bfd, or "default".
#
# The cache folder is ccache's own default (~/.cache/ccache) unless CCACHE_DIR is set; its size
# is bounded by AGARRE_CCACHE_MAXSIZE (ccache trims the oldest entries past it).

option(AGARRE_CCACHE "Compile through ccache when it is installed" OFF)
set(AGARRE_CCACHE_MAXSIZE "6G" CACHE STRING "Size limit of the ccache folder (ccache's max_size)")
set(AGARRE_LINKER "default" CACHE STRING "Linker: auto (mold, lld, then the default), mold, lld, gold, bfd or default")
set_property(CACHE AGARRE_LINKER PROPERTY STRINGS auto mold lld gold bfd default)

if(AGARRE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(AGARRE_CCACHE_PROGRAM ccache)
  if(AGARRE_CCACHE_PROGRAM)
    # Settings as environment variables of the compiler's process: they apply to this build
    # only and leave the user's own ccache configuration alone. The sloppiness lets the
    # precompiled headers be cached (ccache manual, "Precompiled headers"). The inode cache
    # keeps the hash of each file between compilations: without it every hit hashed the
    # 180 MB precompiled header again (about 1.2 s a hit, docs/benchmarks.md).
    set(agarre_launcher ${CMAKE_COMMAND} -E env
      CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
      CCACHE_NOHASHDIR=true
      CCACHE_MAXSIZE=${AGARRE_CCACHE_MAXSIZE}
      CCACHE_INODECACHE=true
      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
      ${AGARRE_CCACHE_PROGRAM})
    set(CMAKE_C_COMPILER_LAUNCHER ${agarre_launcher})
    set(CMAKE_CXX_COMPILER_LAUNCHER ${agarre_launcher})
    message(STATUS "agarre: compiling through ${AGARRE_CCACHE_PROGRAM} (base_dir ${PROJECT_SOURCE_DIR})")
  else()
    message(STATUS "agarre: ccache not found, compiling without a cache")
  endif()
endif()

# Debug information and __FILE__ name the source root ".", wherever the clone is: the same
# object from every folder, which is what lets the cache hit (ccache manual, "Compiling in
# different directories").
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-ffile-prefix-map=${PROJECT_SOURCE_DIR}/=)
endif()

set(agarre_linker "")
if(AGARRE_LINKER STREQUAL "auto")
  foreach(candidate mold lld)
    if(candidate STREQUAL "lld")
      find_program(agarre_linker_program NAMES ld.lld)
    else()
      find_program(agarre_linker_program NAMES ${candidate})
    endif()
    if(agarre_linker_program)
      set(agarre_linker ${candidate})
      break()
    endif()
    unset(agarre_linker_program CACHE)
  endforeach()
elseif(NOT AGARRE_LINKER STREQUAL "default")
  set(agarre_linker ${AGARRE_LINKER})
endif()
if(agarre_linker)
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_LINK_OPTIONS -fuse-ld=${agarre_linker})
  check_cxx_source_compiles("int main() { return 0; }" AGARRE_LINKER_${agarre_linker}_WORKS)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
  if(AGARRE_LINKER_${agarre_linker}_WORKS)
    add_link_options(-fuse-ld=${agarre_linker})
    message(STATUS "agarre: linking with ${agarre_linker}")
  elseif(AGARRE_LINKER STREQUAL "auto")
    message(STATUS "agarre: ${agarre_linker} does not link here, using the default linker")
  else()
    message(FATAL_ERROR "AGARRE_LINKER=${AGARRE_LINKER}: the compiler cannot link with -fuse-ld=${agarre_linker}")
  endif()
endif()
