# cmake -DREADME=README.md -DAPP=consumer/main.c -DWORK=<dir> -DPREFIX=<installed prefix>
#       [-DARGS=...] -P readme_lines.cmake
# Runs each link line the README documents (the indented lines that start
# with "cc app.c " in its "Using the C library" section) exactly as written,
# in a folder where app.c is tests/packaging/consumer/main.c and pkg-config
# looks in PREFIX; then runs the program. Fails when a line does not build
# or run, or when the README has fewer than the two lines (shared, static).
cmake_minimum_required(VERSION 3.16)
# lists arrive comma-separated (a ";" would not survive add_test)
string(REPLACE "," ";" ARGS "${ARGS}")
string(REPLACE "," ";" CACHE "${CACHE}")
file(STRINGS ${README} lines)
set(found 0)
foreach(line ${lines})
  if(NOT line MATCHES "^    (cc app[.]c [^#]*[^ #])( +#.*)?$")
    continue()
  endif()
  set(cmd "${CMAKE_MATCH_1}")
  math(EXPR found "${found} + 1")
  set(dir ${WORK}/line${found})
  file(REMOVE_RECURSE ${dir})
  file(MAKE_DIRECTORY ${dir})
  configure_file(${APP} ${dir}/app.c COPYONLY)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env PKG_CONFIG_PATH=${PREFIX}/lib/pkgconfig
                          sh -c "${cmd}"
                  WORKING_DIRECTORY ${dir} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "README line failed (${rc}): ${cmd}\n${out}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${PREFIX}/lib ${dir}/a.out ${ARGS}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the program of \"${cmd}\" failed (${rc}):\n${out}")
  endif()
  message(STATUS "${cmd}: ${out}")
endforeach()
if(found LESS 2)
  message(FATAL_ERROR "${README} documents ${found} link line(s) (\"    cc app.c ...\"), not 2")
endif()
