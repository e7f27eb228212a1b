# rasterlab_engine: the machinery that is not the lesson: the tiled pipeline
# (tiles.hpp: TileGrid, Binner, for_each_tile), the render plan (render_plan.hpp),
# the depth buffer, the work counters, and the reference build's fast paths. It
# stands on common/ and calls the labs' contract functions from its templates; its
# compiled part (src/) includes no lab.
file(GLOB RASTERLAB_ENGINE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(rasterlab_engine STATIC ${RASTERLAB_ENGINE_SOURCES})
target_include_directories(rasterlab_engine PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(rasterlab_engine PUBLIC rasterlab_common PRIVATE fmt::fmt)
target_compile_options(rasterlab_engine PRIVATE ${RASTERLAB_STRICT_WARNINGS})
