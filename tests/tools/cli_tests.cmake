# The tools' shared command line and m3g-render's and m3g-info's own
# features, without glTF (included by CMakeLists.txt, whose tool_test and
# paths it uses). Expected values: the version from the project's version
# (read from include/m3g/m3g_version.h by the top CMakeLists), section sizes
# of simple.m3g from its bytes (section 0: compression 0, total length 0x30,
# 0x23 bytes of objects), class counts as tests/c/test_loader.cpp has them.

add_executable(make_scene make_scene.c)
target_link_libraries(make_scene PRIVATE m3g_static)

set(_simple ${_m3g}/simple.m3g)
set(_animated ${_m3g}/test.m3g)
string(REPLACE "." "\\." _version_re "${PROJECT_VERSION}")

# ---- every tool: --help, --version, a bad option, a missing file ----------
foreach(tool info convert render)
  set(exe ${_${tool}})
  set(name m3g-${tool})
  tool_test(NAME tool_${tool}_help CMD ${exe} --help RC 0
    OUT "^usage: ${name} " "--help" "--version" "exit status: 0 done, 1 bad input")
  tool_test(NAME tool_${tool}_help_short CMD ${exe} -h RC 0 OUT "^usage: ${name} ")
  tool_test(NAME tool_${tool}_version CMD ${exe} --version RC 0
    OUT "^${name} \\(openm3g\\) ${_version_re}\n$")
  tool_test(NAME tool_${tool}_unknown_option CMD ${exe} --bogus ${_simple} RC 2
    ERR "^${name}: unknown option --bogus\nTry '${name} --help'\\.\n$")
  tool_test(NAME tool_${tool}_unknown_short_option CMD ${exe} -Q ${_simple} RC 2
    ERR "^${name}: unknown option -Q\n")
endforeach()
tool_test(NAME tool_info_missing_file CMD ${_info} ${_work}/none.m3g RC 1 NEEDS tool_work
  ERR "^m3g-info: .*none\\.m3g: .*none\\.m3g.*no such file")
tool_test(NAME tool_convert_missing_file NEEDS tool_work
  CMD ${_convert} ${_work}/none.m3g ${_work}/none_out.m3g RC 1
  ERR "^m3g-convert: cannot load .*none\\.m3g: .*no such file" NO_FILES ${_work}/none_out.m3g)
tool_test(NAME tool_render_missing_file NEEDS tool_work
  CMD ${_render} ${_work}/none.m3g ${_work}/none.png RC 1
  ERR "^m3g-render: .*none\\.m3g: .*no such file" NO_FILES ${_work}/none.png)

# ---- m3g-info ---------------------------------------------------------------
tool_test(NAME tool_info_no_file CMD ${_info} RC 2 ERR "^m3g-info: no file given\n")
tool_test(NAME tool_info_text CMD ${_info} ${_simple} RC 0
  OUT "section 0: raw, 48 bytes stored, 35 bytes of objects\n" "simple\\.m3g: 1 root object\n"
      "objects: 12\n" "  VertexArray +2\n" "  World +1\n")
# one failed file among good ones: status 1, the others still shown
tool_test(NAME tool_info_some_fail NEEDS tool_work
  CMD ${_info} ${_simple} ${_work}/none.m3g ${_m3g}/m3x_quad.m3g RC 1
  OUT "simple\\.m3g: 1 root object" "m3x_quad\\.m3g: 1 root object" ERR "none\\.m3g")
tool_test(NAME tool_info_json CMD ${_info} --json ${_simple} RC 0
  JSON "0 format=m3g" "0 sections 0 compression=raw" "0 sections 0 stored_bytes=48"
       "0 sections 0 object_bytes=35" "0 roots 0 class=World" "0 objects=12"
       "0 classes VertexArray=2" "0 classes World=1" "0 classes Mesh=1")
# every file in one array; a failed one is {file, error}
tool_test(NAME tool_info_json_error NEEDS tool_work
  CMD ${_info} -j ${_work}/none.m3g ${_m3g}/m3x_quad.m3g RC 1
  JSON "0 file=${_work}/none.m3g" "1 roots 0 class=VertexArray" "1 objects=1"
  OUT "\"error\": \".*no such file" ERR "none\\.m3g")
# an animated file: controllers, tracks and sequences as members
tool_test(NAME tool_info_json_animated CMD ${_info} --json ${_animated} RC 0
  JSON "0 classes AnimationController=23" "0 classes KeyframeSequence=23"
       "0 classes AnimationTrack=23"
  OUT "\"interpolation\": \"[A-Z]+\"" "\"valid_range\": " "\"weight\": ")

