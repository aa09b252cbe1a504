# Command-line tools. Each reads .m3g files and glTF 2.0 assets (through the
# importer, include/m3g/gltf.h) by way of tool_input.c, and parses its
# command line with tool_options.c (getopt_long, --help, --version, exit
# statuses 0 / 1 bad input / 2 bad usage).
add_library(m3g_tool_common STATIC tool_input.c tool_options.c)
target_link_libraries(m3g_tool_common PUBLIC m3g_static)

# giflib for m3g-render's GIF output (M3G_TOOLS_WITH_GIF, GIF::GIF)
include(${CMAKE_CURRENT_SOURCE_DIR}/find_gif.cmake)
if(M3G_TOOLS_WITH_GIF)
  message(STATUS "m3g-render: GIF output with giflib ${GIF_VERSION}")
else()
  message(STATUS "m3g-render: no GIF output: giflib (Debian libgif-dev) with "
                 "GifQuantizeBuffer not found")
endif()

# m3g-info: loads a .m3g file (external references beside it) and prints its
# root objects as a tree with classes, user IDs and per-class counts, as text
# or JSON.
add_executable(m3g-info m3g_info.c tool_json.c)
target_link_libraries(m3g-info PRIVATE m3g_tool_common)
install(TARGETS m3g-info RUNTIME DESTINATION bin)

# m3g-convert: loads a .m3g file (external references beside it) or imports
# a glTF asset and writes it with the writer, zlib-compressed or raw.
add_executable(m3g-convert m3g_convert.c)
target_link_libraries(m3g-convert PRIVATE m3g_tool_common)
install(TARGETS m3g-convert RUNTIME DESTINATION bin)

# m3g-render: loads a .m3g file, animates its World to a time (or a series
# of them) and renders it to PNGs or a GIF with Graphics3D (OSMesa by
# default, or EGL).
add_executable(m3g-render m3g_render.c)
target_link_libraries(m3g-render PRIVATE m3g_tool_common)
if(M3G_TOOLS_WITH_GIF)
  target_sources(m3g-render PRIVATE tool_gif.c)
  target_link_libraries(m3g-render PRIVATE GIF::GIF)
  target_compile_definitions(m3g-render PRIVATE M3G_TOOLS_WITH_GIF)
endif()
install(TARGETS m3g-render RUNTIME DESTINATION bin)
