# pom.xml's project version is include/m3g/m3g_version.h's. -DPOM= -DHEADER=
cmake_minimum_required(VERSION 3.16)
include(${CMAKE_CURRENT_LIST_DIR}/version_of.cmake)
m3g_header_version("${HEADER}" want)
file(READ "${POM}" pom)
# The project's own <version>: the first one after </artifactId> at the top
# level (the pom has no <parent>; plugin versions come later, inside <build>).
string(REGEX MATCH "<artifactId>m3g</artifactId>[ \t\r\n]*<version>([^<]*)</version>" m "${pom}")
if(NOT m)
  message(FATAL_ERROR "${POM}: no <version> after <artifactId>m3g</artifactId>")
endif()
if(NOT CMAKE_MATCH_1 STREQUAL want)
  message(FATAL_ERROR "${POM}: version ${CMAKE_MATCH_1}, m3g_version.h says ${want}")
endif()
message(STATUS "pom.xml version ${want}")