# ---- m3g-render: the command line --------------------------------------------
tool_test(NAME tool_render_time_not_a_number CMD ${_render} --time abc ${_simple} x.png RC 2
  ERR "^m3g-render: --time: \"abc\" is not a whole number\nTry 'm3g-render --help'\\.\n$")
tool_test(NAME tool_render_time_float CMD ${_render} --time 1e99 ${_simple} x.png RC 2
  ERR "--time: \"1e99\" is not a whole number")
tool_test(NAME tool_render_time_trailing CMD ${_render} --time=12ms ${_simple} x.png RC 2
  ERR "--time: \"12ms\" is not a whole number")
tool_test(NAME tool_render_time_too_large CMD ${_render} -t 99999999999 ${_simple} x.png RC 2
  ERR "--time: 99999999999 is outside -2147483648\\.\\.2147483647")
tool_test(NAME tool_render_time_missing_value CMD ${_render} ${_simple} x.png --time RC 2
  ERR "^m3g-render: option --time needs a value\n")
tool_test(NAME tool_render_size_negative CMD ${_render} --size -3x4 ${_simple} x.png RC 2
  ERR "--size: -3x4: the width and height must be 1\\.\\.4096")
tool_test(NAME tool_render_size_zero CMD ${_render} --size 0x4 ${_simple} x.png RC 2
  ERR "--size: 0x4: the width and height must be 1\\.\\.4096")
tool_test(NAME tool_render_size_too_large CMD ${_render} --size 4097x8 ${_simple} x.png RC 2
  ERR "the width and height must be 1\\.\\.4096")
tool_test(NAME tool_render_size_not_a_size CMD ${_render} --size 64 ${_simple} x.png RC 2
  ERR "--size: \"64\" is not a size WIDTHxHEIGHT")
tool_test(NAME tool_render_backend_unknown CMD ${_render} --backend vulkan ${_simple} x.png RC 2
  ERR "--backend: \"vulkan\" is neither osmesa nor egl")
tool_test(NAME tool_render_camera_unknown CMD ${_render} --camera front ${_simple} x.png RC 2
  ERR "--camera: \"front\" is neither active nor auto")
tool_test(NAME tool_render_one_file CMD ${_render} ${_simple} RC 2
  ERR "an input and an output file are needed")
tool_test(NAME tool_render_three_files CMD ${_render} ${_simple} a.png b.png RC 2
  ERR "too many file names")
tool_test(NAME tool_render_unknown_format NEEDS tool_work
  CMD ${_render} ${_simple} ${_work}/out.jpg RC 2
  ERR "out\\.jpg: cannot tell the output format: the name must end in \\.png or \\.gif"
  NO_FILES ${_work}/out.jpg)
tool_test(NAME tool_render_no_extension NEEDS tool_work CMD ${_render} ${_simple} ${_work}/out RC 2
  ERR "cannot tell the output format" NO_FILES ${_work}/out)
tool_test(NAME tool_render_frames_two_parts CMD ${_render} --frames 0:100 ${_simple} x.png RC 2
  ERR "--frames: \"0:100\" is not START:END:STEP")
tool_test(NAME tool_render_frames_four_parts CMD ${_render} --frames 0:1:2:3 ${_simple} x.png RC 2
  ERR "--frames: \"0:1:2:3\" is not START:END:STEP")
tool_test(NAME tool_render_frames_bad_number CMD ${_render} --frames 0:x:10 ${_simple} x.png RC 2
  ERR "--frames END: \"x\" is not a whole number")
tool_test(NAME tool_render_frames_zero_step CMD ${_render} --frames 0:100:0 ${_simple} x.png RC 2
  ERR "--frames STEP: 0 is outside 1\\.\\.2147483647")
tool_test(NAME tool_render_frames_backwards CMD ${_render} --frames 100:0:10 ${_simple} x.png RC 2
  ERR "--frames: END 0 is before START 100")
# (100000 - 0) / 1 + 1 frames
tool_test(NAME tool_render_frames_too_many CMD ${_render} -f 0:100000:1 ${_simple} x.png RC 2
  ERR "--frames: 0:100000:1 makes 100001 frames, more than 10000")
tool_test(NAME tool_render_frames_and_time CMD ${_render} -f 0:10:5 -t 3 ${_simple} x.png RC 2
  ERR "--time and --frames exclude each other")
