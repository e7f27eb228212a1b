# Helpers that pick, per lab, where its function bodies come from.
#
# A lab NN_topic has one contract header, labs/NN_topic/topic.hpp (always taken from
# this source tree, so a submission cannot change the contract), and one or more
# body files. The reference bodies are solutions/NN_topic/*.cpp; the student's are
# the files of the same names in ${RASTERLAB_LABS_DIR}/NN_topic/. The library target
# is `labNN` in either variant, so every test and demo links exactly one variant.

set(RASTERLAB_HAVE_SOLUTIONS OFF)
if(EXISTS "${CMAKE_SOURCE_DIR}/solutions")
  set(RASTERLAB_HAVE_SOLUTIONS ON)
endif()

# TRUE when lab NUM is compiled from the student folder.
function(rasterlab_lab_is_student NUM OUT)
  set(result FALSE)
  if(NOT RASTERLAB_HAVE_SOLUTIONS OR RASTERLAB_STUDENT_LABS STREQUAL "all")
    set(result TRUE)
  elseif(NOT RASTERLAB_STUDENT_LABS STREQUAL "none")
    math(EXPR n "${NUM}")  # "03" -> 3
    foreach(item IN LISTS RASTERLAB_STUDENT_LABS)
      math(EXPR m "${item}")
      if(n EQUAL m)
        set(result TRUE)
      endif()
    endforeach()
  endif()
  set(${OUT} ${result} PARENT_SCOPE)
endfunction()

# RASTERLAB_PCH (the grader's trees): a precompiled header for the student library
# TARGET of lab DIR. It holds the headers the reference bodies of the lab include
# (solutions/DIR/*.cpp; in a student release, which has none, the lab's contract
# header labs/NN_topic/topic.hpp), so parsing the headers (about half of a body's
# compile time) is done once per tree, not once per submission. Only headers are
# taken: .inc fragments (included inside functions) and intrinsics headers are not;
# a quoted name must exist in labs/ or common/include. The PCH is force-included
# first, so a body compiles as if it began with these includes (a missing #include
# of one of them goes unnoticed; a macro defined before an #include cannot change a
# header already included).
function(rasterlab_lab_pch TARGET DIR)
  if(RASTERLAB_HAVE_SOLUTIONS)
    file(GLOB scan "${CMAKE_SOURCE_DIR}/solutions/${DIR}/*.cpp")
  else()
    string(REGEX REPLACE "^[0-9]+_" "" topic "${DIR}")
    set(scan "")
    if(EXISTS "${CMAKE_SOURCE_DIR}/labs/${DIR}/${topic}.hpp")
      set(scan "${CMAKE_SOURCE_DIR}/labs/${DIR}/${topic}.hpp")
    endif()
  endif()
  if(scan)
    set_property(DIRECTORY "${CMAKE_SOURCE_DIR}" APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${scan})
  endif()
  set(headers "")
  foreach(f IN LISTS scan)
    if(f MATCHES "\\.hpp$")
      file(RELATIVE_PATH rel "${CMAKE_SOURCE_DIR}/labs" "${f}")
      list(APPEND headers "<${rel}>")
      continue()
    endif()
    file(STRINGS "${f}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
    foreach(line IN LISTS lines)
      if(NOT line MATCHES "#[ \t]*include[ \t]*([<\"])([^>\"]+)[>\"]")
        continue()
      endif()
      set(quote "${CMAKE_MATCH_1}")
      set(name "${CMAKE_MATCH_2}")
      if(name MATCHES "\\.inc$" OR name MATCHES "intrin\\.h$")
        continue()
      endif()
      if(quote STREQUAL "\"" AND NOT EXISTS "${CMAKE_SOURCE_DIR}/labs/${name}"
         AND NOT EXISTS "${CMAKE_SOURCE_DIR}/common/include/${name}")
        continue()
      endif()
      list(APPEND headers "<${name}>")
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES headers)
  if(headers)
    target_precompile_headers(${TARGET} PRIVATE ${headers})
  endif()
endfunction()

