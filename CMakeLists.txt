cmake_minimum_required(VERSION 3.25)
project(rasterlab VERSION 0.1 LANGUAGES CXX)

# ---------------------------------------------------------------- options
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every program lands in build/<preset>/bin, where ./lab runs it.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

# Which labs are compiled from the student folder: all, none, or a list ("3", "1;2;3").
set(RASTERLAB_STUDENT_LABS "none" CACHE STRING "Labs built from the student folder: all, none or a list")
# The student folder (may be outside the repo, e.g. a submission being graded).
set(RASTERLAB_LABS_DIR "${CMAKE_SOURCE_DIR}/labs" CACHE PATH "Folder holding the student's NN_topic/ sources")
option(RASTERLAB_BUILD_TESTS "Build the Catch2 tests" ON)
option(RASTERLAB_COMMON_TESTS "Build the tests of common/ and the tools (not lab tests)" ON)
option(RASTERLAB_HIDDEN_TESTS "Compile tests/labNN/hidden/ when present" ON)
option(RASTERLAB_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
# The engine's fast paths (engine/include/rasterlab/engine/zbuffer.hpp, resolve.hpp: RASTERLAB_FAST_LABNN) replace a
# lab function in the renderer where that lab is built from the reference; never
# where it is built from a student's files. The grader's trees turn them off.
option(RASTERLAB_FAST_PATHS "Use the engine's fast paths for labs built from the reference" ON)
# Compile-speed options for the student's lab libraries, set by the grader's private
# trees (grader/build.py); the release, debug, student and CI builds leave them
# off. RASTERLAB_PCH: a precompiled header per student lab library (the headers its
# reference bodies include). RASTERLAB_STUDENT_OPT: compile options appended to the
# student lab libraries (the grader: -O1). RASTERLAB_LINKER: -fuse-ld= for every program.
option(RASTERLAB_PCH "Precompiled headers for the student lab libraries" OFF)
set(RASTERLAB_STUDENT_OPT "" CACHE STRING "Extra compile options of the student lab libraries (e.g. -O1)")
# The same for the reference's lab libraries: the grader sets both alike, so that the
# reference's run time shown beside the student's is measured with the same options.
set(RASTERLAB_REFERENCE_OPT "" CACHE STRING "Extra compile options of the reference lab libraries")
# The grader's trees: the launcher of every compile of a student lab library (a list:
# the program and its arguments; grader/cc_sandbox.py).
set(RASTERLAB_STUDENT_COMPILE_LAUNCHER "" CACHE STRING "Compiler launcher of the student lab libraries (the grader's sandbox)")
set(RASTERLAB_LINKER "" CACHE STRING "Linker of every program (gold, lld; empty: the compiler's default)")
# Each test program (test_labNN, test_common) is compiled as ONE translation unit (unity build):
# its test files share their headers and, above all, their template instantiations
# (the renderers, Catch2's matchers), which are otherwise compiled again in every
# file at -O3. OFF compiles them file by file (quicker after editing a single test).
option(RASTERLAB_UNITY_TESTS "Compile each lab's test files as one translation unit" ON)

# ccache, when installed, lets the reference, starter and grader builds share
# every object whose flags are the same (all but the lab libraries).
find_program(RASTERLAB_CCACHE ccache)
if(RASTERLAB_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${RASTERLAB_CCACHE}")
endif()

# Determinism: GCC would otherwise fuse a*b+c into FMA and change float results.
add_compile_options(-ffp-contract=off)
if(RASTERLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(RASTERLAB_LINKER)
  add_link_options(-fuse-ld=${RASTERLAB_LINKER})
endif()

# Warnings: errors in trusted code (common/, solutions/, apps, tests); plain warnings
# in student code, which is still being written.
# -Wrestrict is off: GCC 12 at -O3 reports false positives inside
# libstdc++'s std::string concatenation (GCC bug 105329).
set(RASTERLAB_STRICT_WARNINGS -Wall -Wextra -Wpedantic -Werror -Wno-restrict)
set(RASTERLAB_STUDENT_WARNINGS -Wall -Wextra -Wpedantic -Wno-unused-parameter)

# ---------------------------------------------------------------- dependencies (Debian 12 or 13)
find_package(glm REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs quality)
find_package(TinyGLTF REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
if(RASTERLAB_BUILD_TESTS)
  # Catch2 v3 (Debian 13: a compiled library) when present, else v2.13 (Debian 12: one
  # header). tests/CMakeLists.txt tells the sources which (RASTERLAB_CATCH2_MAJOR) and
  # tests/support/catch.hpp papers over the difference.
  find_package(Catch2 3 QUIET)
  if(NOT Catch2_FOUND)
    find_package(Catch2 2 REQUIRED)
  endif()
  string(REGEX MATCH "^[0-9]+" RASTERLAB_CATCH2_MAJOR "${Catch2_VERSION}")
  message(STATUS "rasterlab: Catch2 ${Catch2_VERSION}")
  include(CTest)
  include(Catch)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

include(cmake/Rasterlab.cmake)

add_subdirectory(common)
add_subdirectory(engine)

# ---------------------------------------------------------------- labs, in the notes' order
# labs.toml lists them: number, topic, the lower labs each uses, its libraries.
# rasterlab_add_lab (cmake/Rasterlab.cmake) skips a lab with no sources yet.
include(cmake/Registry.cmake)
rasterlab_add_registered_labs("${CMAKE_SOURCE_DIR}/labs.toml")

if(EXISTS "${CMAKE_SOURCE_DIR}/labs/apps/CMakeLists.txt")
  add_subdirectory(labs/apps)
endif()

if(RASTERLAB_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# `cmake --build … --target sync` writes labs/ skeletons from solutions/;
# `sync_check` fails when labs/ is stale.
if(EXISTS "${CMAKE_SOURCE_DIR}/solutions")
  add_custom_target(sync
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/skelgen.py
            --solutions ${CMAKE_SOURCE_DIR}/solutions --labs ${CMAKE_SOURCE_DIR}/labs
    COMMENT "Writing labs/ skeletons from solutions/")
  add_custom_target(sync_check
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/skelgen.py --check
            --solutions ${CMAKE_SOURCE_DIR}/solutions --labs ${CMAKE_SOURCE_DIR}/labs
    COMMENT "Checking that labs/ skeletons match solutions/")
endif()

# ---------------------------------------------------------------- figures
# One program runs every lab's registered figures (labs/NN_topic/figures*.cpp).
get_property(RASTERLAB_FIGURE_SOURCES GLOBAL PROPERTY RASTERLAB_FIGURE_SOURCES)
get_property(RASTERLAB_LAB_NUMBERS GLOBAL PROPERTY RASTERLAB_LAB_NUMBERS)
add_executable(rasterlab_figures labs/apps/figures_main.cpp ${RASTERLAB_FIGURE_SOURCES})
target_compile_options(rasterlab_figures PRIVATE ${RASTERLAB_STRICT_WARNINGS})
foreach(num IN LISTS RASTERLAB_LAB_NUMBERS)
  target_link_libraries(rasterlab_figures PRIVATE lab${num})
endforeach()
target_link_libraries(rasterlab_figures PRIVATE rasterlab_common)

# ---------------------------------------------------------------- checks
# `checks` builds what ctest runs (the test programs and the apps its tests
# call) and nothing else. `sanitizer_checks` is what ./lab test builds in the
# ASan preset: the test programs and rasterlab_inspect (the common.inspect.*
# tests); the end-to-end `apps` tests run in the release build only, and the
# figures program and the demos are not built there at all (minutes of
# compile that no sanitized test runs).
if(RASTERLAB_BUILD_TESTS)
  get_property(RASTERLAB_TEST_TARGETS GLOBAL PROPERTY RASTERLAB_TEST_TARGETS)
  add_custom_target(checks)
  add_custom_target(sanitizer_checks)
  foreach(t IN LISTS RASTERLAB_TEST_TARGETS ITEMS rasterlab_inspect rasterlab_render rasterlab_bench checks_view)
    if(TARGET ${t})
      add_dependencies(checks ${t})
    endif()
  endforeach()
  foreach(t IN LISTS RASTERLAB_TEST_TARGETS ITEMS rasterlab_inspect)
    if(TARGET ${t})
      add_dependencies(sanitizer_checks ${t})
    endif()
  endforeach()
endif()
