# JUnit 4 tests of the Java API, run against ${PROJECT_BINARY_DIR}/m3g.jar with
# no java.library.path: the jar must find libm3gjni by itself.
find_package(Java 1.8 REQUIRED COMPONENTS Runtime Development)
include(UseJava)

find_jar(JUNIT4_JAR NAMES junit4 junit PATHS /usr/share/java)
find_jar(HAMCREST_JAR NAMES hamcrest-core hamcrest PATHS /usr/share/java)
if(NOT JUNIT4_JAR OR NOT HAMCREST_JAR)
  message(FATAL_ERROR "JUnit 4 and hamcrest-core are needed for tests/java "
                      "(Debian: apt-get install junit4 libhamcrest-java)")
endif()

set(CMAKE_JAVA_COMPILE_FLAGS --release 8 -Xlint:all -encoding UTF-8)
file(GLOB M3G_JAVA_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/m3gtest/*.java)
get_target_property(_m3g_jar m3g_jar JAR_FILE)

add_jar(m3g_java_tests
  SOURCES ${M3G_JAVA_TEST_SOURCES}
  INCLUDE_JARS m3g_jar ${JUNIT4_JAR} ${HAMCREST_JAR}
  OUTPUT_NAME m3g-java-tests
  OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
get_target_property(_tests_jar m3g_java_tests JAR_FILE)

# resources/ is on the classpath too: LoaderTest loads /m3gtest/res/*.m3g as
# resources (Loader.load(String) falls back to Class.getResourceAsStream).
set(_cp "${_m3g_jar}:${_tests_jar}:${CMAKE_CURRENT_SOURCE_DIR}/resources:${JUNIT4_JAR}:${HAMCREST_JAR}")
# GltfAnimationTest writes its imports to .m3g with the m3g-convert tool (the
# writer) for the round trip: -Dm3g.convert names it.
set(_m3g_convert "")
if(M3G_BUILD_TOOLS AND EXISTS ${PROJECT_SOURCE_DIR}/tools/CMakeLists.txt)
  set(_m3g_convert "$<TARGET_FILE:m3g-convert>")
endif()
# The glTF tests need the importer; GltfAbsentTest checks a build without it.
foreach(src IN LISTS M3G_JAVA_TEST_SOURCES)
  get_filename_component(cls ${src} NAME_WE)
  set(_skip OFF)
  if(cls STREQUAL "GltfAbsentTest")
    if(M3G_WITH_GLTF)
      set(_skip ON)
    endif()
  elseif(cls MATCHES "^Gltf" AND NOT M3G_WITH_GLTF)
    set(_skip ON)
  endif()
  if(cls MATCHES "Test$" AND NOT _skip)
    add_test(NAME java_${cls}
             COMMAND ${CMAKE_COMMAND} -DJAVA=${Java_JAVA_EXECUTABLE} -DCLASSPATH=${_cp}
                     -DCLASS=m3gtest.${cls} -DM3G_CONVERT=${_m3g_convert}
                     -DM3G_API=${CMAKE_CURRENT_SOURCE_DIR}/resources/api.txt -P ${CMAKE_CURRENT_SOURCE_DIR}/run_junit.cmake)
    set_tests_properties(java_${cls} PROPERTIES TIMEOUT 300 LABELS java)
  endif()
endforeach()

# No backend library can be opened (graphics3d.h: the variables name the
# library to open): Graphics3D says which and why.
if(TEST java_Graphics3DMissingLibraryTest)
  set_tests_properties(java_Graphics3DMissingLibraryTest PROPERTIES ENVIRONMENT
    "M3G_EGL_LIBRARY=/nonexistent/libEGL.so.1;M3G_OSMESA_LIBRARY=/nonexistent/libOSMesa.so.8")
endif()

# The jar copied alone into an empty folder must still load its library (from
# the copy packed inside it) and run the demo.
add_test(NAME java_jar_standalone
         COMMAND ${CMAKE_COMMAND}
                 -DJAVA=${Java_JAVA_EXECUTABLE}
                 -DM3G_JAR=${_m3g_jar}
                 -DDEMO_JAR=${PROJECT_BINARY_DIR}/m3g-demo.jar
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/standalone
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/standalone_jar.cmake)
set_tests_properties(java_jar_standalone PROPERTIES TIMEOUT 120 LABELS java)

# The public package uses only the CLDC 1.1 class library.
get_filename_component(_jdk_bin ${Java_JAVAC_EXECUTABLE} DIRECTORY)
add_test(NAME java_cldc_classes
         COMMAND ${CMAKE_COMMAND} -DJAVAP=${_jdk_bin}/javap -DJAR=${_m3g_jar}
                 -DJAR_TOOL=${Java_JAR_EXECUTABLE} -P ${CMAKE_CURRENT_SOURCE_DIR}/cldc_check.cmake)
set_tests_properties(java_cldc_classes PROPERTIES LABELS java)

# Packaging: m3g.jar's native folder and manifest, gathering cross-built
# libraries into one jar, pom.xml's version, the Maven install, and the
# public API's Javadoc completeness.
add_test(NAME java_jar_natives
         COMMAND ${CMAKE_COMMAND} -DM3G_JAR=${_m3g_jar} -DJNI_LIB=$<TARGET_FILE:m3gjni>
                 -DHEADER=${PROJECT_SOURCE_DIR}/include/m3g/m3g_version.h
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/jar_natives
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/jar_natives.cmake)
get_target_property(_m3g_classes_jar m3g_classes JAR_FILE)
add_test(NAME java_jar_gather
         COMMAND ${CMAKE_COMMAND} -DPACK=${PROJECT_SOURCE_DIR}/java/cmake/pack_jar.cmake
                 -DCLASSES_JAR=${_m3g_classes_jar} -DJAR_TOOL=${Java_JAR_EXECUTABLE}
                 -DHOST_LIB=$<TARGET_FILE:m3gjni> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/jar_gather
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/jar_gather.cmake)
add_test(NAME java_pom_version
         COMMAND ${CMAKE_COMMAND} -DPOM=${PROJECT_SOURCE_DIR}/pom.xml
                 -DHEADER=${PROJECT_SOURCE_DIR}/include/m3g/m3g_version.h
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/pom_version.cmake)
find_program(M3G_MVN mvn)
set(_mvn "")
if(M3G_MVN)
  set(_mvn ${M3G_MVN})
endif()
add_test(NAME java_maven_install
         COMMAND ${CMAKE_COMMAND} -DMVN=${_mvn} -DPOM=${PROJECT_SOURCE_DIR}/pom.xml
                 -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/maven
                 -DHEADER=${PROJECT_SOURCE_DIR}/include/m3g/m3g_version.h
                 -DJNI_LIB=$<TARGET_FILE:m3gjni>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/maven_install.cmake)
set_tests_properties(java_maven_install PROPERTIES TIMEOUT 600 SKIP_REGULAR_EXPRESSION "SKIP: ")
add_test(NAME java_javadoc_complete
         COMMAND ${CMAKE_COMMAND} -DJAVADOC=${_jdk_bin}/javadoc -DSRC=${PROJECT_SOURCE_DIR}/java/src
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/javadoc
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/javadoc_complete.cmake)
set_tests_properties(java_jar_natives java_jar_gather java_pom_version java_maven_install
                     java_javadoc_complete PROPERTIES LABELS java)
add_test(NAME java_loader_errors
         COMMAND ${CMAKE_COMMAND} -DJAVA=${Java_JAVA_EXECUTABLE} -DCLASSES_JAR=${_m3g_classes_jar}
                 -DPROBE=${CMAKE_CURRENT_SOURCE_DIR}/probe/LoaderProbe.java
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/loader_errors.cmake)
set_tests_properties(java_loader_errors PROPERTIES LABELS java)
