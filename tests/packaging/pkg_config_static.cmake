# cmake -DPREFIX=<installed prefix> -DLOADER=ON|OFF -DPNG=.. -DWRITER=.. -DRENDER=..
#       -DGLTF=.. -P pkg_config_static.cmake
# `pkg-config --static --libs m3g` and `pkg-config --libs m3g-static` must
# name the libraries each feature calls (the loader: zlib and libpng; the
# writer: zlib; the renderer: libdl for dlopen; the glTF importer: tinygltf,
# stb and the C++ runtime; always libm), and `pkg-config --libs m3g` only
# libm3g itself.
cmake_minimum_required(VERSION 3.16)
function(pc out)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env PKG_CONFIG_PATH=${PREFIX}/lib/pkgconfig
                          pkg-config ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE text ERROR_VARIABLE err
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "pkg-config ${ARGN} failed: ${err}")
  endif()
  set(${out} " ${text} " PARENT_SCOPE)
endfunction()
set(expect -lm)
if(LOADER OR WRITER)
  list(APPEND expect -lz)
endif()
if(LOADER AND PNG)
  list(APPEND expect -lpng16)
endif()
if(RENDER)
  list(APPEND expect -ldl)
endif()
if(GLTF)
  list(APPEND expect -ltinygltf -lstb -lstdc++)
endif()
pc(static --static --libs m3g)
pc(static_pc --libs m3g-static)
# plain substring tests: "-lstdc++" is no regular expression
function(expect_in text what label)
  string(FIND "${text}" " ${what} " a)
  string(FIND "${text}" "/${what} " b)
  if(a EQUAL -1 AND b EQUAL -1)
    message(FATAL_ERROR "${label}:${text}has no ${what}")
  endif()
endfunction()
foreach(e -lm3g ${expect})
  expect_in("${static}" "${e}" "pkg-config --static --libs m3g")
endforeach()
foreach(e libm3g.a ${expect})
  expect_in("${static_pc}" "${e}" "pkg-config --libs m3g-static")
endforeach()
pc(shared --libs m3g)
if(NOT shared MATCHES "^ -L[^ ]+ -lm3g $")
  message(FATAL_ERROR "pkg-config --libs m3g:${shared}is not only -L<libdir> -lm3g")
endif()
message(STATUS "m3g --static:${static}; m3g-static:${static_pc}")
