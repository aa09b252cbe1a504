# JNI glue: libm3gjni, one shared library carrying the static core, placed in
# the top build folder (next to m3g.jar, where the jar looks first).
# Only jni.h/jni_md.h are needed (the library is loaded by a JVM, never linked
# against one). They are architecture-independent on Linux, so a cross build
# takes the host JDK's.
if(CMAKE_CROSSCOMPILING)
  find_path(JAVA_INCLUDE_PATH jni.h PATHS "$ENV{JAVA_HOME}/include" NO_CMAKE_FIND_ROOT_PATH REQUIRED)
  find_path(JAVA_INCLUDE_PATH2 jni_md.h PATHS "${JAVA_INCLUDE_PATH}/linux" NO_CMAKE_FIND_ROOT_PATH
            REQUIRED)
  set(JNI_INCLUDE_DIRS ${JAVA_INCLUDE_PATH} ${JAVA_INCLUDE_PATH2})
else()
  find_package(JNI REQUIRED)
endif()

# One *_jni.c per Java class plus the shared glue.
file(GLOB M3G_JNI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(m3gjni SHARED ${M3G_JNI_SOURCES})

target_include_directories(m3gjni PRIVATE ${JNI_INCLUDE_DIRS} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(m3gjni PRIVATE m3g_static)
set_target_properties(m3gjni PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang" AND NOT APPLE)
  # Export only the JNI entry points (JNIEXPORT, cmake/m3gjni.map); keep the core's symbols
  # private so the .so cannot clash with another libm3g in the process.
  target_link_options(m3gjni PRIVATE "LINKER:--exclude-libs,ALL"
                      "LINKER:--version-script=${PROJECT_SOURCE_DIR}/cmake/m3gjni.map")
  set_property(TARGET m3gjni APPEND PROPERTY LINK_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/m3gjni.map)
  # Catch a missing core symbol at link time, not at System.load (sanitizer
  # runtimes may be left for the executable to provide, so not with them).
  if(NOT M3G_SANITIZE)
    target_link_options(m3gjni PRIVATE "LINKER:--no-undefined")
  endif()
endif()
