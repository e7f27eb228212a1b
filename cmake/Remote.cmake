# The grader's split test programs (grader/remote/README.md). With
# RASTERLAB_REMOTE_LABS=ON (the grader's trees: grader/build.py), a student lab that has
# grader/remote/calls/labNN.inc is tested by two programs:
#
#   test_labNN    the tests, linked with labNN_stubs: a definition of every student
#                 function that sends the call to the lab server, and the lab's given
#                 files; no object compiled from the student's files;
#   labNN_server  the student's lab library (and what it links), answering those calls.
#
# The verdict is the test program's. Every other build (release, debug, a student's
# ./lab test) links the tests with the lab library as before: one process.

option(RASTERLAB_REMOTE_LABS "Test student labs through a lab server (the grader's trees)" OFF)

if(RASTERLAB_REMOTE_LABS)
  add_library(rasterlab_remote_frames STATIC ${CMAKE_SOURCE_DIR}/grader/remote/frames.cpp)
  target_include_directories(rasterlab_remote_frames PUBLIC "${CMAKE_SOURCE_DIR}/grader")
  target_link_libraries(rasterlab_remote_frames PUBLIC rasterlab_common glm::glm)
  target_compile_options(rasterlab_remote_frames PRIVATE ${RASTERLAB_STRICT_WARNINGS})
endif()

# rasterlab_remote_faces(): sets the global property RASTERLAB_LAB<NN>_FACE of every lab to
# what a test program links for it: labNN, or labNN_stubs when the lab is a student's
# and is split. Adds the stubs libraries, the table objects and the lab servers.
function(rasterlab_remote_faces)
  get_property(nums GLOBAL PROPERTY RASTERLAB_LAB_NUMBERS)
  foreach(num IN LISTS nums)
    get_property(student GLOBAL PROPERTY RASTERLAB_LAB${num}_STUDENT)
    set(calls "${CMAKE_SOURCE_DIR}/grader/remote/calls/lab${num}.inc")
    set_property(DIRECTORY "${CMAKE_SOURCE_DIR}" APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${calls}")
    if(RASTERLAB_REMOTE_LABS AND student AND EXISTS "${calls}")
      set_property(GLOBAL PROPERTY RASTERLAB_LAB${num}_SPLIT TRUE)
    else()
      set_property(GLOBAL PROPERTY RASTERLAB_LAB${num}_SPLIT FALSE)
    endif()
  endforeach()
  foreach(num IN LISTS nums)
    get_property(split GLOBAL PROPERTY RASTERLAB_LAB${num}_SPLIT)
    if(NOT split)
      set_property(GLOBAL PROPERTY RASTERLAB_LAB${num}_FACE lab${num})
      continue()
    endif()
    get_property(deps GLOBAL PROPERTY RASTERLAB_LAB${num}_DEPENDS)
    get_property(link GLOBAL PROPERTY RASTERLAB_LAB${num}_LINK)
    get_property(given GLOBAL PROPERTY RASTERLAB_LAB${num}_GIVEN)
    set(calls "${CMAKE_SOURCE_DIR}/grader/remote/calls/lab${num}.inc")
    # The test program's side: stubs, the client, the lab's trusted given files.
    add_library(lab${num}_stubs STATIC
      ${CMAKE_SOURCE_DIR}/grader/remote/stubs.cpp ${CMAKE_SOURCE_DIR}/grader/remote/client.cpp ${given})
    target_compile_definitions(lab${num}_stubs PRIVATE RASTERLAB_REMOTE_CALLS="${calls}")
    target_include_directories(lab${num}_stubs PUBLIC "${CMAKE_SOURCE_DIR}/labs")
    target_link_libraries(lab${num}_stubs PUBLIC rasterlab_common rasterlab_engine rasterlab_remote_frames ${link})
    target_compile_options(lab${num}_stubs PRIVATE ${RASTERLAB_STRICT_WARNINGS})
    foreach(dep IN LISTS deps)
      get_property(dep_face GLOBAL PROPERTY RASTERLAB_LAB${dep}_FACE)
      target_link_libraries(lab${num}_stubs PUBLIC ${dep_face})
    endforeach()
    set_property(GLOBAL PROPERTY RASTERLAB_LAB${num}_FACE lab${num}_stubs)
    # The lab server's side: this lab's table, once per lab (every server that holds the
    # lab's code links it).
    add_library(lab${num}_table OBJECT ${CMAKE_SOURCE_DIR}/grader/remote/table.cpp)
    target_compile_definitions(lab${num}_table PRIVATE RASTERLAB_REMOTE_CALLS="${calls}")
    target_include_directories(lab${num}_table PRIVATE "${CMAKE_SOURCE_DIR}/grader")
    target_link_libraries(lab${num}_table PRIVATE lab${num})
    target_compile_options(lab${num}_table PRIVATE ${RASTERLAB_STRICT_WARNINGS})
  endforeach()
  # One server per split lab: its own code and every split lab below it that it uses
  # (a cumulative grading calls the student's lower labs too).
  foreach(num IN LISTS nums)
    get_property(split GLOBAL PROPERTY RASTERLAB_LAB${num}_SPLIT)
    if(NOT split)
      continue()
    endif()
    set(tables "")
    set(todo ${num})
    set(seen "")
    while(todo)
      list(POP_FRONT todo n)
      if(n IN_LIST seen)
        continue()
      endif()
      list(APPEND seen ${n})
      get_property(s GLOBAL PROPERTY RASTERLAB_LAB${n}_SPLIT)
      if(s)
        list(APPEND tables $<TARGET_OBJECTS:lab${n}_table>)
      endif()
      get_property(d GLOBAL PROPERTY RASTERLAB_LAB${n}_DEPENDS)
      list(APPEND todo ${d})
    endwhile()
    add_executable(lab${num}_server
      ${CMAKE_SOURCE_DIR}/grader/remote/server_main.cpp ${CMAKE_SOURCE_DIR}/grader/remote/server.cpp
      ${CMAKE_SOURCE_DIR}/grader/server/serve.cpp ${tables})
    target_include_directories(lab${num}_server PRIVATE "${CMAKE_SOURCE_DIR}/grader")
    # (serve.cpp's Catch2 flags are passed along to a child that ignores them)
    target_compile_definitions(lab${num}_server PRIVATE RASTERLAB_CATCH2_MAJOR=${RASTERLAB_CATCH2_MAJOR})
    target_link_libraries(lab${num}_server PRIVATE lab${num} rasterlab_remote_frames)
    target_compile_options(lab${num}_server PRIVATE ${RASTERLAB_STRICT_WARNINGS})
  endforeach()
endfunction()
