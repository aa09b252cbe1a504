# m3g.jar as built: its manifest's Implementation-Version is the header's
# version, and it holds the host's libm3gjni (byte for byte) in the folder
# of the host's architecture (x86_64 -> linux-x86_64, aarch64 ->
# linux-aarch64, as org.openm3g.desktop.NativeFolder names them).
# -DM3G_JAR= -DJNI_LIB= -DHEADER= -DWORK_DIR=
cmake_minimum_required(VERSION 3.16)
include(${CMAKE_CURRENT_LIST_DIR}/version_of.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/jar_check.cmake)
m3g_header_version("${HEADER}" want)
m3g_manifest_version("${M3G_JAR}" "${WORK_DIR}/manifest" got)
if(NOT got STREQUAL want)
  message(FATAL_ERROR "m3g.jar: Implementation-Version \"${got}\", header says ${want}")
endif()

m3g_host_folder(folder)
if(folder STREQUAL "")
  message(STATUS "host without a jar folder: not checked")
  return()
endif()
get_filename_component(name "${JNI_LIB}" NAME)
m3g_unpack_jar("${M3G_JAR}" "${WORK_DIR}/x")
m3g_expect_native("${WORK_DIR}/x" ${folder} ${name} "${JNI_LIB}" "")
message(STATUS "m3g.jar: version ${got}, native/${folder}/${name}")