tool_test(NAME tool_render_no_world CMD ${_render} ${_m3g}/m3x_quad.m3g ${_work}/q.png RC 1
  NEEDS tool_work
  ERR "m3x_quad\\.m3g has no World to render \\(1 root object, none a World\\)"
  NO_FILES ${_work}/q.png)

# ---- m3g-render: frames ---------------------------------------------------------
# 0, 100, 200: three numbered PNGs, and not a fourth
tool_test(NAME tool_render_numbered_pngs NEEDS tool_work
  CMD ${_render} ${_animated} ${_work}/walk.png --frames 0:200:100 --size 32x24 RC 0
  OUT "World at t=0 ms .* 32x24 .*-> .*walk-0000\\.png\n"
      "World at t=100 ms .*-> .*walk-0001\\.png\n" "World at t=200 ms .*-> .*walk-0002\\.png\n"
  FILES ${_work}/walk-0000.png ${_work}/walk-0001.png ${_work}/walk-0002.png
  NO_FILES ${_work}/walk-0003.png ${_work}/walk.png)
# the last time is END when STEP reaches it, and never past it: 0, 70, 140
tool_test(NAME tool_render_frames_stop_at_end NEEDS tool_work
  CMD ${_render} ${_animated} ${_work}/stop.png --frames 0:200:70 --size 8x8 RC 0
  OUT "t=140 ms" NOT_OUT "t=210 ms" NO_FILES ${_work}/stop-0003.png)

# ---- m3g-render: the camera -----------------------------------------------------
tool_test(NAME tool_render_make_scene NEEDS tool_work SETUP tool_cameraless
  CMD $<TARGET_FILE:make_scene> ${_work}/cameraless.m3g RC 0)
tool_test(NAME tool_render_no_camera NEEDS tool_cameraless
  CMD ${_render} ${_work}/cameraless.m3g ${_work}/cameraless.png RC 1
  ERR "^m3g-render: .*cameraless\\.m3g: cannot render the World at t=0 ms: the World has no active camera \\(--camera auto frames"
  NO_FILES ${_work}/cameraless.png)
# The triangle (-1,-1,5) (1,-1,5) (0,1,5): its box [-1,1]^2 at z 5 has r =
# sqrt 2; the camera sits 2r = 2.83 in front of it with a 60-degree view, so
# the box spans 1 / (2.83 tan 30) = 0.612 of the half-height: 39.2 of 64
# pixels a side, and the triangle half of that square, about 768 pixels.
tool_test(NAME tool_render_camera_auto NEEDS tool_cameraless
  CMD ${_render} ${_work}/cameraless.m3g ${_work}/framed.png --camera auto --size 64x64 RC 0
  OUT ", framing camera, " " (7[0-9][0-9]|8[0-3][0-9]) of 4096 pixels differ from the corner"
  FILES ${_work}/framed.png)
# a World with a camera keeps it
tool_test(NAME tool_render_camera_auto_keeps NEEDS tool_work
  CMD ${_render} ${_simple} ${_work}/simple_auto.png --camera auto --size 16x16 RC 0
  NOT_OUT "framing camera")

# ---- m3g-render: GIF --------------------------------------------------------------
include(${PROJECT_SOURCE_DIR}/tools/find_gif.cmake)
if(M3G_TOOLS_WITH_GIF)
  add_executable(check_gif check_gif.c)
  target_link_libraries(check_gif PRIVATE GIF::GIF)
  # 0, 100, ..., 1000: 11 frames of 64x48, each shown 100 ms = 10/100 s
  tool_test(NAME tool_render_gif NEEDS tool_work SETUP tool_gif
    CMD ${_render} ${_animated} ${_work}/anim.gif --frames 0:1000:100 --size 64x48 RC 0
    OUT "t=1000 ms .*-> .*anim\\.gif\n" FILES ${_work}/anim.gif)
  tool_test(NAME tool_render_gif_decodes NEEDS tool_gif
    CMD $<TARGET_FILE:check_gif> ${_work}/anim.gif RC 0
    OUT "^screen 64x48, 11 frames\n" "loop extension: yes\n" "frame 0: 64x48, delay 10\n"
        "frame 10: 64x48, delay 10\n" "frames differing from the first: [1-9][0-9]*\n")
  # one time: a one-frame GIF
  tool_test(NAME tool_render_gif_single NEEDS tool_work SETUP tool_gif1
    CMD ${_render} ${_simple} ${_work}/one.GIF --size 20x10 RC 0)
  tool_test(NAME tool_render_gif_single_decodes NEEDS tool_gif1
    CMD $<TARGET_FILE:check_gif> ${_work}/one.GIF RC 0
    OUT "^screen 20x10, 1 frames\n" "frames differing from the first: 0\n")
  # a short step still gets the shortest delay, 1/100 s
  tool_test(NAME tool_render_gif_short_step NEEDS tool_work SETUP tool_gif_short
    CMD ${_render} ${_animated} ${_work}/short.gif --frames 0:8:4 --size 8x8 RC 0)
  tool_test(NAME tool_render_gif_short_step_decodes NEEDS tool_gif_short
    CMD $<TARGET_FILE:check_gif> ${_work}/short.gif RC 0 OUT "3 frames\n" "frame 2: 8x8, delay 1\n")
  tool_test(NAME tool_render_gif_unwritable NEEDS tool_work
    CMD ${_render} ${_simple} ${_work}/no/such/dir/x.gif RC 1
    ERR "^m3g-render: .*x\\.gif: cannot create the file: ")
