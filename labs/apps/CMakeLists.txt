# Programs that compose common/ and the labs.

# rasterlab_inspect SCENE.gltf|.glb : what a scene file holds, or one line saying why it is bad.
add_executable(rasterlab_inspect inspect.cpp)
target_link_libraries(rasterlab_inspect PRIVATE rasterlab_common)
target_compile_options(rasterlab_inspect PRIVATE ${RASTERLAB_STRICT_WARNINGS})

# rasterlab_render SCENE -o OUT.png : renders any glTF with the labs of the current build.
add_executable(rasterlab_render render.cpp)
target_link_libraries(rasterlab_render PRIVATE lab08 lab07 lab06 lab05 lab04 lab03 rasterlab_common)  # --aa, depth, shading, textures, shadows
target_compile_options(rasterlab_render PRIVATE ${RASTERLAB_STRICT_WARNINGS})

# rasterlab_bench [--threads N --frames N --warmup N] : times the standard benchmark scene (variant a: Lab 5 depth test).
add_executable(rasterlab_bench bench.cpp)
target_link_libraries(rasterlab_bench PRIVATE lab08 lab07 rasterlab_common)  # (c) Lab 7 textures, (d) Lab 8 shadows (and the labs they use)
target_compile_options(rasterlab_bench PRIVATE ${RASTERLAB_STRICT_WARNINGS})

