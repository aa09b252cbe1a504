# How outside projects consume the library, checked on what the build made:
# - packaging_install: `cmake --install` into a fresh prefix (the fixture of
#   the next three);
# - packaging_find_package: tests/packaging/consumer finds it with
#   find_package(m3g) (m3gConfig.cmake, the version file, m3g::m3g and
#   m3g::m3g_static with their libraries), builds and runs;
# - packaging_readme_lines: the README's link lines (pkg-config, m3g.pc and
#   m3g-static.pc), run exactly as written;
# - packaging_pkg_config_static: `pkg-config --static --libs m3g` names what
#   Libs.private and Requires.private promise;
# - packaging_fetchcontent: the consumer builds the source tree itself
#   (FetchContent with SOURCE_DIR, i.e. add_subdirectory);
# - exports_m3g / exports_m3gjni: the shared libraries export only the API
#   (m3g_*, under the ABI's version node) and the JNI entry points.
# The consumer runs on the host: not in a cross build (the export checks are).
set(_consumer ${CMAKE_CURRENT_SOURCE_DIR}/consumer)
set(_work ${CMAKE_CURRENT_BINARY_DIR})
set(_prefix ${_work}/prefix)
# What the consumer checks beyond animation and the version: a real file with
# zlib sections and an external PNG (robot.m3g), a zlib write read back, and
# a glTF import (C++).
set(_args "")
if(M3G_WITH_LOADER AND M3G_WITH_PNG)
  list(APPEND _args --load ${PROJECT_SOURCE_DIR}/tests/data/m3g/robot.m3g)
endif()
if(M3G_WITH_WRITER)
  list(APPEND _args --write)
endif()
set(_args_nogltf ${_args})
if(M3G_WITH_GLTF)
  list(APPEND _args --gltf
       ${PROJECT_SOURCE_DIR}/tests/data/gltf/khronos/AnimatedTriangle/AnimatedTriangle.gltf)
endif()
string(REPLACE ";" "," _args_escaped "${_args}")
string(REPLACE ";" "," _args_nogltf "${_args_nogltf}")

# Not in a sanitizer build: a sanitized libm3g needs the sanitizer runtimes
# in every program that links it, and the consumers link as an application
# does. The plain builds (the README command, the smallest set) run these.
if(NOT CMAKE_CROSSCOMPILING AND NOT M3G_SANITIZE)
  add_test(NAME packaging_install
    COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DPREFIX=${_prefix}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/install_prefix.cmake)
  set_tests_properties(packaging_install PROPERTIES FIXTURES_SETUP m3g_prefix)

  add_test(NAME packaging_find_package
    COMMAND ${CMAKE_COMMAND} -DMODE=find_package -DCONSUMER=${_consumer}
            -DWORK=${_work}/find_package -DPREFIX=${_prefix} -DGENERATOR=${CMAKE_GENERATOR}
            -DOBJDUMP=${CMAKE_OBJDUMP} "-DARGS=${_args_escaped}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
  add_test(NAME packaging_readme_lines
    COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
            -DAPP=${_consumer}/main.c -DWORK=${_work}/readme -DPREFIX=${_prefix}
            "-DARGS=${_args_escaped}" -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_lines.cmake)
  add_test(NAME packaging_pkg_config_static
    COMMAND ${CMAKE_COMMAND} -DPREFIX=${_prefix} -DLOADER=${M3G_WITH_LOADER}
            -DPNG=${M3G_WITH_PNG} -DWRITER=${M3G_WITH_WRITER} -DRENDER=${M3G_WITH_RENDER}
            -DGLTF=${M3G_WITH_GLTF}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/pkg_config_static.cmake)
  set_tests_properties(packaging_find_package packaging_readme_lines packaging_pkg_config_static
                       PROPERTIES FIXTURES_REQUIRED m3g_prefix)

  # A second build of the library inside the consumer's: slow the first time
  # (ccache makes it quick after), so without the glTF importer's C++.
  add_test(NAME packaging_fetchcontent
    COMMAND ${CMAKE_COMMAND} -DMODE=fetchcontent -DCONSUMER=${_consumer}
            -DWORK=${_work}/fetchcontent -DM3G_SOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DGENERATOR=${CMAKE_GENERATOR} -DOBJDUMP=${CMAKE_OBJDUMP}
            "-DCACHE=M3G_WITH_GLTF=OFF" "-DARGS=${_args_nogltf}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
  set_tests_properties(packaging_fetchcontent PROPERTIES TIMEOUT 1500)
endif()

if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  add_test(NAME exports_m3g
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DLIB=$<TARGET_FILE:m3g> "-DALLOWED=^m3g_"
            -DVERSION=M3G_${M3G_LIB_ABI_VERSION} -DHEADERS=${PROJECT_SOURCE_DIR}/include/m3g
            "-DREQUIRED=m3g_library_version,m3g_object_unref,m3g_object_animate,m3g_loader_load,m3g_writer_write,m3g_graphics3d_create,m3g_gltf_import"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.cmake)
  if(TARGET m3gjni)
    add_test(NAME exports_m3gjni
      COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DLIB=$<TARGET_FILE:m3gjni>
              "-DALLOWED=^(Java_javax_microedition_m3g_Native_|JNI_OnLoad$|JNI_OnUnload$)"
              "-DREQUIRED=JNI_OnLoad,Java_javax_microedition_m3g_Native_groupCreate"
              -P ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.cmake)
  endif()
endif()
