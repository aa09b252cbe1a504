# cmake -DBUILD=<build dir> -DPREFIX=<dir> -P install_prefix.cmake
# A fresh `cmake --install BUILD --prefix PREFIX`, then the files a consumer
# looks for must be there.
cmake_minimum_required(VERSION 3.16)
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed:\n${out}")
endif()
foreach(f include/m3g/m3g.h include/m3g/m3g_version.h lib/libm3g.a lib/libm3g.so
          lib/cmake/m3g/m3gConfig.cmake lib/cmake/m3g/m3gConfigVersion.cmake
          lib/cmake/m3g/m3gTargets.cmake lib/pkgconfig/m3g.pc lib/pkgconfig/m3g-static.pc)
  if(NOT EXISTS ${PREFIX}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
