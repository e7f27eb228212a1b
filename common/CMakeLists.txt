# rasterlab_common: the machinery every lab stands on. No lesson content here, and
# no include of labs/.
file(GLOB RASTERLAB_COMMON_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(rasterlab_common STATIC ${RASTERLAB_COMMON_SOURCES})
target_include_directories(rasterlab_common PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(rasterlab_common
  PUBLIC glm::glm fmt::fmt Threads::Threads
  PRIVATE TinyGLTF::TinyGLTF ${OpenCV_LIBS} ${CMAKE_DL_LIBS})
target_include_directories(rasterlab_common PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/codec")
target_include_directories(rasterlab_common SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_options(rasterlab_common PRIVATE ${RASTERLAB_STRICT_WARNINGS})
target_compile_definitions(rasterlab_common PUBLIC GLM_ENABLE_EXPERIMENTAL)
# PRIVATE: only assets.cpp reads it (rasterlab/assets.hpp), so no lab's object holds the path.
target_compile_definitions(rasterlab_common PRIVATE RASTERLAB_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/assets")

# The image codec: OpenImageIO in a module beside the programs (bin/), loaded by
# image_io.cpp on the first image read or write, so that a program which never touches
# an image file never loads OpenImageIO's ~260 libraries (codec/codec.hpp).
add_library(rasterlab_image_codec MODULE codec/oiio_codec.cpp)
set_target_properties(rasterlab_image_codec PROPERTIES
  OUTPUT_NAME rasterlab_image_codec PREFIX lib
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(rasterlab_image_codec PRIVATE OpenImageIO::OpenImageIO)
target_compile_options(rasterlab_image_codec PRIVATE ${RASTERLAB_STRICT_WARNINGS})
# Every program that links common finds the module built beside it.
add_dependencies(rasterlab_common rasterlab_image_codec)
