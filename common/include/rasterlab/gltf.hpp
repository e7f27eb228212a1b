#pragma once
// glTF 2.0 files <-> Scene (scene.hpp), through Debian's shared libtinygltf.
//
// load_gltf reads .gltf (external files and data: URIs) and .glb (chosen by
// the file's magic bytes, not its name). Every problem with the file is a
// rasterlab::InputError(path, reason) with one precise reason, e.g.
//   "mesh 'M' primitive 0: index 17 >= vertex count 8"
//   "mesh 'M' primitive 0: position 3 is NaN"
//   "mesh 'X' primitive 0: mode LINES is not supported (triangles only)"
// What is an error and what is only listed in Scene::unsupported:
//   errors (geometry or references would be wrong): bad/truncated JSON or GLB,
//     missing buffers or images, no meshes, a default scene without any mesh,
//     out-of-range indices of any kind, accessors outside their buffer,
//     sparse accessors, POINTS/LINES, missing POSITION, wrong accessor
//     types or component types, non-finite attribute values, index counts not
//     a multiple of 3, attribute counts that differ, node cycles or shared
//     children, KHR_draco_mesh_compression, EXT_meshopt_compression,
//     KHR_mesh_quantization, and any extensionsRequired entry other than
//     KHR_lights_punctual and KHR_materials_unlit.
//   listed and ignored (the geometry is still the file's rest pose):
//     animations, skins (JOINTS_/WEIGHTS_), morph targets, COLOR_0, texture
//     coordinate sets other than 0, KHR_texture_transform, KHR_materials_*
//     other than unlit, occlusion / emissive / metallic-roughness textures,
//     multiple scenes (only the default one is used), and any other
//     extension that is used but not required.
//
// write_glb writes positions, normals, uvs, tangents, indices (uint32),
// materials (factors, base-colour and normal texture references, unlit),
// textures with samplers, images (embedded as PNG data URIs by tinygltf's stb
// writer), cameras, KHR_lights_punctual lights, nodes with TRS or matrix, and
// one scene of Scene::roots. A failure to write is an InputError naming the
// output path; a Scene with dangling indices is a rasterlab::Error.
#include <filesystem>

#include "rasterlab/scene.hpp"

namespace rasterlab {

Scene load_gltf(const std::filesystem::path& path);

void write_glb(const std::filesystem::path& path, const Scene& scene);

}  // namespace rasterlab
