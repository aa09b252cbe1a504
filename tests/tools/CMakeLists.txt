# The command-line tools (tools/): each test runs a tool through
# run_tool.cmake and checks its exit status, what it prints, the files it
# writes and (m3g-info --json) the JSON it prints. First the command line
# every tool shares (--help, --version, exit statuses 0 / 1 bad input / 2 bad
# usage, the messages of each error), then m3g-render's frames, GIF and
# camera, m3g-info --json, then the glTF paths. Expected figures are the
# files' own: section sizes read from the bytes, class counts as
# tests/c/test_loader.cpp has them, glTF facts from their JSON by hand (e.g.
# AnimatedTriangle has 1 node, 1 mesh of 3 vertices and one LINEAR rotation of
# 5 keys ending at 1 s; SimpleSkin 3 nodes, 10 vertices, 12 rotation keys).
# Host builds only (a cross build's tools would run under qemu without GL).
if(CMAKE_CROSSCOMPILING)
  return()
endif()

find_package(Python3 COMPONENTS Interpreter QUIET)
set(_m3g ${PROJECT_SOURCE_DIR}/tests/data/m3g)
set(_gltf ${PROJECT_SOURCE_DIR}/tests/data/gltf)
set(_tri ${_gltf}/khronos/AnimatedTriangle/AnimatedTriangle.gltf)
set(_skin ${_gltf}/khronos/SimpleSkin/bevy-embedded/SimpleSkin.gltf)
set(_rigged ${_gltf}/khronos/RiggedSimple/RiggedSimple.gltf)
set(_cube_dir ${_gltf}/khronos/AnimatedMorphCube/glTF)
set(_morph ${_gltf}/khronos/SimpleMorph/glTF/SimpleMorph.gltf)
set(_prims ${_gltf}/khronos/MorphPrimitivesTest/glTF/MorphPrimitivesTest.gltf)
set(_work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(_run ${CMAKE_CURRENT_SOURCE_DIR}/run_tool.cmake)
set(_convert $<TARGET_FILE:m3g-convert>)
set(_info $<TARGET_FILE:m3g-info>)
set(_render $<TARGET_FILE:m3g-render>)

# tool_test(NAME <name> CMD <arg>... RC <n> [OUT <re>...] [ERR <re>...]
#           [NOT_OUT <re>...] [JSON <check>...] [FILES <f>...] [NO_FILES <f>...]
#           [SETUP <fixture>] [NEEDS <fixture>...] [EXTRA <-Dx=y>...])
# (JSON with no check still asks for valid JSON: give it "".)
function(tool_test)
  cmake_parse_arguments(T "" "NAME;RC;SETUP" "CMD;OUT;ERR;NOT_OUT;JSON;FILES;NO_FILES;NEEDS;EXTRA" ${ARGN})
  set(args -DRC=${T_RC})
  if(DEFINED T_JSON OR "JSON" IN_LIST T_KEYWORDS_MISSING_VALUES)
    string(REPLACE ";" "~~" joined "${T_JSON}")
    list(APPEND args "-DJSON=${joined}")
    if(Python3_Interpreter_FOUND)
      list(APPEND args "-DPYTHON=${Python3_EXECUTABLE}")
    endif()
  endif()
  foreach(v CMD OUT ERR NOT_OUT FILES NO_FILES)
    if(T_${v})
      string(REPLACE ";" "~~" joined "${T_${v}}")
      list(APPEND args "-D${v}=${joined}")
    endif()
  endforeach()
  add_test(NAME ${T_NAME} COMMAND ${CMAKE_COMMAND} ${args} ${T_EXTRA} -P ${_run})
  set_tests_properties(${T_NAME} PROPERTIES LABELS "tools" TIMEOUT 120)
  # m3g-render opens Mesa, whose drivers leak per context (see tests/c): under
  # ASan its leaks go unreported, ASan's other checks stay on
  if(M3G_SANITIZE AND T_CMD MATCHES "m3g-render")
    set_tests_properties(${T_NAME} PROPERTIES ENVIRONMENT
                         "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
  if(T_SETUP)
    set_tests_properties(${T_NAME} PROPERTIES FIXTURES_SETUP ${T_SETUP})
  endif()
  if(T_NEEDS)
    set_tests_properties(${T_NAME} PROPERTIES FIXTURES_REQUIRED "${T_NEEDS}")
  endif()
endfunction()

tool_test(NAME tool_workdir CMD ${CMAKE_COMMAND} -E echo ready RC 0 SETUP tool_work
          EXTRA -DMKDIR=${_work})

include(${CMAKE_CURRENT_SOURCE_DIR}/cli_tests.cmake)

if(NOT M3G_WITH_GLTF)
  return()
endif()
add_executable(make_glb make_glb.c)

# m3g-convert: the summary, then the written file through m3g-info
tool_test(NAME tool_gltf_convert_triangle NEEDS tool_work SETUP gltf_tri_m3g
  CMD ${_convert} ${_tri} ${_work}/tri.m3g --raw RC 0
  OUT "nodes 1, meshes 1 \\(1 submeshes\\), vertices 3, keyframes 5 in 1 animation, skin ranges 0\n"
      "largest quantisation error: position [0-9.e+-]+, texcoord [0-9.e+-]+, skin weight"
      "bytes written [1-9][0-9]*\n")
tool_test(NAME tool_gltf_info_converted NEEDS gltf_tri_m3g
  CMD ${_info} ${_work}/tri.m3g RC 0
  OUT "section [0-9]+: raw"
      "World"
      "AnimationController weight 1 speed 1 id=-1"
      "KeyframeSequence SLERP CONSTANT, 5 keys x 4, duration 1000"
      "Mesh id=1")
tool_test(NAME tool_gltf_convert_loop_none_active NEEDS tool_work SETUP gltf_tri_loop
  CMD ${_convert} ${_tri} ${_work}/tri_loop.m3g --loop --clip -1 RC 0
  OUT "keyframes 5 in 1 animation")
tool_test(NAME tool_gltf_info_loop_none_active NEEDS gltf_tri_loop
  CMD ${_info} ${_work}/tri_loop.m3g RC 0
  OUT "section [0-9]+: zlib"
      "AnimationController weight 0 speed 1 id=-1"
      "KeyframeSequence SLERP LOOP, 5 keys x 4, duration 1000")
tool_test(NAME tool_gltf_convert_skin NEEDS tool_work
  CMD ${_convert} ${_skin} ${_work}/skin.m3g RC 0
  OUT "nodes 3, meshes 1 \\([0-9]+ submeshes\\), vertices 10, keyframes 12 in 1 animation, skin ranges [1-9][0-9]*\n"
      "skin weight [0-9.e+-]+\n")
tool_test(NAME tool_gltf_convert_progress NEEDS tool_work
  CMD ${_convert} ${_cube_dir}/AnimatedMorphCube.gltf ${_work}/cube.m3g --progress RC 0
  ERR "m3g-convert: [a-z]+ +[0-9]+% \\([0-9]+/[0-9]+\\)" "100% "
  OUT "vertices 24,")
# small files show no progress unless asked
tool_test(NAME tool_gltf_convert_quiet NEEDS tool_work
  CMD ${_convert} ${_cube_dir}/AnimatedMorphCube.gltf ${_work}/cube2.m3g RC 0
  OUT "vertices 24," NOT_OUT "%")

# m3g-info and m3g-render read glTF directly
tool_test(NAME tool_gltf_info_direct
  CMD ${_info} ${_rigged} RC 0
  OUT "glTF import: nodes 5, meshes 1 " "SkinnedMesh id=[1-5]" "objects: [0-9]+")
tool_test(NAME tool_gltf_info_names
  CMD ${_info} ${_prims} RC 0
  OUT "MorphingMesh" "name=\"mesh\"")
tool_test(NAME tool_gltf_render_direct NEEDS tool_work
  CMD ${_render} ${_morph} ${_work}/morph.png --size 64x64 --time 1000 RC 0
  OUT " [1-9][0-9]* of 4096 pixels differ from the corner")

# GLB by its magic, whatever the name
tool_test(NAME tool_gltf_make_glb NEEDS tool_work SETUP gltf_glb
  CMD $<TARGET_FILE:make_glb> ${_cube_dir}/AnimatedMorphCube.gltf ${_work}/cube.data
      ${_cube_dir}/AnimatedMorphCube.bin RC 0)
tool_test(NAME tool_gltf_info_glb_magic NEEDS gltf_glb
  CMD ${_info} ${_work}/cube.data RC 0
  OUT "glTF import: nodes 1, meshes 1 " "MorphingMesh id=1 name=\"AnimatedMorphCube\"")
tool_test(NAME tool_gltf_render_glb_magic NEEDS gltf_glb
  CMD ${_render} ${_work}/cube.data ${_work}/cube.png --size 64x64 --time 1000 RC 0
  OUT " [1-9][0-9]* of 4096 pixels differ from the corner")

# errors: exit status 1 and the importer's message
tool_test(NAME tool_gltf_make_cut_glb NEEDS tool_work SETUP gltf_cut
  CMD $<TARGET_FILE:make_glb> ${_cube_dir}/AnimatedMorphCube.gltf ${_work}/cut.glb
      ${_cube_dir}/AnimatedMorphCube.bin --cut 3000 RC 0)
tool_test(NAME tool_gltf_error_truncated_glb NEEDS gltf_cut
  CMD ${_convert} ${_work}/cut.glb ${_work}/cut.m3g RC 1
  ERR "m3g-convert: cannot load .*cut.glb: .+ \\(I/O error\\)")
tool_test(NAME tool_gltf_error_bad_json NEEDS tool_work
  CMD ${_convert} ${_work}/bad.gltf ${_work}/bad.m3g RC 1
  ERR "m3g-convert: cannot load .*bad.gltf: .+ \\(I/O error\\)"
  EXTRA "-DWRITE_FILE=${_work}/bad.gltf" "-DWRITE_TEXT={ \"asset\": { \"version\": ")
tool_test(NAME tool_gltf_error_missing_buffer NEEDS tool_work
  CMD ${_info} ${_work}/lonely/SimpleMorph.gltf RC 1
  ERR "simpleMorphGeometry.bin"
  EXTRA -DCOPY_FILE=${_morph} -DCOPY_TO=${_work}/lonely)
tool_test(NAME tool_gltf_error_render_bad NEEDS gltf_cut
  CMD ${_render} ${_work}/cut.glb ${_work}/cut.png RC 1 ERR "cut.glb: .+")
tool_test(NAME tool_gltf_usage_clip_needs_gltf
  CMD ${_convert} ${PROJECT_SOURCE_DIR}/tests/data/m3g/simple.m3g ${_work}/x.m3g --clip 1 RC 2
  ERR "--clip and --loop apply to glTF input only")

# m3g-info --json escapes a name's quotes, backslash, newline and control
# character (RFC 8259) and keeps its UTF-8 (the name as the glTF spells it:
# a"q" \ b<newline><U+0001> é)
tool_test(NAME tool_gltf_info_json_escapes NEEDS tool_work
  CMD ${_info} --json ${_work}/names.gltf RC 0
  JSON "0 format=gltf" "0 gltf nodes=1" "0 gltf meshes=0" "0 roots 0 class=World"
  OUT "\"name\": \"a\\\\\"q\\\\\" \\\\\\\\ b\\\\n\\\\u0001 é\""
  EXTRA -DWRITE_FILE=${_work}/names.gltf
        "-DWRITE_TEXT={\"asset\":{\"version\":\"2.0\"},\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"name\":\"a\\\"q\\\" \\\\ b\\n\\u0001 é\"}]}")