else()
  tool_test(NAME tool_render_gif_not_built NEEDS tool_work
    CMD ${_render} ${_simple} ${_work}/x.gif RC 2 ERR "GIF output is not built in")
endif()
tool_test(NAME tool_render_png_unwritable NEEDS tool_work
  CMD ${_render} ${_simple} ${_work}/no/such/dir/x.png RC 1 ERR "^m3g-render: .*x\\.png: ")

# ---- m3g-convert ---------------------------------------------------------------------
tool_test(NAME tool_convert_roundtrip NEEDS tool_work SETUP tool_simple_copy
  CMD ${_convert} ${_simple} ${_work}/simple_copy.m3g --zlib=6 RC 0 FILES ${_work}/simple_copy.m3g)
tool_test(NAME tool_convert_roundtrip_info NEEDS tool_simple_copy
  CMD ${_info} --json ${_work}/simple_copy.m3g RC 0
  JSON "0 sections 1 compression=zlib" "0 objects=12" "0 classes VertexArray=2")
tool_test(NAME tool_convert_not_m3g NEEDS tool_work
  CMD ${_convert} ${_simple} ${_work}/simple.gltf RC 2
  ERR "simple\\.gltf: the output is written as \\.m3g: its name must end in \\.m3g"
  NO_FILES ${_work}/simple.gltf)
tool_test(NAME tool_convert_zlib_level_bad CMD ${_convert} ${_simple} x.m3g --zlib=high RC 2
  ERR "--zlib: \"high\" is not a whole number")
tool_test(NAME tool_convert_zlib_level_range CMD ${_convert} ${_simple} x.m3g --zlib=10 RC 2
  ERR "--zlib: 10 is outside 0\\.\\.9")
tool_test(NAME tool_convert_clip_bad CMD ${_convert} ${_simple} x.m3g --clip two RC 2
  ERR "--clip: \"two\" is not a whole number")
tool_test(NAME tool_convert_clip_range CMD ${_convert} ${_simple} x.m3g --clip -2 RC 2
  ERR "--clip: -2 is outside -1\\.\\.2147483647")
tool_test(NAME tool_convert_clip_missing CMD ${_convert} ${_simple} x.m3g --clip RC 2
  ERR "option --clip needs a value")
tool_test(NAME tool_convert_one_file CMD ${_convert} ${_simple} RC 2
  ERR "an input and an output file are needed")
tool_test(NAME tool_convert_unwritable NEEDS tool_work
  CMD ${_convert} ${_simple} ${_work}/no/such/dir/x.m3g RC 1 ERR "^m3g-convert: cannot write ")

# a long option given a value it does not take; an abbreviation
tool_test(NAME tool_info_flag_with_value CMD ${_info} --json=yes ${_simple} RC 2
  ERR "^m3g-info: option --json takes no value\n")
tool_test(NAME tool_info_abbreviated CMD ${_info} --js ${_simple} RC 0 JSON "0 objects=12")
if(M3G_TOOLS_WITH_GIF)
  # a failed render leaves no GIF cut short
  tool_test(NAME tool_render_gif_failed_removed NEEDS tool_cameraless
    CMD ${_render} ${_work}/cameraless.m3g ${_work}/cameraless.gif --frames 0:20:10 RC 1
    ERR "the World has no active camera" NO_FILES ${_work}/cameraless.gif)
endif()