function(rasterlab_add_lab NUM TOPIC)
  cmake_parse_arguments(LAB "" "" "DEPENDS;LINK" ${ARGN})
  set(dir "${NUM}_${TOPIC}")
  rasterlab_lab_is_student(${NUM} student)
  # The body files: named by the reference when it exists.
  if(RASTERLAB_HAVE_SOLUTIONS)
    file(GLOB names RELATIVE "${CMAKE_SOURCE_DIR}/solutions/${dir}"
         CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/solutions/${dir}/*.cpp")
  else()
    file(GLOB names RELATIVE "${CMAKE_SOURCE_DIR}/labs/${dir}"
         CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/labs/${dir}/*.cpp")
    list(FILTER names EXCLUDE REGEX "^(demo|figures).*\\.cpp$|_given\\.cpp$")
  endif()
  if(NOT names)
    message(WARNING "lab ${NUM} ${TOPIC}: no sources yet; skipped")
    return()
  endif()
  if(student)
    set(root "${RASTERLAB_LABS_DIR}/${dir}")
    set(variant student)
  else()
    set(root "${CMAKE_SOURCE_DIR}/solutions/${dir}")
    set(variant reference)
  endif()
  set(sources "")
  foreach(name IN LISTS names)
    if(NOT EXISTS "${root}/${name}")
      message(FATAL_ERROR "lab ${NUM}: ${root}/${name} is missing")
    endif()
    list(APPEND sources "${root}/${name}")
  endforeach()
  # Given code (labs/NN_topic/*_given.cpp): helpers that are not tasks. Trusted: always
  # compiled from this source tree, never from the student folder or a submission.
  file(GLOB given CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/labs/${dir}/*_given.cpp")
  add_library(lab${NUM} STATIC ${sources} ${given})
  if(given)
    set_source_files_properties(${given} PROPERTIES COMPILE_OPTIONS "${RASTERLAB_STRICT_WARNINGS}")
  endif()
  target_include_directories(lab${NUM} PUBLIC "${CMAKE_SOURCE_DIR}/labs")
  target_link_libraries(lab${NUM} PUBLIC rasterlab_common rasterlab_engine)
  if(NOT student AND RASTERLAB_FAST_PATHS)
    # Users of this lab (the renderer in apps, figures, tests) may run the engine's
    # fast path of its functions instead (RASTERLAB_FAST_LABNN: engine/.../zbuffer.hpp, resolve.hpp): the same bits.
    target_compile_definitions(lab${NUM} INTERFACE RASTERLAB_FAST_LAB${NUM}=1)
  endif()
  foreach(dep IN LISTS LAB_DEPENDS)
    target_link_libraries(lab${NUM} PUBLIC lab${dep})
  endforeach()
  # Third-party libraries the lab's bodies use (e.g. OpenCV's DFT in lab 4).
  # PUBLIC, so tests and figures of the lab may check against them too.
  if(LAB_LINK)
    target_link_libraries(lab${NUM} PUBLIC ${LAB_LINK})
  endif()
  if(student)
    target_compile_options(lab${NUM} PRIVATE ${RASTERLAB_STUDENT_WARNINGS} ${RASTERLAB_STUDENT_OPT})
    if(RASTERLAB_PCH)
      rasterlab_lab_pch(lab${NUM} "${dir}")
      # A new submission never hits ccache, and ccache cannot cache objects built with a
      # PCH without sloppiness settings: it would only add its own preprocessing run.
      set_target_properties(lab${NUM} PROPERTIES CXX_COMPILER_LAUNCHER "")
    endif()
    if(RASTERLAB_STUDENT_COMPILE_LAUNCHER)
      # The grader's trees: every compile of the student's library runs in the grader's
      # compile sandbox (grader/cc_sandbox.py: the public tree only, time and size limits).
      set_target_properties(lab${NUM} PROPERTIES CXX_COMPILER_LAUNCHER "${RASTERLAB_STUDENT_COMPILE_LAUNCHER}")
    endif()
  else()
    target_compile_options(lab${NUM} PRIVATE ${RASTERLAB_STRICT_WARNINGS} ${RASTERLAB_REFERENCE_OPT})
  endif()
  message(STATUS "rasterlab: lab ${NUM} ${TOPIC}: ${variant} (${root})")

  # The demo, when the lab has one.
  if(EXISTS "${CMAKE_SOURCE_DIR}/labs/${dir}/demo.cpp")
    add_executable(demo_lab${NUM} "${CMAKE_SOURCE_DIR}/labs/${dir}/demo.cpp")
    target_link_libraries(demo_lab${NUM} PRIVATE lab${NUM})
    target_compile_options(demo_lab${NUM} PRIVATE ${RASTERLAB_STRICT_WARNINGS})
  endif()
  # Figure sources are compiled into the one `rasterlab_figures` program (labs/apps).
  file(GLOB figs CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/labs/${dir}/figures*.cpp")
  set_property(GLOBAL APPEND PROPERTY RASTERLAB_FIGURE_SOURCES ${figs})
  set_property(GLOBAL APPEND PROPERTY RASTERLAB_LAB_NUMBERS ${NUM})
  # For the grader's split test programs (grader/CMakeLists.txt): what the lab's stubs
  # library needs to stand in for lab${NUM}.
  set_property(GLOBAL PROPERTY RASTERLAB_LAB${NUM}_STUDENT ${student})
  set_property(GLOBAL PROPERTY RASTERLAB_LAB${NUM}_DEPENDS ${LAB_DEPENDS})
  set_property(GLOBAL PROPERTY RASTERLAB_LAB${NUM}_LINK ${LAB_LINK})
  set_property(GLOBAL PROPERTY RASTERLAB_LAB${NUM}_GIVEN ${given})
  set_property(GLOBAL PROPERTY RASTERLAB_LAB${NUM}_DIR "${dir}")
endfunction()
