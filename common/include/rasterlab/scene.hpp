#pragma once
// Scene: plain data for what a glTF 2.0 file describes (meshes, materials,
// textures, cameras, lights, a node tree). No tinygltf type appears here; the
// loader (gltf.hpp) fills these structs and checks them, so code that reads a
// Scene can trust every index in it.
//
// Texture-coordinate convention (pinned by tests/common/test_gltf_load.cpp):
//   uv (0,0) is the BOTTOM-left corner of a texture image, u grows to the right
//   and v grows UP. Pixel row 0 of an Image is the bottom row (image.hpp), so
//   texel (x, y) of a W x H image covers u in [x/W, (x+1)/W], v in [y/H, (y+1)/H]
//   and a sampler needs no flip: row = v * H.
//   This is OpenGL's convention (t = 0 is the first row uploaded = our row 0),
//   so the benchmark scene's uvs are used as the spec gives them.
//   glTF instead puts uv (0,0) at the TOP-left (its first stored row). Like
//   every flip in this project it happens once, at file I/O: load_gltf stores
//   v = 1 - v_gltf and flips image rows; write_glb undoes both. (1 - (1 - v)
//   is exact for v in [0.5, 1] and for short dyadic values like j/256; other
//   values may move by one float ulp of 1.0, about 6e-8, on a round trip.)
//
// Tangents (when present) are glTF's: xyz along +u, w = +-1 so that
// bitangent = cross(normal, tangent.xyz) * w points along +v of our convention,
// i.e. toward the top of the image, which is where a normal map's +Y points.
//
// Base-colour texels are stored as the file's raw sRGB-encoded bytes; decoding
// to linear belongs to whoever samples them (normal maps are not sRGB).
//
// The node tree keeps glTF's translation / rotation / scale separate (or the
// raw matrix when the file gives one). Building a node's model matrix from them
// is a Lab 2 task, so common does not offer it except node_local_matrix_glm()
// below, which uses GLM and exists for tools and tests only.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <glm/ext/matrix_transform.hpp>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "rasterlab/image.hpp"

