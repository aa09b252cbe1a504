# C-level tests of the core (one GoogleTest executable per spec class).
# find_package(GTest) and include(GoogleTest) are done by tests/CMakeLists.txt.

set(M3G_C_TESTS
  test_object3d
  test_transform
  test_transformable
  test_node_group
  test_keyframe_sequence
  test_animation)

foreach(t ${M3G_C_TESTS})
  add_executable(${t} ${t}.cpp)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${t} PRIVATE m3g_static GTest::gtest_main)
  # Each test case runs in its own process (ctest), so a crash in one case
  # does not hide the others.
  gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "c")
endforeach()
