# C-level tests of the core (one GoogleTest executable per spec class).
# find_package(GTest) and include(GoogleTest) are done by tests/CMakeLists.txt.

file(GLOB M3G_C_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# A feature left out (M3G_WITH_*=OFF, CMakeLists.txt) drops the tests that
# need it and builds the test of its stub (test_<feature>_absent.cpp), which
# only such a build has.
set(_needs_LOADER "test_(loader|writer|render_files|deep_graph|gltf_[a-z]+)")
set(_needs_PNG "test_(loader|writer|render_files|deep_graph|gltf_[a-z]+)")
set(_needs_WRITER "test_(writer|deep_graph)")
set(_needs_RENDER "test_(graphics3d|gl_state|pixel_targets|render_files|backend_loading|egl_target|deep_graph)")
set(_needs_GLTF "test_gltf_[a-z]+")
foreach(f LOADER PNG WRITER RENDER GLTF)
  string(TOLOWER ${f} _f)
  list(FILTER M3G_C_TEST_SOURCES EXCLUDE REGEX "test_${_f}_absent[.]cpp$")
  if(NOT M3G_WITH_${f})
    list(FILTER M3G_C_TEST_SOURCES EXCLUDE REGEX "/${_needs_${f}}[.]cpp$")
    # PNG's stub is the loader's PNG path: nothing to test without a loader
    if(NOT (f STREQUAL "PNG" AND NOT M3G_WITH_LOADER))
      list(APPEND M3G_C_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_${_f}_absent.cpp)
    endif()
  endif()
endforeach()
set(M3G_C_TESTS)
foreach(src ${M3G_C_TEST_SOURCES})
  get_filename_component(t ${src} NAME_WE)
  list(APPEND M3G_C_TESTS ${t})
endforeach()

foreach(t ${M3G_C_TESTS})
  add_executable(${t} ${t}.cpp)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${t} PRIVATE M3G_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data")
  target_link_libraries(${t} PRIVATE m3g_static GTest::gtest_main)
  # Each test case runs in its own process (ctest), so a crash in one case
  # does not hide the others.
  if(M3G_SANITIZE AND t MATCHES "^test_(graphics3d|gl_state|pixel_targets|render_files|backend_loading|deep_graph|egl_target|world_framing)$")
    # The tests that render: Mesa's OSMesa and EGL drivers leak per context
    # (and are unloaded before LeakSanitizer reports, so no suppression can
    # name them). Our own blocks are still checked: every test's counting
    # allocator must be back to zero (m3g_test_util.h), and ASan's other
    # checks stay on.
    gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "c"
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  else()
    gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "c")
  endif()
endforeach()

# test_gl_state reads the emitter's GL call counters (native/render/gl_counters.h,
# an internal header: the static library has the function, libm3g.so hides it).
if(TARGET test_gl_state)
  target_include_directories(test_gl_state PRIVATE ${PROJECT_SOURCE_DIR}/native/render)
endif()

# test_backend_loading reads the NEEDED entries of the libraries the build
# made: their paths, and they must be built first.
if(TARGET test_backend_loading)
  target_compile_definitions(test_backend_loading PRIVATE M3G_LIBRARY_FILE="$<TARGET_FILE:m3g>")
  add_dependencies(test_backend_loading m3g)
  if(TARGET m3gjni)
    target_compile_definitions(test_backend_loading
                               PRIVATE M3G_JNI_LIBRARY_FILE="$<TARGET_FILE:m3gjni>")
    add_dependencies(test_backend_loading m3gjni)
  endif()
endif()

# test_version compares the run-time version with the one CMake read (the
# project's and the shared library's soname).
target_compile_definitions(test_version PRIVATE M3G_PROJECT_VERSION="${PROJECT_VERSION}"
                           M3G_SONAME_FILE="$<TARGET_SONAME_FILE_NAME:m3g>")
