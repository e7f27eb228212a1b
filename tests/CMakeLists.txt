# Catch2 tests. One executable per lab (test_labNN) and one for common/
# (test_common); catch_discover_tests makes every TEST_CASE its own ctest test,
# labelled with its lab ("lab01", "common", "tools").
# main.cpp also runs the grader's test server (grader/server/serve.cpp, see grader/README.md).

# rasterlab_catch2: Catch2 as the tests use it. Catch2::Catch2 is the compiled library in
# v3 (not Catch2WithMain: main.cpp has its own main) and the header in v2.13;
# RASTERLAB_CATCH2_MAJOR selects the headers in support/catch.hpp, the one include of
# every test source.
add_library(rasterlab_catch2 INTERFACE)
target_link_libraries(rasterlab_catch2 INTERFACE Catch2::Catch2)
target_compile_definitions(rasterlab_catch2 INTERFACE RASTERLAB_CATCH2_MAJOR=${RASTERLAB_CATCH2_MAJOR})
# The grader reads which Catch2 the test programs of this tree use (its command line and
# its XML differ between v2 and v3) from this file beside them, not from the programs,
# which hold student code (grader/runner.py, catch2_major).
file(CONFIGURE OUTPUT "${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/catch2-version.txt" CONTENT "${Catch2_VERSION}\n")

add_library(rasterlab_catch_main OBJECT main.cpp ${CMAKE_SOURCE_DIR}/grader/server/serve.cpp)
if(RASTERLAB_CATCH2_MAJOR EQUAL 2)
  # With v2.13 main.cpp is Catch2's whole implementation: -O1 compiles it in ~2/3 of the
  # time of -O3, and Catch's own code (command line, test selection, reporters) is not
  # where a test spends its time. (With v3 the implementation is Debian's libCatch2.a,
  # compiled once by Debian: main.cpp is a few lines.)
  set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS -O1)
endif()
target_include_directories(rasterlab_catch_main PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_SOURCE_DIR}/grader")
target_link_libraries(rasterlab_catch_main PUBLIC rasterlab_catch2)

