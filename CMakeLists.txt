cmake_minimum_required(VERSION 3.16)
# The version is written once, in include/m3g/m3g_version.h.
file(STRINGS ${CMAKE_CURRENT_LIST_DIR}/include/m3g/m3g_version.h _m3g_version_lines
     REGEX "^#define M3G_LIB_(VERSION_(MAJOR|MINOR|PATCH)|ABI_VERSION) ")
foreach(_l ${_m3g_version_lines})
  string(REGEX MATCH "^#define (M3G_LIB_[A-Z_]+) ([0-9]+)" _m "${_l}")
  set(${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
endforeach()
project(m3g VERSION ${M3G_LIB_VERSION_MAJOR}.${M3G_LIB_VERSION_MINOR}.${M3G_LIB_VERSION_PATCH}
        LANGUAGES C CXX)

# Options ---------------------------------------------------------------
include(CMakeDependentOption)
include(GNUInstallDirs)
# Built inside another project (add_subdirectory, FetchContent): only the
# libraries, unless asked.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(_m3g_top ON)
else()
  set(_m3g_top OFF)
endif()
option(M3G_BUILD_JNI "Build the JNI library and the jar" ${_m3g_top})
option(M3G_BUILD_TESTS "Build the tests" ${_m3g_top})
option(M3G_BUILD_BENCH "Build the benchmarks" ${_m3g_top})
option(M3G_INSTALL "Install the libraries, headers, CMake package and pkg-config files" ${_m3g_top})
option(M3G_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(M3G_FUZZ "Build the libFuzzer targets (clang)" OFF)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 14)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_C_VISIBILITY_PRESET hidden)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra -Wno-unused-parameter)
endif()
if(M3G_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# cglm is used header-only (no libcglm link), with unaligned types so the
# core makes no alignment assumption about heap blocks (ARM, custom allocators).
# cglm's headers are architecture-independent: a cross build takes the host's
# copy, copied into the build tree so that the host's /usr/include (and its
# glibc headers) never lands on the target's include path.
if(CMAKE_CROSSCOMPILING)
  find_path(CGLM_HOST_INCLUDE_DIR cglm/cglm.h NO_CMAKE_FIND_ROOT_PATH REQUIRED)
  file(COPY ${CGLM_HOST_INCLUDE_DIR}/cglm DESTINATION ${PROJECT_BINARY_DIR}/cglm-include)
  set(CGLM_INCLUDE_DIR ${PROJECT_BINARY_DIR}/cglm-include)
else()
  find_path(CGLM_INCLUDE_DIR cglm/cglm.h REQUIRED)
endif()

# Features ------------------------------------------------------------------
# A small device links only what it uses: each feature left out keeps its
# API, answered by a stub with a status that names it (the headers say
# which), and drops its code and its libraries (scripts/footprint.sh
# measures the sets). The animation system and the scene graph are always in.
option(M3G_WITH_LOADER "Build the .m3g loader (zlib)" ON)
cmake_dependent_option(M3G_WITH_PNG "Load PNG images (external references; libpng)" ON
                       "M3G_WITH_LOADER" OFF)
option(M3G_WITH_WRITER "Build the .m3g writer (zlib)" ON)
option(M3G_WITH_RENDER "Build Graphics3D, the renderer" ON)
# OSMesa is for hosts; a cross build for a device takes EGL only.
if(CMAKE_CROSSCOMPILING)
  set(_m3g_host_default OFF)
else()
  set(_m3g_host_default ON)
endif()
cmake_dependent_option(M3G_WITH_OSMESA "Build the OSMesa rendering backend" ${_m3g_host_default}
                       "M3G_WITH_RENDER" OFF)
cmake_dependent_option(M3G_WITH_EGL "Build the EGL rendering backend" ON "M3G_WITH_RENDER" OFF)
# glTF import (native/gltf, the only C++; it reads files with the loader's
# resolver): on for hosts, off for small cross builds.
cmake_dependent_option(M3G_WITH_GLTF "Build the glTF 2.0 importer (C++17, tinygltf, GLM)"
                       ${_m3g_host_default} "M3G_WITH_LOADER" OFF)
# The tools read files: nothing to build without the loader.
cmake_dependent_option(M3G_BUILD_TOOLS "Build the command-line tools" ${_m3g_top}
                       "M3G_WITH_LOADER" OFF)
if(M3G_WITH_LOADER OR M3G_WITH_WRITER)
  find_package(ZLIB REQUIRED)
endif()
if(M3G_WITH_PNG)
  find_package(PNG REQUIRED)
endif()

if(M3G_FUZZ AND M3G_BUILD_TESTS)
  message(FATAL_ERROR "M3G_FUZZ=ON builds a loader for fuzzing only; configure it with -DM3G_BUILD_TESTS=OFF")
endif()

# One static library per layer (native/CMakeLists.txt), then the two
# libraries applications link, made of every layer's objects.
add_subdirectory(native)
get_property(M3G_LAYER_TARGETS GLOBAL PROPERTY M3G_LAYERS)
get_property(M3G_EXTERNAL_LIBS GLOBAL PROPERTY M3G_EXTERNAL_LIBS)
set(_m3g_layer_objects "")
foreach(l ${M3G_LAYER_TARGETS})
  list(APPEND _m3g_layer_objects $<TARGET_OBJECTS:${l}>)
endforeach()
add_library(m3g SHARED ${_m3g_layer_objects})
add_library(m3g_static STATIC ${_m3g_layer_objects})
# The names an installed package gives them (cmake/m3gConfig.cmake.in), also
# for a project that adds this tree with add_subdirectory or FetchContent.
add_library(m3g::m3g ALIAS m3g)
add_library(m3g::m3g_static ALIAS m3g_static)
set_target_properties(m3g_static PROPERTIES OUTPUT_NAME m3g)
foreach(t m3g m3g_static)
  target_include_directories(${t} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(M3G_WITH_GLTF) # the C++ runtime, also for whoever links the static library
    set_target_properties(${t} PROPERTIES LINKER_LANGUAGE CXX)
  endif()
endforeach()
# What the layers call outside (zlib, libpng, libdl, libm, tinygltf); not the
# layer archives themselves: their objects are already in. The shared
# library hides them; whoever links the static one links them too.
target_link_libraries(m3g PRIVATE ${M3G_EXTERNAL_LIBS})
target_link_libraries(m3g_static PUBLIC ${M3G_EXTERNAL_LIBS})
# The glTF importer's C++ runtime, named for an installed m3g::m3g_static:
# a C-only project that imports it links with the C compiler (in this tree
# the C++ objects make CMake link with the C++ compiler by itself).
set(M3G_CXX_RUNTIME_LIBS "")
if(M3G_WITH_GLTF)
  foreach(lib ${CMAKE_CXX_IMPLICIT_LINK_LIBRARIES})
    if(NOT lib IN_LIST CMAKE_C_IMPLICIT_LINK_LIBRARIES)
      list(APPEND M3G_CXX_RUNTIME_LIBS ${lib})
    endif()
  endforeach()
  list(REMOVE_DUPLICATES M3G_CXX_RUNTIME_LIBS)
  foreach(lib ${M3G_CXX_RUNTIME_LIBS})
    target_link_libraries(m3g_static PUBLIC $<INSTALL_INTERFACE:${lib}>)
  endforeach()
endif()
set_target_properties(m3g PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${M3G_LIB_ABI_VERSION})
# Only the m3g_ API leaves the shared library, versioned by the ABI
# (cmake/m3g.map.in; tests/packaging checks the exported symbols).
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang" AND NOT APPLE AND NOT WIN32)
  configure_file(cmake/m3g.map.in ${PROJECT_BINARY_DIR}/m3g.map @ONLY)
  target_link_options(m3g PRIVATE "LINKER:--version-script=${PROJECT_BINARY_DIR}/m3g.map")
  set_property(TARGET m3g APPEND PROPERTY LINK_DEPENDS ${PROJECT_BINARY_DIR}/m3g.map)
  # Every feature set must be complete (a stub per feature left out): a
  # missing symbol fails the link, not the first program that loads it
  # (sanitizer runtimes are left to the executable, so not with them).
  if(NOT M3G_SANITIZE)
    target_link_options(m3g PRIVATE "LINKER:--no-undefined")
  endif()
endif()

if(M3G_INSTALL)
  include(cmake/m3gInstall.cmake)
endif()

# JNI library and jar -------------------------------------------------------
if(M3G_BUILD_JNI)
  # FindJava/FindJNI look at JAVA_HOME; Debian sets none, so take the JDK
  # that owns the javac on PATH.
  if(NOT DEFINED ENV{JAVA_HOME})
    find_program(M3G_JAVAC javac)
    if(M3G_JAVAC)
      get_filename_component(_m3g_jdk "${M3G_JAVAC}" REALPATH)
      get_filename_component(_m3g_jdk "${_m3g_jdk}" DIRECTORY)
      get_filename_component(_m3g_jdk "${_m3g_jdk}" DIRECTORY)
      set(ENV{JAVA_HOME} "${_m3g_jdk}")
    endif()
  endif()
  add_subdirectory(native/jni)
  add_subdirectory(java)
endif()

# Tests and benchmarks ------------------------------------------------------
if(M3G_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(M3G_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Command-line tools (m3g-info, ...) and fuzz targets, once they exist.
if(M3G_BUILD_TOOLS AND EXISTS ${PROJECT_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()
if(M3G_FUZZ AND EXISTS ${PROJECT_SOURCE_DIR}/tests/fuzz/CMakeLists.txt)
  add_subdirectory(tests/fuzz)
endif()
