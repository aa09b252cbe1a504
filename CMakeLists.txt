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
option(M3G_BUILD_JNI "Build the JNI library and the jar" ON)
option(M3G_BUILD_TESTS "Build the tests" ON)
option(M3G_BUILD_BENCH "Build the benchmarks" ON)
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
  file(COPY ${CGLM_HOST_INCLUDE_DIR}/cglm DESTINATION ${CMAKE_BINARY_DIR}/cglm-include)
  set(CGLM_INCLUDE_DIR ${CMAKE_BINARY_DIR}/cglm-include)
else()
  find_path(CGLM_INCLUDE_DIR cglm/cglm.h REQUIRED)
endif()

# Core library ------------------------------------------------------------
find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)
find_path(GLES_INCLUDE_DIR GLES/gl.h REQUIRED)
# OSMesa is for hosts; a cross build for a device takes EGL only.
if(CMAKE_CROSSCOMPILING)
  set(_m3g_osmesa_default OFF)
else()
  set(_m3g_osmesa_default ON)
endif()
option(M3G_WITH_OSMESA "Build the OSMesa rendering backend" ${_m3g_osmesa_default})
option(M3G_WITH_EGL "Build the EGL rendering backend" ON)

if(M3G_FUZZ AND M3G_BUILD_TESTS)
  message(FATAL_ERROR "M3G_FUZZ=ON builds a loader for fuzzing only; configure it with -DM3G_BUILD_TESTS=OFF")
endif()

# glTF import (native/gltf, the only C++): on for hosts, off for small cross builds.
if(CMAKE_CROSSCOMPILING)
  set(_m3g_gltf_default OFF)
else()
  set(_m3g_gltf_default ON)
endif()
option(M3G_WITH_GLTF "Build the glTF 2.0 importer (C++17, tinygltf, GLM)" ${_m3g_gltf_default})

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
set_target_properties(m3g_static PROPERTIES OUTPUT_NAME m3g)
foreach(t m3g m3g_static)
  target_include_directories(${t} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                         $<INSTALL_INTERFACE:include>)
  # What the layers call outside (zlib, libpng, libdl, libm); not the layer
  # archives themselves: their objects are already in.
  target_link_libraries(${t} PUBLIC ${M3G_EXTERNAL_LIBS})
  if(M3G_WITH_GLTF) # the C++ runtime, also for whoever links the static library
    set_target_properties(${t} PROPERTIES LINKER_LANGUAGE CXX)
  endif()
endforeach()
set_target_properties(m3g PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${M3G_LIB_ABI_VERSION})

install(TARGETS m3g m3g_static LIBRARY DESTINATION lib ARCHIVE DESTINATION lib)
install(DIRECTORY include/m3g DESTINATION include)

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
if(EXISTS ${PROJECT_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()
if(M3G_FUZZ AND EXISTS ${PROJECT_SOURCE_DIR}/tests/fuzz/CMakeLists.txt)
  add_subdirectory(tests/fuzz)
endif()
