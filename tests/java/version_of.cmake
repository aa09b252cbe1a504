# m3g_header_version(<header> <out_var>): "MAJOR.MINOR.PATCH" from
# include/m3g/m3g_version.h's M3G_LIB_VERSION_* macros, read here (not from
# the CMake project) so the tests compare against the one written source.
function(m3g_header_version header out_var)
  file(STRINGS "${header}" lines REGEX "^#define M3G_LIB_VERSION_(MAJOR|MINOR|PATCH) ")
  foreach(l IN LISTS lines)
    string(REGEX MATCH "^#define M3G_LIB_VERSION_([A-Z]+) ([0-9]+)" m "${l}")
    set(${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
  endforeach()
  if(NOT DEFINED MAJOR OR NOT DEFINED MINOR OR NOT DEFINED PATCH)
    message(FATAL_ERROR "${header}: no M3G_LIB_VERSION_MAJOR/MINOR/PATCH")
  endif()
  set(${out_var} "${MAJOR}.${MINOR}.${PATCH}" PARENT_SCOPE)
endfunction()

# m3g_manifest_version(<jar> <work_dir> <out_var>): the jar's Implementation-Version.
function(m3g_manifest_version jar work out_var)
  file(REMOVE_RECURSE "${work}")
  file(MAKE_DIRECTORY "${work}")
  execute_process(COMMAND ${CMAKE_COMMAND} -E tar xf "${jar}" META-INF/MANIFEST.MF
                  WORKING_DIRECTORY "${work}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR NOT EXISTS "${work}/META-INF/MANIFEST.MF")
    message(FATAL_ERROR "${jar}: no META-INF/MANIFEST.MF")
  endif()
  file(STRINGS "${work}/META-INF/MANIFEST.MF" v REGEX "^Implementation-Version: ")
  string(REGEX REPLACE "^Implementation-Version: *([^\r]*).*" "\\1" v "${v}")
  set(${out_var} "${v}" PARENT_SCOPE)
endfunction()
