# Command-line tools. Each reads .m3g files and glTF 2.0 assets (through the
# importer, include/m3g/gltf.h) by way of tool_input.c.
add_library(m3g_tool_input STATIC tool_input.c)
target_link_libraries(m3g_tool_input PUBLIC m3g_static)
# m3g-info: loads a .m3g file (external references beside it) and prints its
# root objects as a tree with classes, user IDs and per-class counts.
add_executable(m3g-info m3g_info.c)
target_link_libraries(m3g-info PRIVATE m3g_tool_input)
install(TARGETS m3g-info RUNTIME DESTINATION bin)

# m3g-convert: loads a .m3g file (external references beside it) or imports
# a glTF asset and writes it with the writer, zlib-compressed or raw.
add_executable(m3g-convert m3g_convert.c)
target_link_libraries(m3g-convert PRIVATE m3g_tool_input)
install(TARGETS m3g-convert RUNTIME DESTINATION bin)

# m3g-render: loads a .m3g file, animates its World to a time and renders
# it to a PNG with Graphics3D (OSMesa by default, or EGL).
add_executable(m3g-render m3g_render.c)
target_link_libraries(m3g-render PRIVATE m3g_tool_input)
install(TARGETS m3g-render RUNTIME DESTINATION bin)
