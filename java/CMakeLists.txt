# The Java peers (javax.microedition.m3g + org.openm3g.desktop) built into
# ${PROJECT_BINARY_DIR}/m3g.jar with libm3gjni packed inside, and the demo jar.
find_package(Java 1.8 REQUIRED COMPONENTS Development)
include(UseJava)

# -rawtypes: the public package keeps to the CLDC 1.1 library and Java 1.3
# source idioms (no generics), for VM vendors who compile it with old tools.
set(CMAKE_JAVA_COMPILE_FLAGS --release 8 -Xlint:all -Xlint:-rawtypes -Xlint:-unchecked -encoding UTF-8)

file(GLOB_RECURSE M3G_JAVA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.java)

# Implementation-Version in both jars' manifests (m3g.jar's is the classes
# jar's); the Maven build (pom.xml) writes the same entries.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/MANIFEST.MF.in
               ${CMAKE_CURRENT_BINARY_DIR}/m3g-MANIFEST.MF @ONLY)

# 1. The classes alone.
add_jar(m3g_classes
  SOURCES ${M3G_JAVA_SOURCES}
  MANIFEST ${CMAKE_CURRENT_BINARY_DIR}/m3g-MANIFEST.MF
  OUTPUT_NAME m3g-classes
  OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
get_target_property(_m3g_classes_jar m3g_classes JAR_FILE)

# 2. m3g.jar = the classes + /native/<folder>/libm3gjni.so, so the jar works
#    when copied alone. The folder (linux-x86_64, linux-aarch64, linux-armhf,
#    linux-armel) is read from each library's ELF header (cmake/pack_jar.cmake),
#    matching what org.openm3g.desktop.NativeFolder picks at run time.
#    M3G_JAR_EXTRA_JNI adds cross-built libraries (files, or build folders
#    holding libm3gjni.so; scripts/jar-all.sh builds them) to the same jar.
#    Rebuilt when the classes or any library change.
set(M3G_JAR_EXTRA_JNI "" CACHE STRING
    "Cross-built libm3gjni.so files (or their build folders) to pack into m3g.jar too")
set(_m3g_lib_name ${CMAKE_SHARED_LIBRARY_PREFIX}m3gjni${CMAKE_SHARED_LIBRARY_SUFFIX})
set(_m3g_extra_libs "")
foreach(x IN LISTS M3G_JAR_EXTRA_JNI)
  get_filename_component(x "${x}" ABSOLUTE BASE_DIR ${PROJECT_BINARY_DIR})
  if(IS_DIRECTORY "${x}")
    set(x "${x}/${_m3g_lib_name}")
  endif()
  if(NOT EXISTS "${x}")
    message(FATAL_ERROR "M3G_JAR_EXTRA_JNI: ${x} does not exist (build the cross "
                        "library first, e.g. scripts/jar-all.sh)")
  endif()
  list(APPEND _m3g_extra_libs "${x}")
endforeach()
# The staged tree is kept: pom.xml packs the same native/ folder.
set(M3G_JAR_STAGE ${CMAKE_CURRENT_BINARY_DIR}/native-stage)
set(M3G_JAR ${PROJECT_BINARY_DIR}/m3g.jar)
set(_m3g_pack_libs "$<TARGET_FILE:m3gjni>" ${_m3g_extra_libs})
list(JOIN _m3g_pack_libs "|" _m3g_pack_libs)
add_custom_command(
  OUTPUT ${M3G_JAR}
  COMMAND ${CMAKE_COMMAND} -DCLASSES_JAR=${_m3g_classes_jar} -DOUT=${M3G_JAR}
          -DJAR_TOOL=${Java_JAR_EXECUTABLE} -DSTAGE=${M3G_JAR_STAGE}
          -DLIBS=${_m3g_pack_libs} -DLIB_NAME=${_m3g_lib_name}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/pack_jar.cmake
  DEPENDS m3g_classes ${_m3g_classes_jar} m3gjni ${_m3g_extra_libs}
          ${CMAKE_CURRENT_SOURCE_DIR}/cmake/pack_jar.cmake
          ${CMAKE_CURRENT_SOURCE_DIR}/cmake/native_folder.cmake
  COMMENT "Packing libm3gjni into m3g.jar"
  VERBATIM)
add_custom_target(m3g_jar ALL DEPENDS ${M3G_JAR})
set_target_properties(m3g_jar PROPERTIES JAR_FILE ${M3G_JAR})
set(M3G_JAR ${M3G_JAR} PARENT_SCOPE)
set(M3G_JAR_STAGE ${M3G_JAR_STAGE} PARENT_SCOPE)

# 3. The demo: java -jar m3g-demo.jar (finds m3g.jar beside it through its manifest).
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/demo/MANIFEST.MF.in
               ${CMAKE_CURRENT_BINARY_DIR}/demo-MANIFEST.MF @ONLY)
add_jar(m3g_demo
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/demo/AnimationDemo.java
          ${CMAKE_CURRENT_SOURCE_DIR}/demo/RenderDemo.java
  INCLUDE_JARS m3g_classes
  MANIFEST ${CMAKE_CURRENT_BINARY_DIR}/demo-MANIFEST.MF
  OUTPUT_NAME m3g-demo
  OUTPUT_DIR ${PROJECT_BINARY_DIR})
add_dependencies(m3g_demo m3g_jar)
