# `mvn -q -B install` of pom.xml into a local repository of its own (never
# ~/.m2, and online: a fresh machine has no plugins cached, so no -o), then
# the three jars must be installed, the main one with the staged native tree
# and the header's version in its manifest.
# Skipped (output "SKIP: ", the test's SKIP_REGULAR_EXPRESSION) without mvn,
# or when Maven Central cannot be reached.
# -DMVN= -DPOM= -DBUILD_DIR= -DWORK_DIR= -DHEADER= -DJNI_LIB=
cmake_minimum_required(VERSION 3.16)
include(${CMAKE_CURRENT_LIST_DIR}/version_of.cmake)
if(NOT MVN)
  message(STATUS "SKIP: mvn not found")
  return()
endif()
m3g_header_version("${HEADER}" version)
set(repo "${WORK_DIR}/repo")
# Our artifacts go; the downloaded plugins stay, so reruns need no network.
file(REMOVE_RECURSE "${repo}/org/openm3g" "${WORK_DIR}/target")
execute_process(COMMAND ${MVN} -q -B -f ${POM} install -Dmaven.repo.local=${repo}
                        -Dm3g.build.dir=${BUILD_DIR} -Dm3g.maven.out=${WORK_DIR}/target
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  if("${out}${err}" MATCHES "UnknownHostException|Could not transfer artifact|Connection refused|Network is unreachable")
    message("${out}${err}")
    message(FATAL_ERROR "SKIP: Maven Central cannot be reached")
  endif()
  message(FATAL_ERROR "mvn install failed (${rc}):\n${out}\n${err}")
endif()
set(dir "${repo}/org/openm3g/m3g/${version}")
foreach(c "" "-sources" "-javadoc")
  if(NOT EXISTS "${dir}/m3g-${version}${c}.jar")
    file(GLOB have "${dir}/*")
    message(FATAL_ERROR "not installed: m3g-${version}${c}.jar (have: ${have})")
  endif()
endforeach()
m3g_manifest_version("${dir}/m3g-${version}.jar" "${WORK_DIR}/manifest" got)
if(NOT got STREQUAL version)
  message(FATAL_ERROR "m3g-${version}.jar: Implementation-Version \"${got}\"")
endif()
# The jar carries the same native tree as the CMake-built m3g.jar, and the
# javadoc jar documents the public package.
file(REMOVE_RECURSE "${WORK_DIR}/x")
file(MAKE_DIRECTORY "${WORK_DIR}/x")
execute_process(COMMAND ${CMAKE_COMMAND} -E tar xf "${dir}/m3g-${version}.jar"
                WORKING_DIRECTORY "${WORK_DIR}/x")
get_filename_component(name "${JNI_LIB}" NAME)
file(GLOB_RECURSE libs "${WORK_DIR}/x/native/*/${name}")
set(found OFF)
foreach(l IN LISTS libs)
  file(SHA256 "${l}" a)
  file(SHA256 "${JNI_LIB}" b)
  if(a STREQUAL b)
    set(found ON)
  endif()
endforeach()
if(NOT found)
  message(FATAL_ERROR "m3g-${version}.jar has no copy of ${JNI_LIB} under native/ (has: ${libs})")
endif()
if(NOT EXISTS "${WORK_DIR}/x/javax/microedition/m3g/World.class")
  message(FATAL_ERROR "m3g-${version}.jar has no javax/microedition/m3g/World.class")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E tar tf "${dir}/m3g-${version}-javadoc.jar"
                OUTPUT_VARIABLE docs)
if(NOT docs MATCHES "javax/microedition/m3g/World.html")
  message(FATAL_ERROR "the javadoc jar has no javax/microedition/m3g/World.html")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E tar tf "${dir}/m3g-${version}-sources.jar"
                OUTPUT_VARIABLE srcs)
if(NOT srcs MATCHES "javax/microedition/m3g/World.java")
  message(FATAL_ERROR "the sources jar has no javax/microedition/m3g/World.java")
endif()
message(STATUS "installed ${dir}: m3g-${version}.jar, -sources.jar, -javadoc.jar")
