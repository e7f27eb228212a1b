# rasterlab_common: the machinery every lab stands on. No lesson content here, and
# no include of labs/.
file(GLOB RASTERLAB_COMMON_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(rasterlab_common STATIC ${RASTERLAB_COMMON_SOURCES})
target_include_directories(rasterlab_common PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(rasterlab_common
  PUBLIC glm::glm fmt::fmt Threads::Threads
  PRIVATE OpenImageIO::OpenImageIO TinyGLTF::TinyGLTF ${OpenCV_LIBS})
target_include_directories(rasterlab_common SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_options(rasterlab_common PRIVATE ${RASTERLAB_STRICT_WARNINGS})
target_compile_definitions(rasterlab_common PUBLIC GLM_ENABLE_EXPERIMENTAL)
# PRIVATE: only assets.cpp reads it (rasterlab/assets.hpp), so no lab's object holds the path.
target_compile_definitions(rasterlab_common PRIVATE RASTERLAB_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/assets")
