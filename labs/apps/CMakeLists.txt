# Programs that compose common/ and the labs.

# rasterlab_inspect SCENE.gltf|.glb : what a scene file holds, or one line saying why it is bad.
add_executable(rasterlab_inspect inspect.cpp)
target_link_libraries(rasterlab_inspect PRIVATE rasterlab_common)
target_compile_options(rasterlab_inspect PRIVATE ${RASTERLAB_STRICT_WARNINGS})

# rasterlab_render SCENE -o OUT.png : renders any glTF with the labs of the current build.
add_executable(rasterlab_render render.cpp)
target_link_libraries(rasterlab_render PRIVATE lab03 rasterlab_common)
target_compile_options(rasterlab_render PRIVATE ${RASTERLAB_STRICT_WARNINGS})

# rasterlab_bench [--threads N --frames N --warmup N] : times Lab 3 on the standard benchmark scene.
add_executable(rasterlab_bench bench.cpp)
target_link_libraries(rasterlab_bench PRIVATE lab03 rasterlab_common)
target_compile_options(rasterlab_bench PRIVATE ${RASTERLAB_STRICT_WARNINGS})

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
  add_test(NAME apps.render.benchmark
           COMMAND rasterlab_render --scene benchmark --width 320 --height 180 -o "${CMAKE_CURRENT_BINARY_DIR}/bench.png")
  add_test(NAME apps.render.bad_option
           COMMAND sh -c "\"$0\" --scene benchmark --width -3 -o x.png; [ $? -eq 2 ]" $<TARGET_FILE:rasterlab_render>)
  add_test(NAME apps.render.missing_file
           COMMAND sh -c "\"$0\" /nonexistent/scene.glb -o x.png 2>&1 | grep -q '/nonexistent/scene.glb'; [ $? -eq 0 ] && ! \"$0\" /nonexistent/scene.glb -o x.png 2>/dev/null"
                   $<TARGET_FILE:rasterlab_render>)
  set_tests_properties(apps.bench.smoke apps.render.benchmark apps.render.bad_option apps.render.missing_file
                       PROPERTIES LABELS apps)
endif()
