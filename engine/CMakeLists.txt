# rasterlab_engine: the machinery that is not the lesson (the renderer's stages
# around the labs' functions, and the reference build's fast paths). Header-only
# for now; it stands on common/ and calls the labs' contract functions.
add_library(rasterlab_engine INTERFACE)
target_include_directories(rasterlab_engine INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(rasterlab_engine INTERFACE rasterlab_common)