# Test-only helpers (image comparison reports, tolerances) live in tests/support.
add_library(rasterlab_test_support STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/support.cpp)
target_include_directories(rasterlab_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(rasterlab_test_support PUBLIC rasterlab_common rasterlab_catch2)
target_compile_options(rasterlab_test_support PRIVATE ${RASTERLAB_STRICT_WARNINGS})

set(RASTERLAB_TEST_TIMEOUT 120)
option(RASTERLAB_DISCOVER_TESTS "catch_discover_tests: every TEST_CASE a ctest test (runs each test program after linking)" ON)

function(rasterlab_add_test_exe NAME LABEL)
  add_executable(${NAME} ${ARGN} $<TARGET_OBJECTS:rasterlab_catch_main>)
  set_property(GLOBAL APPEND PROPERTY RASTERLAB_TEST_TARGETS ${NAME})
  target_link_libraries(${NAME} PRIVATE rasterlab_test_support rasterlab_catch2)
  target_compile_options(${NAME} PRIVATE ${RASTERLAB_STRICT_WARNINGS})
  target_compile_definitions(${NAME} PRIVATE
    RASTERLAB_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    RASTERLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  # The grader's private trees set RASTERLAB_DISCOVER_TESTS=OFF: discovery runs the
  # freshly linked program (student code) outside any sandbox, and costs a start-up
  # per lab; the grader reads the test names from the sources instead.
  if(RASTERLAB_DISCOVER_TESTS)
    catch_discover_tests(${NAME}
      PROPERTIES LABELS "${LABEL}" TIMEOUT ${RASTERLAB_TEST_TIMEOUT}
                 ENVIRONMENT "RASTERLAB_SCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch")
  endif()
endfunction()

if(RASTERLAB_COMMON_TESTS)
  file(GLOB common_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp")
  if(common_tests)
    rasterlab_add_test_exe(test_common common ${common_tests})
    target_link_libraries(test_common PRIVATE ${OpenCV_LIBS})
    if(RASTERLAB_UNITY_TESTS)  # one translation unit, as each lab's (top CMakeLists.txt)
      set_target_properties(test_common PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
    endif()
  endif()
  # The skeleton generator: its own unit tests, and "labs/ is up to date"
  # (instructor-side: a student release has neither the generator nor solutions/).
  if(RASTERLAB_HAVE_SOLUTIONS)
    add_test(NAME tools.skelgen.unit
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_skelgen.py)
    set_tests_properties(tools.skelgen.unit PROPERTIES LABELS tools)
    add_test(NAME tools.skelgen.labs_in_sync
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/skelgen.py --check
                     --solutions ${CMAKE_SOURCE_DIR}/solutions --labs ${CMAKE_SOURCE_DIR}/labs)
    set_tests_properties(tools.skelgen.labs_in_sync PROPERTIES LABELS tools)
    # The tests are written with Catch2 v3's names (support/catch.hpp maps them to v2's);
    # a v2-only spelling compiles here on Debian 12 and breaks Debian 13's build.
    add_test(NAME tools.catch2_v3_names
             COMMAND sh -c "! grep -rnE 'Catch::(Contains|Equals|EndsWith|Matches)\\(|Catch::Matchers::Contains\\(\"' \"$0\" --include=*.cpp --include=*.hpp --exclude=catch.hpp || { echo 'v2-only Catch2 names above: use Catch::Matchers::ContainsSubstring & co (tests/support/catch.hpp)'; exit 1; }"
                     ${CMAKE_SOURCE_DIR}/tests)
    set_tests_properties(tools.catch2_v3_names PROPERTIES LABELS tools)
    # Every loop in a lab's tests that asserts names the case it is on (an INFO/CAPTURE in
    # its body), so a failure says which input, pixel, level or method failed (issue 17).
    add_test(NAME tools.test_loops_name_their_case
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/check_test_loops.py
                     "${CMAKE_CURRENT_SOURCE_DIR}/lab*")
    set_tests_properties(tools.test_loops_name_their_case PROPERTIES LABELS tools)
    # docs/units.md's table of the graded units' sizes is what tools/unit_sizes.py computes
    # from solutions/ now (issue 21).
    add_test(NAME tools.unit_sizes_in_sync COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/unit_sizes.py --check)
    set_tests_properties(tools.unit_sizes_in_sync PROPERTIES LABELS tools)
    # The course file (docs/course.md): tasks, their tests and the checks of a bad file;
    # the handouts' points tables are what course.toml says.
    add_test(NAME tools.course COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_course.py)
    set_tests_properties(tools.course PROPERTIES LABELS tools)
    add_test(NAME tools.course_handouts_in_sync
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/course.py handouts --check)
    set_tests_properties(tools.course_handouts_in_sync PROPERTIES LABELS tools)
  endif()
endif()

# The calls between a split lab's test program and its lab server (grader/remote): the
# wire format and the calls, in one process and a forked server.
# (A student release has no grader/tests.)
if(RASTERLAB_COMMON_TESTS AND EXISTS "${CMAKE_SOURCE_DIR}/grader/tests/test_remote.cpp")
  rasterlab_add_test_exe(test_remote grader ${CMAKE_SOURCE_DIR}/grader/tests/test_remote.cpp
    ${CMAKE_SOURCE_DIR}/grader/remote/frames.cpp ${CMAKE_SOURCE_DIR}/grader/remote/client.cpp
    ${CMAKE_SOURCE_DIR}/grader/remote/server.cpp)
  target_include_directories(test_remote PRIVATE "${CMAKE_SOURCE_DIR}/grader")
endif()

# The autograder's own tests (grader/tests): it grades the hostile fixture submissions
# (written from the reference when the test runs, grader/tests/fixtures.py) in its
# private build trees (build/grade/); the hint matcher and the image reports; the two
# exports end to end (build/grader-export/: the Gradescope zip in a simulated
# /autograder, the student release built and graded with its own ./lab). Not under
# the sanitizers: the grader builds its own release trees, so once is enough. The ones
# that build run alone (RUN_SERIAL).
if(RASTERLAB_COMMON_TESTS AND RASTERLAB_HAVE_SOLUTIONS AND NOT RASTERLAB_SANITIZE)
  set(grader_dir ${CMAKE_SOURCE_DIR}/grader/tests)
  add_test(NAME grader.fixtures COMMAND ${Python3_EXECUTABLE} ${grader_dir}/test_grader.py)
  set_tests_properties(grader.fixtures PROPERTIES LABELS grader TIMEOUT 900 RUN_SERIAL ON)
  add_test(NAME grader.sandbox COMMAND ${Python3_EXECUTABLE} ${grader_dir}/test_sandbox.py)
  set_tests_properties(grader.sandbox PROPERTIES LABELS grader TIMEOUT 120)
  add_test(NAME grader.hints COMMAND ${Python3_EXECUTABLE} ${grader_dir}/test_hints.py)
  set_tests_properties(grader.hints PROPERTIES LABELS grader TIMEOUT 120)
  # grader/remote/calls/labNN.inc are what generate.py writes from the lab headers now.
  add_test(NAME grader.remote_calls_in_sync
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/grader/remote/generate.py --check)
  set_tests_properties(grader.remote_calls_in_sync PROPERTIES LABELS grader TIMEOUT 120)
  add_test(NAME grader.review COMMAND ${Python3_EXECUTABLE} ${grader_dir}/test_review.py)
  set_tests_properties(grader.review PROPERTIES LABELS grader TIMEOUT 120)
  if(TARGET test_common)
    set_tests_properties(grader.hints PROPERTIES ENVIRONMENT "RASTERLAB_TEST_COMMON=$<TARGET_FILE:test_common>")
  endif()
  add_test(NAME grader.export_gradescope COMMAND ${Python3_EXECUTABLE} ${grader_dir}/test_export.py Gradescope)
  set_tests_properties(grader.export_gradescope PROPERTIES LABELS grader TIMEOUT 1200 RUN_SERIAL ON)
  add_test(NAME grader.export_student COMMAND ${Python3_EXECUTABLE} ${grader_dir}/test_export.py Student)
  set_tests_properties(grader.export_student PROPERTIES LABELS grader TIMEOUT 1800 RUN_SERIAL ON)
endif()

# The engine's fast paths against the plain reference functions, bit for bit: only
# in a build whose labs are the reference (what the fast paths stand in for).
if(RASTERLAB_COMMON_TESTS AND RASTERLAB_HAVE_SOLUTIONS AND RASTERLAB_STUDENT_LABS STREQUAL "none"
   AND TARGET lab07)
  file(GLOB engine_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/engine/*.cpp")
  rasterlab_add_test_exe(test_engine engine ${engine_tests})
  target_link_libraries(test_engine PRIVATE lab07)
endif()

# What each test program links for a lab: the lab, or (the grader's split programs) its
# stubs, with the student's code in labNN_server (cmake/Remote.cmake).
include(${CMAKE_SOURCE_DIR}/cmake/Remote.cmake)
rasterlab_remote_faces()

get_property(lab_numbers GLOBAL PROPERTY RASTERLAB_LAB_NUMBERS)
foreach(num IN LISTS lab_numbers)
  file(GLOB public_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/lab${num}/*.cpp")
  set(hidden_tests "")
  if(RASTERLAB_HIDDEN_TESTS)
    file(GLOB hidden_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/lab${num}/hidden/*.cpp")
  endif()
  if(public_tests OR hidden_tests)
    rasterlab_add_test_exe(test_lab${num} lab${num} ${public_tests} ${hidden_tests})
    get_property(face GLOBAL PROPERTY RASTERLAB_LAB${num}_FACE)
    target_link_libraries(test_lab${num} PRIVATE ${face})
    # The grader's trees: the trusted libraries go into the test program whole. A student
    # file that defines every external symbol of one of their objects (common's seven image
    # metrics, say) kept that object out of the link, so the tests compared images with the
    # student's versions; now the two definitions collide and the lab does not link
    # ("multiple definition of …"). (Inline and template functions are weak and can still
    # be replaced: only a split lab's test program, which holds no student code, is immune.)
    if(RASTERLAB_REMOTE_LABS)
      target_link_libraries(test_lab${num} PRIVATE rasterlab_engine)
      target_link_options(test_lab${num} PRIVATE "LINKER:--whole-archive"
        "$<TARGET_FILE:rasterlab_common>" "$<TARGET_FILE:rasterlab_engine>" "$<TARGET_FILE:rasterlab_test_support>"
        "LINKER:--no-whole-archive")
    endif()
    if(RASTERLAB_UNITY_TESTS)  # one translation unit per lab (top CMakeLists.txt)
      set_target_properties(test_lab${num} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
    endif()
  endif()
endforeach()