namespace rasterlab {

inline constexpr float kUnset = std::numeric_limits<float>::infinity();

// One triangle list. Indices are always present: a non-indexed glTF primitive
// gets 0..n-1, and glTF triangle strips and fans are converted to lists (their
// winding follows the glTF spec, so front faces stay counter-clockwise).
// normals / uvs / tangents are empty when the file has none; otherwise they
// have exactly positions.size() entries.
struct Primitive {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> uvs;       // TEXCOORD_0, in the convention above
    std::vector<glm::vec4> tangents;
    std::vector<std::uint32_t> indices;  // 3 per triangle, counter-clockwise = front
    int material = -1;                   // index into Scene::materials, -1 = default
};

struct Mesh {
    std::string name;
    std::vector<Primitive> primitives;
};

enum class Wrap { repeat, clamp_to_edge, mirrored_repeat };
// `unset`: the file names no filter; the renderer picks its default.
enum class Filter {
    unset,
    nearest,
    linear,
    nearest_mipmap_nearest,
    linear_mipmap_nearest,
    nearest_mipmap_linear,
    linear_mipmap_linear,
};

struct Sampler {
    Wrap wrap_s = Wrap::repeat, wrap_t = Wrap::repeat;
    Filter mag = Filter::unset, min = Filter::unset;
};

// RGBA, 8 bits per channel, 4 channels, row 0 = bottom.
struct TextureImage {
    std::string name;
    Image8 pixels;
};

struct Texture {
    int image = -1;  // index into Scene::images; -1 when the file's image could not be used
    Sampler sampler;
};

enum class AlphaMode { opaque, mask, blend };

struct Material {
    std::string name;
    glm::vec4 base_color_factor{1.0f};
    int base_color_texture = -1;  // index into Scene::textures
    int base_color_texcoord = 0;  // only set 0 is loaded (see Scene::unsupported)
    int normal_texture = -1;
    float normal_scale = 1.0f;
    float metallic = 1.0f, roughness = 1.0f;
    glm::vec3 emissive{0.0f};
    bool double_sided = false;
    bool unlit = false;  // KHR_materials_unlit
    AlphaMode alpha_mode = AlphaMode::opaque;
    float alpha_cutoff = 0.5f;
};

// A glTF camera looks down its node's local -Z with +Y up.
struct Camera {
    enum class Type { perspective, orthographic };
    std::string name;
    Type type = Type::perspective;
    float yfov = 0.0f;    // radians (perspective)
    float aspect = 0.0f;  // width / height; 0 = unset (use the viewport's)
    float znear = 0.0f;
    float zfar = kUnset;  // +inf = unset (infinite perspective)
    float xmag = 0.0f, ymag = 0.0f;  // half extents (orthographic)
};

// KHR_lights_punctual. A light shines down its node's local -Z (directional, spot).
struct Light {
    enum class Type { directional, point, spot };
    std::string name;
    Type type = Type::point;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;  // point/spot: candela (E = I / d^2), directional: lux
    float range = kUnset;    // +inf = unset
    float inner_cone = 0.0f, outer_cone = 0.7853981634f;  // radians (spot)
};

struct Node {
    std::string name;
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // GLM order (w, x, y, z); glTF stores x, y, z, w
    glm::vec3 scale{1.0f};
    std::optional<glm::mat4> matrix;  // set when the file gives a matrix instead of TRS
    int mesh = -1, camera = -1, light = -1;
    std::vector<int> children;
};

struct Scene {
    std::string source;  // the file it came from, or "procedural:..."
    std::vector<Mesh> meshes;
    std::vector<Material> materials;
    std::vector<Texture> textures;
    std::vector<TextureImage> images;
    std::vector<Camera> cameras;
    std::vector<Light> lights;
    std::vector<Node> nodes;  // a forest: every node has at most one parent, no cycles
    std::vector<int> roots;   // the nodes of the file's default scene, in file order
    // Features present in the file but ignored, e.g. "animations", "skins",
    // "KHR_texture_transform". One entry per feature, sorted.
    std::vector<std::string> unsupported;
};

// ---------------------------------------------------------------- stats
inline std::size_t triangle_count(const Primitive& p) { return p.indices.size() / 3; }
inline std::size_t vertex_count(const Primitive& p) { return p.positions.size(); }
inline std::size_t triangle_count(const Mesh& m) {
    std::size_t n = 0;
    for (const Primitive& p : m.primitives) n += triangle_count(p);
    return n;
}
inline std::size_t vertex_count(const Mesh& m) {
    std::size_t n = 0;
    for (const Primitive& p : m.primitives) n += vertex_count(p);
    return n;
}
// Over the meshes as stored (a mesh used by two nodes counts once).
inline std::size_t triangle_count(const Scene& s) {
    std::size_t n = 0;
    for (const Mesh& m : s.meshes) n += triangle_count(m);
    return n;
}
inline std::size_t vertex_count(const Scene& s) {
    std::size_t n = 0;
    for (const Mesh& m : s.meshes) n += vertex_count(m);
    return n;
}

// Local matrix of a node via GLM (T * R * S, or the stored matrix). For tools
// and tests; the labs build it themselves (Lab 2). glm::translate and glm::scale
// of the identity give the same bits as T and S written out entry by entry,
// except the sign of an exact zero: with a negative scale, glm::scale's 0·s is
// -0, which can reach zero entries of the product (equal under ==; no scene of
// the tests or the benchmark mirrors). tests/common/test_scene_matrix.cpp checks it.
inline glm::mat4 node_local_matrix_glm(const Node& n) {
    if (n.matrix) return *n.matrix;
    const glm::mat4 id(1.0f);
    return glm::translate(id, n.translation) * glm::mat4_cast(n.rotation) * glm::scale(id, n.scale);
}

}  // namespace rasterlab
