# The core, one static library per layer (DESIGN.md's layout): each links
# only the layers below it and sees only their folders' internal headers, so
# an upward #include "..._internal.h" does not compile, and
# tests/layers checks that no layer's objects call up.
#
#   core <- anim <- scene <- render
#                        <- io <- gltf
# (jni, above all, in native/jni.)
#
# libm3g (shared) and libm3g.a are made of all the layers' objects.

# m3g_layer(NAME SOURCES ... [DEPENDS layer ...] [LIBS external ...]): the
# static library m3g_NAME from native/NAME's listed sources, linking the
# layers below and the external libraries it calls (which libm3g then links
# too: the global property M3G_EXTERNAL_LIBS). Its own folder is on the
# include path of the layers that link it (BUILD_INTERFACE only: internal
# headers are not installed).
function(m3g_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;DEPENDS;LIBS" ${ARGN})
  list(TRANSFORM L_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/${name}/)
  add_library(m3g_${name} STATIC ${L_SOURCES})
  target_include_directories(m3g_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${name}>)
  target_include_directories(m3g_${name} PRIVATE ${CGLM_INCLUDE_DIR})
  target_compile_definitions(m3g_${name} PRIVATE CGLM_ALL_UNALIGNED M3G_SHARED_BUILD
    $<$<CONFIG:MinSizeRel>:M3G_OPTIMISE_SIZE>)
  set(below "")
  foreach(d ${L_DEPENDS})
    target_link_libraries(m3g_${name} PUBLIC m3g_${d})
    get_property(b GLOBAL PROPERTY M3G_LAYER_BELOW_${d})
    list(APPEND below ${d} ${b})
  endforeach()
  list(REMOVE_DUPLICATES below)
  # For tests/layers: the layers this one may call.
  set_property(GLOBAL PROPERTY M3G_LAYER_BELOW_${name} "${below}")
  target_link_libraries(m3g_${name} PUBLIC ${L_LIBS})
  set_property(GLOBAL APPEND PROPERTY M3G_EXTERNAL_LIBS ${L_LIBS})
  if(M3G_FUZZ)
    # Coverage feedback from the library itself, not only from the harness;
    # the loader then takes a wrong checksum or TotalFileSize (native/io),
    # which the C tests check is refused: they are not built with it.
    target_compile_options(m3g_${name} PRIVATE -fsanitize=fuzzer-no-link)
    target_compile_definitions(m3g_${name} PRIVATE FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
  endif()
  set_property(GLOBAL APPEND PROPERTY M3G_LAYERS m3g_${name})
  set_property(GLOBAL APPEND PROPERTY M3G_LAYER_NAMES ${name})
endfunction()

if(UNIX)
  set(_m3g_libm m)
endif()
m3g_layer(core SOURCES memory.c object3d.c status.c version.c LIBS ${_m3g_libm})

m3g_layer(anim DEPENDS core SOURCES
  anim_plan.c animate.c animation_controller.c animation_track.c keyframe_sequence.c)

m3g_layer(scene DEPENDS anim SOURCES
  appearance.c background.c camera.c compositing_mode.c deform.c fog.c group.c image2d.c
  index_buffer.c light.c material.c mesh.c morphing_mesh.c node.c pick.c polygon_mode.c
  ray_intersection.c skinned_mesh.c sprite3d.c texture2d.c transform.c transformable.c
  triangle_strip_array.c vertex_array.c vertex_buffer.c world.c)

# The .m3g loader (zlib sections; PNG images through libpng) and writer
# (zlib sections). Each feature left out (M3G_WITH_LOADER, M3G_WITH_PNG,
# M3G_WITH_WRITER = OFF) is replaced by a small stub (*_absent.c) that keeps
# the API and answers every call with a status naming the missing feature,
# so a device links neither the code nor its library. io_options.c holds the
# calls every build has (option defaults, releasing results).
set(_m3g_io_sources io_options.c)
set(_m3g_io_libs "")
if(M3G_WITH_LOADER OR M3G_WITH_WRITER)
  list(APPEND _m3g_io_sources format.c)
  list(APPEND _m3g_io_libs ZLIB::ZLIB)
endif()
if(M3G_WITH_LOADER)
  list(APPEND _m3g_io_sources reader.c load_objects.c references.c loader.c resolver.c)
  if(M3G_WITH_PNG)
    list(APPEND _m3g_io_sources png.c)
    list(APPEND _m3g_io_libs PNG::PNG)
  else()
    list(APPEND _m3g_io_sources png_absent.c)
  endif()
else()
  list(APPEND _m3g_io_sources loader_absent.c)
endif()
if(M3G_WITH_WRITER)
  list(APPEND _m3g_io_sources write_objects.c writer.c)
else()
  list(APPEND _m3g_io_sources writer_absent.c)
endif()
m3g_layer(io DEPENDS scene LIBS ${_m3g_io_libs} SOURCES ${_m3g_io_sources})

# Rendering: the emitter needs the OpenGL ES 1.1 header; the backends need
# OSMesa's (host builds) and EGL's (every build) headers only. Their
# libraries are opened at run time (render/backend_dl.c) and GL is looked up
# by name through their get-proc-address calls, so libm3g and libm3gjni link
# no GL, EGL or OSMesa library and load without them
# (tests/c/test_backend_loading.cpp checks their NEEDED entries).
# M3G_WITH_RENDER=OFF: render_absent.c answers every Graphics3D call.
if(M3G_WITH_RENDER)
  find_path(GLES_INCLUDE_DIR GLES/gl.h REQUIRED)
  set(_m3g_render_sources properties.c backend_dl.c gl_emitter.c gl_state.c graphics3d.c
                            render_queue.c)
  set(_m3g_render_definitions "")
  set(_m3g_render_includes ${GLES_INCLUDE_DIR})
  set(_m3g_render_libs ${CMAKE_DL_LIBS})
  if(M3G_WITH_OSMESA)
    find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
    list(APPEND _m3g_render_sources backend_osmesa.c)
    list(APPEND _m3g_render_definitions M3G_HAVE_OSMESA)
    list(APPEND _m3g_render_includes ${OSMESA_INCLUDE_DIR})
  endif()
  if(M3G_WITH_EGL)
    find_path(EGL_INCLUDE_DIR EGL/egl.h REQUIRED)
    list(APPEND _m3g_render_sources backend_egl.c)
    list(APPEND _m3g_render_definitions M3G_HAVE_EGL)
    list(APPEND _m3g_render_includes ${EGL_INCLUDE_DIR})
  endif()
else()
  set(_m3g_render_sources properties.c render_absent.c)
  set(_m3g_render_definitions "")
  set(_m3g_render_includes "")
  set(_m3g_render_libs "")
endif()
m3g_layer(render DEPENDS scene LIBS ${_m3g_render_libs} SOURCES ${_m3g_render_sources})
target_include_directories(m3g_render PRIVATE ${_m3g_render_includes})
target_compile_definitions(m3g_render PRIVATE ${_m3g_render_definitions})

# glTF 2.0 import (include/m3g/gltf.h): C++17 over tinygltf (Debian's
# libtinygltf, which parses JSON/GLB and decodes nothing we do not ask for)
# and GLM, above scene and io. Without M3G_WITH_GLTF a C stub answers every
# call (M3G_IO, "not built"), so the API is the same in every build.
if(M3G_WITH_GLTF)
  find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
  find_library(TINYGLTF_LIBRARY tinygltf REQUIRED)
  find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
  # stb_image decodes PNG/JPEG texture images (what tinygltf itself uses);
  # we call it so that an image's declared size is checked before decoding.
  find_path(STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)
  find_library(STB_LIBRARY stb REQUIRED)
  m3g_layer(gltf DEPENDS io LIBS ${TINYGLTF_LIBRARY} ${STB_LIBRARY} SOURCES
    gltf_accessor.cpp gltf_animation.cpp gltf_geometry.cpp gltf_import.cpp gltf_material.cpp
    gltf_scene.cpp gltf_skin.cpp gltf_strips.cpp)
  set_target_properties(m3g_gltf PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
                                            CXX_EXTENSIONS OFF CXX_VISIBILITY_PRESET hidden)
  target_include_directories(m3g_gltf PRIVATE ${GLM_INCLUDE_DIR} ${STB_INCLUDE_DIR})
  target_include_directories(m3g_gltf SYSTEM PRIVATE ${TINYGLTF_INCLUDE_DIR})
  target_compile_definitions(m3g_gltf PRIVATE GLM_FORCE_XYZW_ONLY)
else()
  m3g_layer(gltf DEPENDS io SOURCES gltf_absent.c)
endif()
