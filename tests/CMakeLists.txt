# GoogleTest: the installed one natively; for a cross build, Debian's
# googletest sources compiled for the target.
if(CMAKE_CROSSCOMPILING)
  set(M3G_GTEST_SOURCE /usr/src/googletest CACHE PATH "GoogleTest sources for cross builds")
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
  add_subdirectory(${M3G_GTEST_SOURCE} ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
  add_library(GTest::gtest ALIAS gtest)
  add_library(GTest::gtest_main ALIAS gtest_main)
else()
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)
add_subdirectory(c)
add_subdirectory(footprint)
add_subdirectory(layers)
# The command-line tools' glTF paths.
if(EXISTS ${PROJECT_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()
# The Java suite needs a JVM that can load the JNI library: not for a cross build.
if(M3G_BUILD_JNI AND NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(java)
endif()
