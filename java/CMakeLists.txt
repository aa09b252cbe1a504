# The Java peers (javax.microedition.m3g + org.openm3g.desktop) built into
# ${PROJECT_BINARY_DIR}/m3g.jar with libm3gjni packed inside, and the demo jar.
find_package(Java 1.8 REQUIRED COMPONENTS Development)
include(UseJava)

# -rawtypes: the public package keeps to the CLDC 1.1 library and Java 1.3
# source idioms (no generics), for VM vendors who compile it with old tools.
set(CMAKE_JAVA_COMPILE_FLAGS --release 8 -Xlint:all -Xlint:-rawtypes -Xlint:-unchecked -encoding UTF-8)

file(GLOB_RECURSE M3G_JAVA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.java)

# 1. The classes alone.
add_jar(m3g_classes
  SOURCES ${M3G_JAVA_SOURCES}
  OUTPUT_NAME m3g-classes
  OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
get_target_property(_m3g_classes_jar m3g_classes JAR_FILE)

# 2. m3g.jar = the classes + /native/<os>-<arch>/libm3gjni.so, so the jar works
#    when copied alone. Rebuilt when either the classes or the library change.
set(_m3g_stage ${CMAKE_CURRENT_BINARY_DIR}/native-stage)
set(_m3g_lib_name ${CMAKE_SHARED_LIBRARY_PREFIX}m3gjni${CMAKE_SHARED_LIBRARY_SUFFIX})
set(M3G_JAR ${PROJECT_BINARY_DIR}/m3g.jar)
add_custom_command(
  OUTPUT ${M3G_JAR}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${_m3g_stage}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_m3g_stage}/native/${M3G_JNI_PLATFORM}
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:m3gjni>
          ${_m3g_stage}/native/${M3G_JNI_PLATFORM}/${_m3g_lib_name}
  COMMAND ${CMAKE_COMMAND} -E copy ${_m3g_classes_jar} ${M3G_JAR}.tmp
  COMMAND ${Java_JAR_EXECUTABLE} uf ${M3G_JAR}.tmp -C ${_m3g_stage} native
  COMMAND ${CMAKE_COMMAND} -E rename ${M3G_JAR}.tmp ${M3G_JAR}
  DEPENDS m3g_classes ${_m3g_classes_jar} m3gjni
  COMMENT "Packing libm3gjni into m3g.jar"
  VERBATIM)
add_custom_target(m3g_jar ALL DEPENDS ${M3G_JAR})
set_target_properties(m3g_jar PROPERTIES JAR_FILE ${M3G_JAR})
set(M3G_JAR ${M3G_JAR} PARENT_SCOPE)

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
