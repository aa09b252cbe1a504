cmake_minimum_required(VERSION 3.16)
project(m3g VERSION 0.1.0 LANGUAGES C CXX)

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
file(GLOB M3G_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/native/core/*.c
  ${CMAKE_SOURCE_DIR}/native/anim/*.c
  ${CMAKE_SOURCE_DIR}/native/scene/*.c
  ${CMAKE_SOURCE_DIR}/native/io/*.c
  ${CMAKE_SOURCE_DIR}/native/render/*.c)

# The .m3g loader's zlib sections and PNG images.
find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)

# Rendering: the emitter needs the OpenGL ES 1.1 header; the backends need
# OSMesa's (host builds) and EGL's (every build) headers only. Their
# libraries are opened at run time (dlopen, native/render/backend_dl.c) and
# GL is looked up by name through their get-proc-address calls, so libm3g
# and libm3gjni link no GL, EGL or OSMesa library and load without them
# (tests/c/test_backend_loading.cpp checks their NEEDED entries).
find_path(GLES_INCLUDE_DIR GLES/gl.h REQUIRED)
# OSMesa is for hosts; a cross build for a device takes EGL only.
if(CMAKE_CROSSCOMPILING)
  set(_m3g_osmesa_default OFF)
else()
  set(_m3g_osmesa_default ON)
endif()
option(M3G_WITH_OSMESA "Build the OSMesa rendering backend" ${_m3g_osmesa_default})
option(M3G_WITH_EGL "Build the EGL rendering backend" ON)
set(M3G_RENDER_DEFINITIONS "")
set(M3G_RENDER_INCLUDES ${GLES_INCLUDE_DIR})
set(M3G_RENDER_LIBS ${CMAKE_DL_LIBS})
list(REMOVE_ITEM M3G_CORE_SOURCES ${CMAKE_SOURCE_DIR}/native/render/backend_osmesa.c
     ${CMAKE_SOURCE_DIR}/native/render/backend_egl.c)
if(M3G_WITH_OSMESA)
  find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
  list(APPEND M3G_CORE_SOURCES ${CMAKE_SOURCE_DIR}/native/render/backend_osmesa.c)
  list(APPEND M3G_RENDER_DEFINITIONS M3G_HAVE_OSMESA)
  list(APPEND M3G_RENDER_INCLUDES ${OSMESA_INCLUDE_DIR})
endif()
if(M3G_WITH_EGL)
  find_path(EGL_INCLUDE_DIR EGL/egl.h REQUIRED)
  list(APPEND M3G_CORE_SOURCES ${CMAKE_SOURCE_DIR}/native/render/backend_egl.c)
  list(APPEND M3G_RENDER_DEFINITIONS M3G_HAVE_EGL)
  list(APPEND M3G_RENDER_INCLUDES ${EGL_INCLUDE_DIR})
endif()

add_library(m3g_objects OBJECT ${M3G_CORE_SOURCES})
target_include_directories(m3g_objects
  PUBLIC ${CMAKE_SOURCE_DIR}/include
  PRIVATE ${CMAKE_SOURCE_DIR}/native ${CGLM_INCLUDE_DIR} ${ZLIB_INCLUDE_DIRS} ${PNG_INCLUDE_DIRS}
          ${M3G_RENDER_INCLUDES})
target_compile_definitions(m3g_objects PRIVATE CGLM_ALL_UNALIGNED M3G_SHARED_BUILD
                           ${M3G_RENDER_DEFINITIONS})

if(M3G_FUZZ)
  # Coverage feedback from the library itself, not only from the harness;
  # the loader then takes a wrong checksum or TotalFileSize (native/io/loader.c),
  # which the C tests check is refused: they are not built with it.
  if(M3G_BUILD_TESTS)
    message(FATAL_ERROR "M3G_FUZZ=ON builds a loader for fuzzing only; configure it with -DM3G_BUILD_TESTS=OFF")
  endif()
  target_compile_options(m3g_objects PRIVATE -fsanitize=fuzzer-no-link)
  target_compile_definitions(m3g_objects PRIVATE FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
endif()

# glTF import (native/gltf, the only C++): on for hosts, off for small cross builds.
if(CMAKE_CROSSCOMPILING)
  set(_m3g_gltf_default OFF)
else()
  set(_m3g_gltf_default ON)
endif()
option(M3G_WITH_GLTF "Build the glTF 2.0 importer (C++17, tinygltf, GLM)" ${_m3g_gltf_default})
add_subdirectory(native/gltf)

add_library(m3g SHARED $<TARGET_OBJECTS:m3g_objects> $<TARGET_OBJECTS:m3g_gltf>)
add_library(m3g_static STATIC $<TARGET_OBJECTS:m3g_objects> $<TARGET_OBJECTS:m3g_gltf>)
set_target_properties(m3g_static PROPERTIES OUTPUT_NAME m3g)
foreach(t m3g m3g_static)
  target_include_directories(${t} PUBLIC ${CMAKE_SOURCE_DIR}/include)
  target_link_libraries(${t} PUBLIC PNG::PNG ZLIB::ZLIB ${M3G_RENDER_LIBS} ${M3G_GLTF_LIBS})
  if(M3G_WITH_GLTF) # the C++ runtime, also for whoever links the static library
    set_target_properties(${t} PROPERTIES LINKER_LANGUAGE CXX)
  endif()
  if(UNIX)
    target_link_libraries(${t} PUBLIC m)
  endif()
endforeach()
set_target_properties(m3g PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)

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
if(EXISTS ${CMAKE_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()
if(M3G_FUZZ AND EXISTS ${CMAKE_SOURCE_DIR}/tests/fuzz/CMakeLists.txt)
  add_subdirectory(tests/fuzz)
endif()
