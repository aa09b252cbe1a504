# The layer rules of DESIGN.md, checked on what the build made:
# - layer_calls: no layer's archive calls an m3g_ function that only a layer
#   above it or beside it defines (nm on the static libraries);
# - layer_includes_up: a scene source that includes the renderer's internal
#   header does not compile (the include path of a layer holds only its own
#   folder and the folders below it).
get_property(_names GLOBAL PROPERTY M3G_LAYER_NAMES)
set(_spec "")
foreach(n ${_names})
  get_property(_below GLOBAL PROPERTY M3G_LAYER_BELOW_${n})
  string(REPLACE ";" "," _below "${_below}")
  list(APPEND _spec "${n}=$<TARGET_FILE:m3g_${n}>=${_below}")
endforeach()
add_test(NAME layer_calls
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} "-DLAYERS=${_spec}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)

add_library(layer_probe_up OBJECT EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/scene_includes_render.c)
target_link_libraries(layer_probe_up PRIVATE m3g_scene)
target_include_directories(layer_probe_up PRIVATE ${CGLM_INCLUDE_DIR})
# (--build takes the top of the build tree, also when this project is a part of another)
add_test(NAME layer_includes_up
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target layer_probe_up)
set_tests_properties(layer_includes_up PROPERTIES WILL_FAIL TRUE)