# rasterlab_view SCENE : the live view in a browser (view/server.cpp). Two programs: the HTTP
# server (cpp-httplib, Debian's libcpp-httplib-dev, and common; it links NO lab, so student code
# never runs in it) and the worker that draws the frames with the labs of the build
# (view/worker.cpp). The page (view/page.html) is compiled into the server.
# Debian builds cpp-httplib as a library with OpenSSL, zlib and brotli support, and its header's
# inline code calls them: on Debian 13 (0.18) the link fails without libcrypto ("DSO missing from
# command line"), so the libraries its .pc lists as Requires.private are linked too.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(RASTERLAB_HTTPLIB QUIET IMPORTED_TARGET cpp-httplib openssl zlib libbrotlienc libbrotlidec)
endif()
if(TARGET PkgConfig::RASTERLAB_HTTPLIB)
  file(READ "${CMAKE_CURRENT_SOURCE_DIR}/view/page.html" RASTERLAB_VIEW_PAGE)
  configure_file(view/page.inc.in "${CMAKE_CURRENT_BINARY_DIR}/view/view_page.inc" @ONLY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/view/page.html")
  add_executable(rasterlab_view view/server.cpp)
  target_include_directories(rasterlab_view PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/view" "${CMAKE_SOURCE_DIR}/labs")
  target_link_libraries(rasterlab_view PRIVATE rasterlab_common PkgConfig::RASTERLAB_HTTPLIB Threads::Threads)
  target_compile_options(rasterlab_view PRIVATE ${RASTERLAB_STRICT_WARNINGS})
  # The worker's code, compiled once; linked with the build's labs (and, for the view's
  # tests, with other variants of one lab: below).
  add_library(rasterlab_view_frame OBJECT view/worker.cpp)
  target_link_libraries(rasterlab_view_frame PRIVATE lab08)
  target_compile_options(rasterlab_view_frame PRIVATE ${RASTERLAB_STRICT_WARNINGS})
  add_executable(rasterlab_view_worker $<TARGET_OBJECTS:rasterlab_view_frame>)
  target_link_libraries(rasterlab_view_worker PRIVATE lab08 lab07 lab06 lab05 lab04 lab03 rasterlab_common)
  set(RASTERLAB_HAVE_VIEW ON)
else()
  message(STATUS "rasterlab: cpp-httplib not found (Debian: libcpp-httplib-dev; ./lab deps installs it): rasterlab_view is not built")
  set(RASTERLAB_HAVE_VIEW OFF)
endif()

# (rasterlab_figures is defined in the top CMakeLists.txt: it links every lab.)

if(RASTERLAB_BUILD_TESTS AND RASTERLAB_COMMON_TESTS)
  set(fx "${CMAKE_SOURCE_DIR}/tests/common/fixtures")
  add_test(NAME common.inspect.fixture COMMAND rasterlab_inspect "${fx}/quad_textured.gltf")
  set_tests_properties(common.inspect.fixture PROPERTIES LABELS common
    PASS_REGULAR_EXPRESSION "meshes: 1 \\(2 triangles, 4 vertices\\)")
  # A bad file: exit status 1 and exactly one line naming the file and the reason.
  # (PASS_REGULAR_EXPRESSION alone would ignore the exit status, so the shell checks both.)
  add_test(NAME common.inspect.bad_input
           COMMAND sh -c "out=$(\"$0\" \"$1\" 2>&1); code=$?; printf '%s\\n' \"$out\"; [ $code -eq 1 ] && [ $(printf '%s\\n' \"$out\" | wc -l) -eq 1 ] && printf '%s' \"$out\" | grep -q '^rasterlab inspect: .*missing_buffer\\.gltf: .*does_not_exist\\.bin$'"
                   $<TARGET_FILE:rasterlab_inspect> "${fx}/external/missing_buffer.gltf")
  set_tests_properties(common.inspect.bad_input PROPERTIES LABELS common)
  add_test(NAME common.inspect.write_benchmark
           COMMAND rasterlab_inspect --write-benchmark "${CMAKE_CURRENT_BINARY_DIR}/benchmark.glb")
  set_tests_properties(common.inspect.write_benchmark PROPERTIES LABELS common PASS_REGULAR_EXPRESSION "^wrote ")

  # The apps run end to end (no timing is asserted: that is ./lab bench's job).
  # rasterlab_bench exits 3 unless the fragment count is llvmpipe's 1,742,576.
  add_test(NAME apps.bench.smoke COMMAND rasterlab_bench --frames 1 --warmup 0)
  # Variants (b) Blinn-Phong, (c) trilinear checker, (d) 2048^2 shadow map, (e) = (c) with 4x MSAA:
  # one frame each; exit 3 on a fragment count other than llvmpipe's (the picture checks are tools/bench.py's).
  foreach(v b c d e)
    add_test(NAME apps.bench.smoke_${v} COMMAND rasterlab_bench --variant ${v} --frames 1 --warmup 0)
    set_tests_properties(apps.bench.smoke_${v} PROPERTIES LABELS apps)
  endforeach()
  add_test(NAME apps.render.benchmark
           COMMAND rasterlab_render --scene benchmark --width 320 --height 180 --shadow-res 256 -o "${CMAKE_CURRENT_BINARY_DIR}/bench.png")
  add_test(NAME apps.render.bad_option
           COMMAND sh -c "\"$0\" --scene benchmark --width -3 -o x.png; [ $? -eq 2 ]" $<TARGET_FILE:rasterlab_render>)
  add_test(NAME apps.render.missing_file
           COMMAND sh -c "\"$0\" /nonexistent/scene.glb -o x.png 2>&1 | grep -q '/nonexistent/scene.glb'; [ $? -eq 0 ] && ! \"$0\" /nonexistent/scene.glb -o x.png 2>/dev/null"
                   $<TARGET_FILE:rasterlab_render>)
  # --aa: every method of Lab 4's table renders (the plan's sample buffer: aa_explain_* below);
  # an unknown method is a bad option (exit 2, one line naming --aa).
  foreach(aa none ssaa4 ssaa16 ssaa-rgss4 msaa4 fxaa taa8)
    add_test(NAME apps.render.aa_${aa}
             COMMAND rasterlab_render --scene benchmark --width 160 --height 90 --shadow-res 256 --aa ${aa}
                     -o "${CMAKE_CURRENT_BINARY_DIR}/bench_${aa}.png")
    set_tests_properties(apps.render.aa_${aa} PROPERTIES LABELS apps)
  endforeach()
  add_test(NAME apps.render.aa_bad_method
           COMMAND sh -c "out=$(\"$0\" --scene benchmark --aa msaa64 -o x.png 2>&1); code=$?; printf '%s\\n' \"$out\"; [ $code -eq 2 ] && printf '%s' \"$out\" | grep -q -- '--aa.*msaa64.*known: none'"
                   $<TARGET_FILE:rasterlab_render>)
  set_tests_properties(apps.render.aa_bad_method PROPERTIES LABELS apps)
  set_tests_properties(apps.bench.smoke apps.render.benchmark apps.render.bad_option apps.render.missing_file
                       PROPERTIES LABELS apps)

  # rasterlab_render_check(NAME [CODE c] ARGS ... [EXPECT regex...] [REJECT regex...]
  #                        [ENTRY list regex]... [NO_ENTRY list regex]... [COUNTER id op value]...
  #                        [DEPTH yes|no] [CULL back|none] [CULL_REASON regex] [CAMERA regex]):
  # runs rasterlab_render ARGS; passes when the exit status is c (default 0) and every check holds.
  # The plan checks (ENTRY ... CAMERA; exit status 0 only) read what --plan-json wrote
  # (check_plan.py): ENTRY: some entry of the plan's list (passes, buffers, attributes,
  # left_out as "what: why", or the report's stages) matches regex (Python re.search);
  # NO_ENTRY: none does; COUNTER: the report's counter `id` (its C++ id in
  # engine/include/rasterlab/engine/counters.hpp) compares to the integer value by op
  # (=, >, <, >=, <=, !=; a counter the run did not report fails). EXPECT / REJECT are
  # for the printed text only (error messages): a line of stdout+stderr matches
  # (grep -E). No single quotes in a regex: write . instead.
  function(rasterlab_render_check name)
    cmake_parse_arguments(C "" "CODE;DEPTH;CULL;CULL_REASON;CAMERA" "ARGS;EXPECT;REJECT;ENTRY;NO_ENTRY;COUNTER" ${ARGN})
    if(C_UNPARSED_ARGUMENTS)
      message(FATAL_ERROR "rasterlab_render_check(${name}): unexpected arguments ${C_UNPARSED_ARGUMENTS}")
    endif()
    if(NOT DEFINED C_CODE)
      set(C_CODE 0)
    endif()
    set(checks "")
    foreach(kw ENTRY NO_ENTRY COUNTER)
      if(kw STREQUAL "COUNTER")
        set(arity 3)
        set(flag --counter)
      else()
        set(arity 2)
        string(TOLOWER "${kw}" flag)
        string(REPLACE "_" "-" flag "--${flag}")
      endif()
      list(LENGTH C_${kw} n)
      math(EXPR rest "${n} % ${arity}")
      if(NOT rest EQUAL 0)
        message(FATAL_ERROR "rasterlab_render_check(${name}): ${kw} takes ${arity} values each (${C_${kw}})")
      endif()
      set(i 0)
      while(i LESS n)
        string(APPEND checks " ${flag}")
        foreach(k RANGE 1 ${arity})
          list(GET C_${kw} ${i} v)
          string(APPEND checks " '${v}'")
          math(EXPR i "${i} + 1")
        endforeach()
      endwhile()
    endforeach()
    foreach(kw DEPTH CULL CULL_REASON CAMERA)
      if(DEFINED C_${kw})
        string(TOLOWER "${kw}" flag)
        string(REPLACE "_" "-" flag "--${flag}")
        string(APPEND checks " ${flag} '${C_${kw}}'")
      endif()
    endforeach()
    set(json "${CMAKE_CURRENT_BINARY_DIR}/plan_${name}.json")
    set(plan_args "")
    set(s "")
    if(checks)
      if(NOT C_CODE EQUAL 0)
        message(FATAL_ERROR "rasterlab_render_check(${name}): plan checks need CODE 0 (a failed render writes no plan)")
      endif()
      set(plan_args --plan-json "${json}")
      set(s "rm -f '${json}'; ")  # a file of an earlier run cannot pass
    endif()
    string(APPEND s "out=$(\"$0\" \"$@\" 2>&1); code=$?; printf '%s\\n' \"$out\"; [ $code -eq ${C_CODE} ] || { echo \"exit $code, expected ${C_CODE}\"; exit 1; }")
    foreach(e IN LISTS C_EXPECT)
      string(APPEND s "; printf '%s\\n' \"$out\" | grep -qE -- '${e}' || { echo 'missing: ${e}'; exit 1; }")
    endforeach()
    foreach(e IN LISTS C_REJECT)
      string(APPEND s "; ! printf '%s\\n' \"$out\" | grep -qE -- '${e}' || { echo 'unexpected: ${e}'; exit 1; }")
    endforeach()
    if(checks)
      string(APPEND s "; '${Python3_EXECUTABLE}' '${CMAKE_CURRENT_SOURCE_DIR}/check_plan.py' '${json}'${checks}")
    endif()
    add_test(NAME apps.render.${name} COMMAND sh -c "${s}" $<TARGET_FILE:rasterlab_render> ${C_ARGS} ${plan_args})
    set_tests_properties(apps.render.${name} PROPERTIES LABELS apps)
  endfunction()
  set(out "${CMAKE_CURRENT_BINARY_DIR}")
  set(finite COUNTER non_finite_values = 0)  # no NaN or infinity reaches the picture
  set(small --width 96 --height 54 --explain --stats --shadow-res 256)  # small shadow maps: CI time

  # --aa (the plan): a sample buffer only when samples > 1 (one tile's per worker).
  rasterlab_render_check(aa_explain_msaa ARGS --scene benchmark --width 64 --height 36 --aa msaa4 --explain -o "${out}/explain_msaa.png"
    ENTRY buffers "sample colour RGBA32F 64x64x4 per worker")
  rasterlab_render_check(aa_explain_none ARGS --scene benchmark --width 64 --height 36 --explain -o "${out}/explain_none.png"
    NO_ENTRY buffers "sample colour" ENTRY left_out "^sample buffer: one sample per pixel")

  # Lab 7: every filter of the table renders the benchmark (its 1024x1024 checker),
  # builds only the structure it uses, and no NaN reaches the picture.
  foreach(f nearest bilinear bicubic)
    rasterlab_render_check(filter_${f} ARGS --scene benchmark ${small} --filter ${f} -o "${out}/filter_${f}.png"
      ENTRY buffers "filter ${f} \\(--filter\\)" ENTRY left_out "^mip chain of texture 0: filter ${f} samples level 0 only" ${finite}
      NO_ENTRY buffers "mip chain of texture 0 \\(" NO_ENTRY buffers "ripmap of" NO_ENTRY buffers "summed-area table of")
  endforeach()
  foreach(f mip-nearest trilinear ewa)
    rasterlab_render_check(filter_${f} ARGS --scene benchmark ${small} --filter ${f} -o "${out}/filter_${f}.png"
      ENTRY buffers "^mip chain of texture 0 \\(11 levels, 1024x1024 RGBA32F sRGB-decoded, filter ${f} \\(--filter\\), wrap REPEAT/REPEAT\\): 22369616 B" ${finite}
      NO_ENTRY left_out "^mip chain of texture 0:" NO_ENTRY buffers "ripmap of" NO_ENTRY buffers "summed-area table of")
  endforeach()
  rasterlab_render_check(filter_ripmap ARGS --scene benchmark ${small} --filter ripmap -o "${out}/filter_ripmap.png"
    ENTRY buffers "^ripmap of texture 0 \\(11x11 levels" ${finite}
    NO_ENTRY buffers "mip chain of texture 0 \\(" NO_ENTRY buffers "summed-area table of")
  rasterlab_render_check(filter_sat ARGS --scene benchmark ${small} --filter sat -o "${out}/filter_sat.png"
    ENTRY buffers "^summed-area table of texture 0 \\(\\+ level 0" ${finite}
    NO_ENTRY buffers "mip chain of texture 0 \\(" NO_ENTRY buffers "ripmap of")
  # Without --filter: the glTF sampler's min filter (the benchmark's LINEAR_MIPMAP_LINEAR = trilinear).
  rasterlab_render_check(filter_from_sampler ARGS --scene benchmark ${small} -o "${out}/filter_default.png"
    ENTRY buffers "filter trilinear \\(from the glTF sampler\\)" ${finite})
  rasterlab_render_check(filter_bad CODE 2 ARGS --scene benchmark --filter box -o "${out}/x.png"
    EXPECT "^rasterlab_render: --filter: .box. is not a texture filter \\(known: nearest.bilinear.bicubic.mip-nearest.trilinear.ripmap.sat.ewa\\)")

  # Lab 6: each shading frequency; normals are interpolated only for Phong, never
  # for unlit draws; lights from the scene (the benchmark's point light casts shadows: Lab 8).
  set(phong_attr "world position \\+ normal \\(Phong\\), perspective-correct, for 2 draws")
  rasterlab_render_check(shading_phong ARGS --scene benchmark ${small} -o "${out}/shading_phong.png"
    ENTRY passes "Blinn-Phong \\(Lab 6, Phong shading\\) for 2 of 2 draws" ENTRY passes "1 light of the scene"
    ENTRY attributes "${phong_attr}" ENTRY attributes "^uv \\(TEXCOORD_0\\), perspective-correct, for 2 draws" ${finite}
    ENTRY passes "^shadow pass for light 0 \\(point\\): depth only \\(no colour buffer\\), 5 map.s. 256x256"
    ENTRY left_out "^1 of the 6 cube faces of light 0: no visible lit receiver"
    COUNTER shadow_passes = 5 COUNTER shadow_colour_pixels_allocated = 0
    NO_ENTRY left_out "^shadow pass: ")
  rasterlab_render_check(shading_gouraud ARGS --scene benchmark ${small} --shading gouraud -o "${out}/shading_gouraud.png"
    ENTRY attributes "vertex colour \\(Gouraud\\), perspective-correct, for 2 draws" ENTRY left_out "^normals: not interpolated: Gouraud" ${finite}
    ENTRY left_out "^shadow pass: --shading gouraud sums the lights at the vertices" COUNTER shadow_passes = 0
    NO_ENTRY attributes "normal \\(Phong\\)")
  rasterlab_render_check(shading_flat ARGS --scene benchmark ${small} --shading flat -o "${out}/shading_flat.png"
    ENTRY left_out "^normals: not interpolated: flat shading" ${finite}
    NO_ENTRY attributes "normal \\(Phong\\)" NO_ENTRY attributes "vertex colour \\(Gouraud\\)")
  rasterlab_render_check(shading_unlit ARGS --scene benchmark ${small} --shading unlit -o "${out}/shading_unlit.png"
    ENTRY passes "base colour unlit for 2 draws" ENTRY left_out "^normals for 2 draws: --shading unlit"
    ENTRY left_out "^lights: --shading unlit" ${finite}
    NO_ENTRY attributes "normal \\(Phong\\)" NO_ENTRY buffers "^Vertex Processing outputs"
    NO_ENTRY passes "^shadow pass" NO_ENTRY left_out "^shadow pass:" NO_ENTRY passes "Blinn-Phong")
  # Flat shading of an untextured scene: nothing at all is interpolated.
  rasterlab_render_check(untextured_flat ARGS "${fx}/strip_fan.gltf" ${small} --shading flat -o "${out}/strip_fan_flat.png"
    ENTRY left_out "^uv for 3 draws: no base-colour texture" ENTRY left_out "^vertex attributes: the shading interpolates none" ${finite}
    NO_ENTRY attributes "uv \\(TEXCOORD_0\\)" NO_ENTRY attributes "normal \\(Phong\\)" NO_ENTRY buffers "mip chain"
    NO_ENTRY buffers "texture 0" NO_ENTRY left_out "texture 0")
  # No light in the file: the stated headlight.
  rasterlab_render_check(headlight ARGS "${fx}/strip_fan.gltf" ${small} -o "${out}/strip_fan.png"
    ENTRY passes "a headlight, directional 1 lux along the camera.s gaze \\(0.000, -0.330, -0.944\\), \\+ ambient 0.1"
    ENTRY attributes "^world position \\+ normal \\(Phong\\), perspective-correct, for 3 draws"
    ENTRY left_out "^uv for 3 draws: no base-colour texture" ${finite}
    NO_ENTRY attributes "uv \\(TEXCOORD_0\\)")
  # The textured fixture: lit by its spot and sun lights, its sampler's wrap modes
  # and min filter, double-sided (so not culled), alpha MASK drawn opaque.
  # Lit (phong): by the scene's two lights.
  foreach(mode phong gouraud flat unlit)
    set(lights "")
    if(mode STREQUAL "phong")
      set(lights ENTRY passes "2 lights of the scene")
    endif()
    rasterlab_render_check(fixture_${mode} ARGS "${fx}/quad_textured.gltf" --width 120 --height 80 --explain --stats --shading ${mode}
                           -o "${out}/quad_${mode}.png"
      ENTRY buffers "wrap CLAMP_TO_EDGE/MIRRORED_REPEAT" ENTRY buffers "filter trilinear \\(from the glTF sampler\\)"
      CULL none CULL_REASON "^a drawn material is double-sided" ENTRY left_out "^alpha mode MASK/BLEND of 1 draw: drawn opaque"
      ${lights} ${finite})
  endforeach()
  # An unlit material (KHR_materials_unlit): no normals, no lights, no vertex stage.
  file(WRITE "${out}/unlit_triangle.gltf" [=[{"asset":{"version":"2.0"},"extensionsUsed":["KHR_materials_unlit"],
"buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
"bufferViews":[{"buffer":0,"byteLength":36}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],
"materials":[{"name":"u","pbrMetallicRoughness":{"baseColorFactor":[1,0.5,0.25,1]},"extensions":{"KHR_materials_unlit":{}}}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0},"material":0}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}],"scene":0}
]=])
  rasterlab_render_check(unlit_material ARGS "${out}/unlit_triangle.gltf" ${small} -o "${out}/unlit_triangle.png"
    ENTRY passes "base colour unlit for 1 draw" ENTRY left_out "^normals for 1 draw: unlit material \\(KHR_materials_unlit\\)"
    ENTRY left_out "^lights: every drawn material is unlit" ENTRY left_out "^vertex attributes: the shading interpolates none" ${finite}
    NO_ENTRY passes "Blinn-Phong" NO_ENTRY passes "^shadow pass" NO_ENTRY left_out "^shadow pass:"
    NO_ENTRY buffers "^Vertex Processing outputs")

  # Lab 8 options: --shadows none runs no pass; PCF sizes; bad values are bad options (exit 2).
  rasterlab_render_check(shadows_none ARGS --scene benchmark ${small} --shadows none -o "${out}/shadows_none.png"
    ENTRY left_out "^shadow pass: --shadows none" COUNTER shadow_passes = 0 ${finite} NO_ENTRY passes "^shadow pass for light")
  rasterlab_render_check(shadows_pcf5 ARGS --scene benchmark ${small} --shadows pcf5 -o "${out}/shadows_pcf5.png"
    ENTRY passes "PCF 5x5 \\(Lab8.T7\\)" COUNTER shadow_passes = 5 ${finite})
  foreach(bad pcf4 pcf9 pcf soft)
    rasterlab_render_check(shadows_bad_${bad} CODE 2 ARGS --scene benchmark --shadows ${bad} -o "${out}/x.png"
      EXPECT "^rasterlab_render: --shadows: .${bad}. is not one of none, hard, pcf1, pcf3, pcf5, pcf7")
  endforeach()
  foreach(bad 0 8193 -1 abc)
    rasterlab_render_check(shadow_res_bad_${bad} CODE 2 ARGS --scene benchmark --shadow-res ${bad} -o "${out}/x.png"
      EXPECT "^rasterlab_render: --shadow-res: ")
  endforeach()

  # Lab 7 part 2: --env as the background (any image as a lat-long map); bad files exit 1 naming them.
  rasterlab_render_check(env_latlong ARGS --scene benchmark ${small} --env "${CMAKE_SOURCE_DIR}/common/assets/camera.png" -o "${out}/env.png"
    ENTRY passes "background: environment map .*camera.png \\(lat-long 512x512\\)" COUNTER environment_lookups > 0 ${finite})
  rasterlab_render_check(env_missing CODE 1 ARGS --scene benchmark --env "${out}/no_such_sky.exr" -o "${out}/x.png"
    EXPECT "^rasterlab_render: .*no_such_sky.exr: ")
  rasterlab_render_check(env_bad_cube CODE 1 ARGS --scene benchmark --env "${CMAKE_CURRENT_SOURCE_DIR}" -o "${out}/x.png"
    EXPECT "^rasterlab_render: .*apps: .*px")
  rasterlab_render_check(env_none ARGS --scene benchmark ${small} -o "${out}/env_none.png"
    ENTRY left_out "^environment map: no --env" COUNTER environment_lookups = 0)

  # Output: EXR by extension, --linear PNG, --tone-map, a bad extension.
  rasterlab_render_check(output_exr ARGS --scene benchmark ${small} -o "${out}/bench.exr"
    ENTRY passes "^write: OpenEXR float32, linear" ENTRY stages "^write exr$" ${finite})
  rasterlab_render_check(output_linear ARGS --scene benchmark ${small} --linear -o "${out}/bench_linear.png"
    ENTRY passes "^write: PNG 8-bit, linear \\(clamped to \\[0, 1\\], no sRGB curve")
  rasterlab_render_check(tone_map ARGS --scene benchmark ${small} --tone-map reinhard -o "${out}/bench_reinhard.png"
    ENTRY passes "HDR to display: reinhard" ${finite})
  rasterlab_render_check(output_bad_extension CODE 2 ARGS --scene benchmark -o "${out}/x.jpg"
    EXPECT "^rasterlab_render: -o: .*x.jpg. must end in .png or .exr")
  # An explicit camera (--eye, --target, ...: what ./lab view reports); near and far fitted when not given;
  # bad cameras are bad options (exit 2, one line naming the option).
  rasterlab_render_check(look_at ARGS --scene benchmark ${small} --eye 0,3,8 --target 0,0.5,0 --up 0,1,0 --fov 40 --near 0.5 --far 50
                         -o "${out}/look_at.png"
    CAMERA "^explicit: --eye 0,3,8 --target 0,0.5,0 --up 0,1,0 --fov 40 --near 0.5 --far 50 \\(perspective, viewport aspect 1.7778\\)$"
    ENTRY passes "eye \\(-?0, 3, 8\\)" ${finite})
  rasterlab_render_check(look_at_fitted ARGS --scene benchmark ${small} --eye 0,3,8 --target 0,0,0 -o "${out}/look_at_fitted.png"
    CAMERA "^explicit: --eye 0,3,8 --target 0,0,0 \\(perspective.*near 0.0141774 and far 29.5124 fitted to the scene.s bounds" ${finite})
  foreach(bad "eye_only;--eye;1,2,3;--eye: needs --target too"
              "same_point;--eye;1,2,3;--target;1,2,3;--target: .1,2,3. is the same point as --eye"
              "up_parallel;--eye;0,5,0;--target;0,0,0;--up: .0,1,0 \\(the default\\). is parallel to the view direction"
              "fov;--eye;0,3,8;--target;0,0,0;--fov;180;--fov: .180. is not a vertical field of view"
              "near_only;--eye;0,3,8;--target;0,0,0;--near;1;--near: needs --far too"
              "far_first;--eye;0,3,8;--target;0,0,0;--near;5;--far;2;--far: 2 is not beyond --near 5"
              "with_camera;--camera;0;--eye;0,3,8;--target;0,0,0;--camera: not with --eye and --target"
              "fov_alone;--fov;45;--fov: only with --eye and --target"
              "not_a_point;--eye;0,3;--target;0,0,0;--eye: .0,3. is not X,Y,Z")
    list(POP_FRONT bad name)
    list(POP_BACK bad expect)
    rasterlab_render_check(look_at_bad_${name} CODE 2 ARGS --scene benchmark ${bad} -o "${out}/x.png"
      EXPECT "^rasterlab_render: ${expect}")
  endforeach()
  # MSAA with lighting and textures: shaded once per pixel, depth per sample.
  rasterlab_render_check(msaa_lit ARGS --scene benchmark ${small} --aa msaa4 -o "${out}/bench_msaa_lit.png"
    ENTRY passes "shaded once per pixel \\(msaa4\\)" ENTRY buffers "^depth float32 96x54x4 \\(one per sample\\)"
    ENTRY attributes "${phong_attr}" ${finite})

  # Optional: a textured box of Debian's assimp-testmodels (skipped when the package is absent).
  set(box "/usr/share/assimp/models/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb")
  add_test(NAME apps.render.assimp_box_textured
           COMMAND sh -c "[ -f \"$1\" ] || exit 77; rm -f \"$3\"; \"$0\" \"$1\" --width 96 --height 72 --explain --stats -o \"$2\" --plan-json \"$3\" 2>&1 || exit 1; \"$4\" \"$5\" \"$3\" --entry attributes '^uv \\(TEXCOORD_0\\)' --counter non_finite_values = 0"
                   $<TARGET_FILE:rasterlab_render> "${box}" "${out}/assimp_box.png" "${out}/plan_assimp_box_textured.json"
                   "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_plan.py")
  set_tests_properties(apps.render.assimp_box_textured PROPERTIES LABELS apps SKIP_RETURN_CODE 77)

  # Every glTF 2.0 model of Debian's assimp-testmodels (./lab test installs it), one test each
  # (check_model_render.sh: rendered with a non-empty picture and no NaN, or refused with one
  # line naming the file). Without the package, one skipped test says so.
  set(assimp_dir "/usr/share/assimp/models/glTF2")
  # CONFIGURE_DEPENDS: a tree configured before ./lab test installed the package sees it
  file(GLOB_RECURSE assimp_models CONFIGURE_DEPENDS "${assimp_dir}/*.gltf" "${assimp_dir}/*.glb")
  list(SORT assimp_models)
  if(NOT assimp_models)
    add_test(NAME apps.assimp.package_missing
             COMMAND sh -c "echo 'assimp-testmodels is not installed (${assimp_dir}): no model tests'; exit 77")
    set_tests_properties(apps.assimp.package_missing PROPERTIES LABELS apps SKIP_RETURN_CODE 77)
  endif()
  # The models refused today, each with a one-line reason (docs/labs/appendix/08-shadows-studies.md lists them):
  # required extensions we do not implement (KHR_technique_webgl, KHR_draco_mesh_compression),
  # points/lines primitive modes, and the package's deliberately broken files. Every other
  # model must render: a model moving from rendered to refused (or back) fails its test.
  set(assimp_refused
    "BoxTextured-glTF-techniqueWebGL/BoxTextured.gltf"
    "BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb"
    "IncorrectVertexArrays/Cube.gltf"
    "IndexOutOfRange/AllIndicesOutOfRange.gltf"
    "IndexOutOfRange/IndexOutOfRange.gltf"
    "MissingBin/BoxTextured.gltf"
    "RecursiveNodes/RecursiveNodes.gltf"
    "SchemaFailures/sceneWrongType.gltf"
    "TestNoRootNode/NoScene.gltf"
    "TestNoRootNode/SceneWithoutNodes.gltf"
    "draco/2CylinderEngine.gltf"
    "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_00.gltf"
    "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_01.gltf"
    "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_02.gltf"
    "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_03.gltf"
    "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_07.gltf"
    "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_08.gltf"
    "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_09.gltf"
    "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_10.gltf"
    "wrongTypes/badArray.gltf"
  )
  foreach(model IN LISTS assimp_models)
    file(RELATIVE_PATH rel "${assimp_dir}" "${model}")
    string(REGEX REPLACE "[^A-Za-z0-9_.-]" "_" tname "${rel}")
    set(expect rendered)
    if(rel IN_LIST assimp_refused)
      set(expect refused)
    endif()
    add_test(NAME apps.assimp.${tname}
             COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/check_model_render.sh" $<TARGET_FILE:rasterlab_render>
                     "${model}" "${out}/assimp_${tname}.png" ${expect})
    set_tests_properties(apps.assimp.${tname} PROPERTIES LABELS apps TIMEOUT 30)
  endforeach()
