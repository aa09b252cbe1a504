# A project outside this tree that uses the library the three ways the README
# offers (tests/packaging runs it against an installed prefix or the source):
#   -DM3G_CONSUMER_MODE=find_package   find_package(m3g) from CMAKE_PREFIX_PATH
#   -DM3G_CONSUMER_MODE=subdirectory   add_subdirectory(M3G_SOURCE_DIR)
#   -DM3G_CONSUMER_MODE=fetchcontent   FetchContent with SOURCE_DIR M3G_SOURCE_DIR
# Builds consumer_shared (m3g::m3g) and consumer_static (m3g::m3g_static).
# C only: the library brings what else it needs (libpng, zlib, the C++
# runtime of its glTF importer).
cmake_minimum_required(VERSION 3.16)
project(m3g_consumer LANGUAGES C)

set(M3G_CONSUMER_MODE find_package CACHE STRING "find_package, subdirectory or fetchcontent")
if(M3G_CONSUMER_MODE STREQUAL "find_package")
  find_package(m3g 0.1 REQUIRED CONFIG)
  # the version file refuses another major version
  find_package(m3g 99 QUIET CONFIG)
  if(m3g_FOUND)
    message(FATAL_ERROR "find_package(m3g 99) accepted version ${m3g_VERSION}")
  endif()
  find_package(m3g 0.1 REQUIRED CONFIG)
elseif(M3G_CONSUMER_MODE STREQUAL "subdirectory")
  add_subdirectory(${M3G_SOURCE_DIR} m3g)
elseif(M3G_CONSUMER_MODE STREQUAL "fetchcontent")
  include(FetchContent)
  FetchContent_Declare(m3g SOURCE_DIR ${M3G_SOURCE_DIR})
  FetchContent_MakeAvailable(m3g)
else()
  message(FATAL_ERROR "unknown M3G_CONSUMER_MODE ${M3G_CONSUMER_MODE}")
endif()
if(NOT TARGET m3g::m3g OR NOT TARGET m3g::m3g_static)
  message(FATAL_ERROR "m3g::m3g and m3g::m3g_static must exist")
endif()

add_executable(consumer_shared main.c)
target_link_libraries(consumer_shared PRIVATE m3g::m3g)
add_executable(consumer_static main.c)
target_link_libraries(consumer_static PRIVATE m3g::m3g_static)
