# Heap footprint per object and per keyframe (counting allocator); its checks
# run as a test, its table is collected by scripts/footprint.sh.
add_executable(heap_footprint heap_footprint.c)
target_link_libraries(heap_footprint PRIVATE m3g_static)
add_test(NAME heap_footprint COMMAND heap_footprint)
