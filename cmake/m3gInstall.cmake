# Installs libm3g.so, libm3g.a, the headers, a CMake package (find_package(m3g):
# m3g::m3g shared, m3g::m3g_static with its libraries) and pkg-config files
# (m3g: the shared library, with Libs.private/Requires.private for
# `pkg-config --static`; m3g-static: libm3g.a itself and its libraries).
# Included from the top CMakeLists.txt after the two libraries exist.
include(CMakePackageConfigHelpers)

set(M3G_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/m3g CACHE STRING
    "Where m3gConfig.cmake is installed (relative to the prefix)")
set(M3G_INSTALL_PKGCONFIGDIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig CACHE STRING
    "Where m3g.pc is installed (relative to the prefix)")

install(TARGETS m3g m3g_static EXPORT m3gTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/m3g DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# What linking libm3g.a takes, from the layers' own lists (M3G_EXTERNAL_LIBS):
# imported targets become the packages the config file looks for again and the
# pkg-config modules that name them; library files and plain names become -l.
set(_m3g_find_deps "")
set(_m3g_pc_requires "")
set(_m3g_pc_libs "")
foreach(lib ${M3G_EXTERNAL_LIBS})
  if(lib STREQUAL "ZLIB::ZLIB")
    list(APPEND _m3g_find_deps ZLIB)
    list(APPEND _m3g_pc_requires zlib)
  elseif(lib STREQUAL "PNG::PNG")
    list(APPEND _m3g_find_deps PNG)
    list(APPEND _m3g_pc_requires libpng)
  elseif(TARGET ${lib})
    message(FATAL_ERROR "m3gInstall.cmake: no package known for ${lib}")
  elseif(IS_ABSOLUTE "${lib}")
    get_filename_component(_n "${lib}" NAME_WE)
    string(REGEX REPLACE "^lib" "" _n "${_n}")
    list(APPEND _m3g_pc_libs "-l${_n}")
  else()
    list(APPEND _m3g_pc_libs "-l${lib}")
  endif()
endforeach()
# The C++ runtime of the glTF importer (CMakeLists.txt).
foreach(lib ${M3G_CXX_RUNTIME_LIBS})
  list(APPEND _m3g_pc_libs "-l${lib}")
endforeach()
list(REMOVE_DUPLICATES _m3g_find_deps)
list(REMOVE_DUPLICATES _m3g_pc_libs)
string(REPLACE ";" " " M3G_PC_REQUIRES "${_m3g_pc_requires}")
string(REPLACE ";" " " M3G_PC_LIBS "${_m3g_pc_libs}")
set(M3G_FIND_DEPENDENCIES "${_m3g_find_deps}")

# The features built in, for consumers (the config's M3G_WITH_* variables,
# pkg-config --variable=features m3g).
set(M3G_FEATURES "")
foreach(f LOADER PNG WRITER RENDER EGL OSMESA GLTF)
  if(M3G_WITH_${f})
    string(TOLOWER ${f} _f)
    list(APPEND M3G_FEATURES ${_f})
  endif()
endforeach()
string(REPLACE ";" " " M3G_PC_FEATURES "${M3G_FEATURES}")

install(EXPORT m3gTargets NAMESPACE m3g:: DESTINATION ${M3G_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/m3gConfig.cmake.in
  ${PROJECT_BINARY_DIR}/m3gConfig.cmake INSTALL_DESTINATION ${M3G_INSTALL_CMAKEDIR})
# The ABI changes only with the major version (m3g_version.h).
write_basic_package_version_file(${PROJECT_BINARY_DIR}/m3gConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/m3gConfig.cmake ${PROJECT_BINARY_DIR}/m3gConfigVersion.cmake
  DESTINATION ${M3G_INSTALL_CMAKEDIR})

# pkg-config files find their prefix from their own folder, so an installed
# tree can be moved (or unpacked under another root).
file(RELATIVE_PATH M3G_PC_PREFIX_FROM_PCDIR
     /prefix/${M3G_INSTALL_PKGCONFIGDIR} /prefix)
string(REGEX REPLACE "/$" "" M3G_PC_PREFIX_FROM_PCDIR "${M3G_PC_PREFIX_FROM_PCDIR}")
foreach(pc m3g m3g-static)
  configure_file(${CMAKE_CURRENT_LIST_DIR}/${pc}.pc.in ${PROJECT_BINARY_DIR}/pkgconfig/${pc}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/${pc}.pc DESTINATION ${M3G_INSTALL_PKGCONFIGDIR})
endforeach()
