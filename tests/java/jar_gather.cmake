# java/cmake/pack_jar.cmake gathers cross-built libraries into one jar, each
# in the folder of the ABI its ELF header records. Real ARM and aarch64 ELF
# files stand in for cross-built libm3gjni.so (Debian's cross sysroots;
# readelf -h: arm-linux-gnueabihf "hard-float ABI", arm-linux-gnueabi
# "soft-float ABI"); and the errors: two libraries for one folder, a file
# that is not ELF, a missing file.
# -DPACK= -DCLASSES_JAR= -DJAR_TOOL= -DHOST_LIB= -DWORK_DIR=
cmake_minimum_required(VERSION 3.16)
include(${CMAKE_CURRENT_LIST_DIR}/jar_check.cmake)
set(armhf /usr/arm-linux-gnueabihf/lib/libc.so.6)
set(armel /usr/arm-linux-gnueabi/lib/libc.so.6)
set(arm64 /usr/aarch64-linux-gnu/lib/libc.so.6)
foreach(f ${armhf} ${armel} ${arm64})
  if(NOT EXISTS ${f})
    message(STATUS "no ${f} (cross sysroots not installed): skipped")
    return()
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(pack out libs result_var log_var)
  list(JOIN libs "|" joined)
  execute_process(COMMAND ${CMAKE_COMMAND} -DCLASSES_JAR=${CLASSES_JAR} -DOUT=${out}
                          -DJAR_TOOL=${JAR_TOOL} -DSTAGE=${WORK_DIR}/stage -DLIBS=${joined}
                          -DLIB_NAME=libm3gjni.so -P ${PACK}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  set(${result_var} ${rc} PARENT_SCOPE)
  set(${log_var} "${o}${e}" PARENT_SCOPE)
endfunction()

# The host's library first, then three "cross" ones.
pack(${WORK_DIR}/all.jar "${HOST_LIB};${armhf};${armel};${arm64}" rc log)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "packing failed:\n${log}")
endif()
m3g_unpack_jar("${WORK_DIR}/all.jar" "${WORK_DIR}/x")
m3g_host_folder(host_folder)
set(expect "linux-armhf=${armhf}" "linux-armel=${armel}" "linux-aarch64=${arm64}")
if(host_folder STREQUAL "linux-x86_64")
  list(APPEND expect "${host_folder}=${HOST_LIB}")
endif()
foreach(pair IN LISTS expect)
  string(REPLACE "=" ";" pair "${pair}")
  list(GET pair 0 folder)
  list(GET pair 1 src)
  m3g_expect_native("${WORK_DIR}/x" ${folder} libm3gjni.so "${src}" "${log}")
endforeach()
file(GLOB folders RELATIVE "${WORK_DIR}/x/native" "${WORK_DIR}/x/native/*")
list(LENGTH folders n)
list(LENGTH expect m)
if(NOT n EQUAL m)
  message(FATAL_ERROR "expected ${m} native folders, the jar has ${folders}")
endif()
if(NOT EXISTS "${WORK_DIR}/x/org/openm3g/desktop/NativeFolder.class")
  message(FATAL_ERROR "the gathered jar lost the classes")
endif()

# Errors, each naming its cause.
function(expect_error libs words)
  pack(${WORK_DIR}/bad.jar "${libs}" rc log)
  if(rc EQUAL 0)
    message(FATAL_ERROR "packing ${libs} succeeded; expected an error")
  endif()
  # CMake wraps messages: compare with the whitespace folded.
  string(REGEX REPLACE "[ \t\r\n]+" " " flat "${log}")
  foreach(w IN LISTS words)
    string(FIND "${flat}" "${w}" at)
    if(at LESS 0)
      message(FATAL_ERROR "packing ${libs}: the error does not say \"${w}\":\n${log}")
    endif()
  endforeach()
  if(EXISTS ${WORK_DIR}/bad.jar)
    message(FATAL_ERROR "a failed packing left ${WORK_DIR}/bad.jar")
  endif()
endfunction()
expect_error("${HOST_LIB};${armhf};/usr/arm-linux-gnueabihf/lib/libm.so.6"
             "two libraries for native/linux-armhf;libm.so.6")
expect_error("${HOST_LIB};${PACK}" "not an ELF file;pack_jar.cmake")
expect_error("${HOST_LIB};${WORK_DIR}/none/libm3gjni.so" "no such file")
message(STATUS "gathered: ${folders}")