endif()

# rasterlab_view's tests (label view; also apps, so not under ASan). view.cli: its command line;
# view.http: its HTTP answers, Ctrl-C, dropped frames (no browser); view.browser: Debian's
# headless Chromium driven through chromium-driver (./lab test installs both; the test skips,
# exit 77, only when they are not installed). The browser test also uses two worker variants
# (reference builds only): Lab 3, 4, 5 or 6 = its starter code (every body throws NotImplemented), and
# Lab 6 = the reference with a hostile ambient_term (view/test_hostile.hpp: it crashes or hangs
# on chosen colours). Both link the worker's objects compiled once; the lab's objects given
# here define every Lab 6 symbol, so liblab06.a (still on the link line through lab07) is not used.
if(RASTERLAB_BUILD_TESTS AND RASTERLAB_COMMON_TESTS AND RASTERLAB_HAVE_VIEW)
  set(view_out "${CMAKE_CURRENT_BINARY_DIR}/view-test")
  add_custom_target(checks_view)  # what the view's tests run (the top CMakeLists adds it to `checks`)
  add_dependencies(checks_view rasterlab_view rasterlab_view_worker rasterlab_render)
  add_test(NAME view.cli
           COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/view/test_view_http.py" --cli
                   --bin "$<TARGET_FILE_DIR:rasterlab_view>" --render $<TARGET_FILE:rasterlab_render> --out "${view_out}/cli")
  add_test(NAME view.http
           COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/view/test_view_http.py"
                   --bin "$<TARGET_FILE_DIR:rasterlab_view>" --render $<TARGET_FILE:rasterlab_render> --out "${view_out}/http")
  set_tests_properties(view.cli view.http PROPERTIES LABELS "apps;view" TIMEOUT 240)
  if(RASTERLAB_HAVE_SOLUTIONS AND RASTERLAB_STUDENT_LABS STREQUAL "none")
    foreach(lab 03_rasterization 04_antialiasing 05_visibility 06_shading)
      string(SUBSTRING "${lab}" 0 2 num)
      file(GLOB starter RELATIVE "${CMAKE_SOURCE_DIR}/solutions/${lab}" "${CMAKE_SOURCE_DIR}/solutions/${lab}/*.cpp")
      list(TRANSFORM starter PREPEND "${CMAKE_SOURCE_DIR}/labs/${lab}/")
      add_executable(rasterlab_view_worker_lab${num}_starter $<TARGET_OBJECTS:rasterlab_view_frame> ${starter})
      target_compile_options(rasterlab_view_worker_lab${num}_starter PRIVATE ${RASTERLAB_STUDENT_WARNINGS})
      target_link_libraries(rasterlab_view_worker_lab${num}_starter PRIVATE lab08 lab07 lab06 lab05 lab04 lab03 rasterlab_common)
      add_dependencies(checks_view rasterlab_view_worker_lab${num}_starter)
    endforeach()
    file(READ "${CMAKE_SOURCE_DIR}/solutions/06_shading/shading.cpp" lab6_src)
    set(hook "Color ambient_term(const Color& k_a, const Color& I_a) {\n")
    string(REPLACE "Color ambient_term(const Color& k_a, const Color& I_a) {
"
           "Color ambient_term(const Color& k_a, const Color& I_a) {
    rasterlab::view::hostile_ambient(k_a.x);
"
           lab6_hostile "${lab6_src}")
    if(lab6_hostile STREQUAL lab6_src)
      message(FATAL_ERROR "labs/apps: solutions/06_shading/shading.cpp has no '${hook}' (the view's hostile Lab 6)")
    endif()
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/solutions/06_shading/shading.cpp")
    file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/view/hostile_shading.cpp"
         CONTENT "// Generated by labs/apps/CMakeLists.txt: the reference Lab 6 with a hostile ambient_term.\n#include \"apps/view/test_hostile.hpp\"\n${lab6_hostile}")
    add_executable(rasterlab_view_worker_hostile $<TARGET_OBJECTS:rasterlab_view_frame>
                   "${CMAKE_CURRENT_BINARY_DIR}/view/hostile_shading.cpp")
    target_link_libraries(rasterlab_view_worker_hostile PRIVATE lab08 lab07 lab06 lab05 lab04 lab03 rasterlab_common)
    add_dependencies(checks_view rasterlab_view_worker_hostile)
    add_test(NAME view.browser
             COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/view/test_view_browser.py"
                     --bin "$<TARGET_FILE_DIR:rasterlab_view>" --render $<TARGET_FILE:rasterlab_render> --out "${view_out}/browser")
    set_tests_properties(view.browser PROPERTIES LABELS "apps;view" TIMEOUT 300 SKIP_RETURN_CODE 77)
  endif()
endif()

# test_render_plan: the render plan's rules, checked by counting the work the renderer does
# (labs/apps/test_render_plan.cpp; label render_plan, not apps, so that it also runs under
# ASan, where the end-to-end apps tests do not; no points: it is not a lab). Reference builds
# only: in a student build the labs' bodies throw NotImplemented.
if(RASTERLAB_BUILD_TESTS AND RASTERLAB_COMMON_TESTS AND TARGET lab08 AND RASTERLAB_HAVE_SOLUTIONS AND RASTERLAB_STUDENT_LABS STREQUAL "none")
  add_executable(test_render_plan test_render_plan.cpp $<TARGET_OBJECTS:rasterlab_catch_main>)
  set_property(GLOBAL APPEND PROPERTY RASTERLAB_TEST_TARGETS test_render_plan)
  target_link_libraries(test_render_plan PRIVATE lab08 lab07 lab06 lab05 lab04 lab03 rasterlab_test_support rasterlab_catch2)
  target_compile_options(test_render_plan PRIVATE ${RASTERLAB_STRICT_WARNINGS})
  catch_discover_tests(test_render_plan
    PROPERTIES LABELS render_plan TIMEOUT 120
               ENVIRONMENT "RASTERLAB_SCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch")
endif()
