// write_glb: rasterlab::Scene -> one self-contained .glb via tinygltf.
// Geometry goes into the single BIN buffer (one tightly packed bufferView per
// accessor, all 4-byte types, so alignment holds); images are embedded as PNG
// data URIs by tinygltf's stb writer. uv v and image rows are flipped back to
// glTF's top-left origin (see scene.hpp).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <limits>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "rasterlab/error.hpp"
#include "rasterlab/gltf.hpp"

namespace rasterlab {
namespace {

namespace tg = tinygltf;

[[noreturn]] void bad_scene(const std::string& reason) {
    throw Error("write_glb: invalid scene: " + reason);
}

// A node's KHR_lights_punctual reference. tinygltf 2.7 (Debian 12) writes a node's
// `extensions` as given; 2.8 and later (Debian 13: 2.9) have tg::Node::light, write the
// extension from it and remove one found in `extensions` while `light` is -1. So both.
template <class TgNode>
void set_node_light(TgNode& tn, int light) {
    tg::Value::Object o;
    o["light"] = tg::Value(light);
    tn.extensions["KHR_lights_punctual"] = tg::Value(o);
    if constexpr (requires(TgNode& t) { t.light = light; }) tn.light = light;
}

class Writer {
public:
    explicit Writer(tg::Model& m) : m_(m) { m_.buffers.emplace_back(); }

    // Appends `count` elements of `ncomp` 4-byte components; returns the accessor index.
    int add(const void* data, std::size_t count, int type, int ncomp, int ctype, int target,
            const std::vector<double>& mn = {}, const std::vector<double>& mx = {}) {
        std::vector<unsigned char>& buf = m_.buffers[0].data;
        const std::size_t bytes = count * static_cast<std::size_t>(ncomp) * 4;
        tg::BufferView bv;
        bv.buffer = 0;
        bv.byteOffset = buf.size();
        bv.byteLength = bytes;
        bv.target = target;
        const auto* p = static_cast<const unsigned char*>(data);
        buf.insert(buf.end(), p, p + bytes);
        m_.bufferViews.push_back(bv);
        tg::Accessor a;
        a.bufferView = static_cast<int>(m_.bufferViews.size() - 1);
        a.byteOffset = 0;
        a.componentType = ctype;
        a.type = type;
        a.count = count;
        a.minValues = mn;
        a.maxValues = mx;
        m_.accessors.push_back(a);
        return static_cast<int>(m_.accessors.size() - 1);
    }

private:
    tg::Model& m_;
};

int wrap_code(Wrap w) {
    switch (w) {
        case Wrap::clamp_to_edge: return TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
        case Wrap::mirrored_repeat: return TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT;
        default: return TINYGLTF_TEXTURE_WRAP_REPEAT;
    }
}

int filter_code(Filter f) {
    switch (f) {
        case Filter::nearest: return TINYGLTF_TEXTURE_FILTER_NEAREST;
        case Filter::linear: return TINYGLTF_TEXTURE_FILTER_LINEAR;
        case Filter::nearest_mipmap_nearest: return TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST;
        case Filter::linear_mipmap_nearest: return TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST;
        case Filter::nearest_mipmap_linear: return TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR;
        case Filter::linear_mipmap_linear: return TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
        default: return -1;
    }
}

bool check_index(int i, std::size_t n) { return i == -1 || (i >= 0 && static_cast<std::size_t>(i) < n); }

void add_used(tg::Model& m, const std::string& ext) {
    for (const std::string& e : m.extensionsUsed)
        if (e == ext) return;
    m.extensionsUsed.push_back(ext);
}

void write_meshes(tg::Model& model, Writer& w, const Scene& s) {
    for (std::size_t mi = 0; mi < s.meshes.size(); ++mi) {
        const Mesh& mesh = s.meshes[mi];
        tg::Mesh tm;
        tm.name = mesh.name;
        for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
            const Primitive& p = mesh.primitives[pi];
            const std::string where = "mesh " + std::to_string(mi) + " primitive " + std::to_string(pi);
            const std::size_t n = p.positions.size();
            if ((!p.normals.empty() && p.normals.size() != n) || (!p.uvs.empty() && p.uvs.size() != n) ||
                (!p.tangents.empty() && p.tangents.size() != n))
                bad_scene(where + ": attribute arrays differ in length");
            if (p.indices.size() % 3 != 0) bad_scene(where + ": index count is not a multiple of 3");
            for (std::uint32_t k : p.indices)
                if (k >= n) bad_scene(where + ": index " + std::to_string(k) + " >= vertex count " + std::to_string(n));
            if (!check_index(p.material, s.materials.size())) bad_scene(where + ": material out of range");

            tg::Primitive tp;
            tp.mode = TINYGLTF_MODE_TRIANGLES;
            tp.material = p.material;
            // glTF requires min/max on POSITION.
            std::vector<double> mn(3, std::numeric_limits<double>::infinity()), mx(3, -std::numeric_limits<double>::infinity());
            for (const glm::vec3& q : p.positions)
                for (int c = 0; c < 3; ++c) {
                    mn[static_cast<std::size_t>(c)] = std::min(mn[static_cast<std::size_t>(c)], double(q[c]));
                    mx[static_cast<std::size_t>(c)] = std::max(mx[static_cast<std::size_t>(c)], double(q[c]));
                }
            if (n == 0) mn = mx = {0.0, 0.0, 0.0};
            tp.attributes["POSITION"] = w.add(p.positions.data(), n, TINYGLTF_TYPE_VEC3, 3, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                              TINYGLTF_TARGET_ARRAY_BUFFER, mn, mx);
            if (!p.normals.empty())
                tp.attributes["NORMAL"] = w.add(p.normals.data(), n, TINYGLTF_TYPE_VEC3, 3,
                                                TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER);
            if (!p.uvs.empty()) {
                std::vector<glm::vec2> uv(p.uvs);
                for (glm::vec2& t : uv) t.y = 1.0f - t.y;  // back to glTF's top-left origin
                tp.attributes["TEXCOORD_0"] = w.add(uv.data(), n, TINYGLTF_TYPE_VEC2, 2, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                                    TINYGLTF_TARGET_ARRAY_BUFFER);
            }
            if (!p.tangents.empty())
                tp.attributes["TANGENT"] = w.add(p.tangents.data(), n, TINYGLTF_TYPE_VEC4, 4,
                                                 TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER);
            tp.indices = w.add(p.indices.data(), p.indices.size(), TINYGLTF_TYPE_SCALAR, 1,
                               TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
            tm.primitives.push_back(tp);
        }
        model.meshes.push_back(tm);
    }
}

void write_materials(tg::Model& model, const Scene& s) {
    for (const TextureImage& ti : s.images) {
        const Image8& px = ti.pixels;
        if (px.empty()) bad_scene("image '" + ti.name + "' is empty");
        tg::Image im;
        im.name = ti.name;
        im.mimeType = "image/png";  // makes tinygltf's writer encode PNG and embed it
        im.width = px.width();
        im.height = px.height();
        im.component = px.channels();
        im.bits = 8;
        im.pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
        const std::size_t row = static_cast<std::size_t>(px.width()) * static_cast<std::size_t>(px.channels());
        im.image.resize(row * static_cast<std::size_t>(px.height()));
        for (int y = 0; y < px.height(); ++y)  // files store the top row first
            std::memcpy(&im.image[static_cast<std::size_t>(px.height() - 1 - y) * row], px.pixel(0, y), row);
        model.images.push_back(std::move(im));
    }
    for (const Texture& t : s.textures) {
        if (!check_index(t.image, s.images.size())) bad_scene("texture image out of range");
        tg::Sampler ts;
        ts.wrapS = wrap_code(t.sampler.wrap_s);
        ts.wrapT = wrap_code(t.sampler.wrap_t);
        ts.magFilter = filter_code(t.sampler.mag);
        ts.minFilter = filter_code(t.sampler.min);
        model.samplers.push_back(ts);
        tg::Texture tt;
        tt.source = t.image;
        tt.sampler = static_cast<int>(model.samplers.size() - 1);
        model.textures.push_back(tt);
    }
    for (const Material& m : s.materials) {
        if (!check_index(m.base_color_texture, s.textures.size()) || !check_index(m.normal_texture, s.textures.size()))
            bad_scene("material '" + m.name + "': texture out of range");
        tg::Material tm;
        tm.name = m.name;
        tm.pbrMetallicRoughness.baseColorFactor = {m.base_color_factor.r, m.base_color_factor.g, m.base_color_factor.b,
                                                   m.base_color_factor.a};
        tm.pbrMetallicRoughness.baseColorTexture.index = m.base_color_texture;
        tm.pbrMetallicRoughness.baseColorTexture.texCoord = m.base_color_texcoord;
        tm.pbrMetallicRoughness.metallicFactor = m.metallic;
        tm.pbrMetallicRoughness.roughnessFactor = m.roughness;
        tm.normalTexture.index = m.normal_texture;
        tm.normalTexture.scale = m.normal_scale;
        tm.emissiveFactor = {m.emissive.r, m.emissive.g, m.emissive.b};
        tm.doubleSided = m.double_sided;
        tm.alphaMode = m.alpha_mode == AlphaMode::mask ? "MASK" : m.alpha_mode == AlphaMode::blend ? "BLEND" : "OPAQUE";
        tm.alphaCutoff = m.alpha_cutoff;
        if (m.unlit) {
            tm.extensions["KHR_materials_unlit"] = tg::Value(tg::Value::Object());
            add_used(model, "KHR_materials_unlit");
        }
        model.materials.push_back(tm);
    }
}

void write_nodes(tg::Model& model, const Scene& s) {
    for (const Camera& c : s.cameras) {
        tg::Camera tc;
        tc.name = c.name;
        if (c.type == Camera::Type::perspective) {
            tc.type = "perspective";
            tc.perspective.yfov = c.yfov;
            tc.perspective.aspectRatio = c.aspect;
            tc.perspective.znear = c.znear;
            tc.perspective.zfar = std::isinf(c.zfar) ? 0.0 : double(c.zfar);  // 0 = infinite for tinygltf
        } else {
            tc.type = "orthographic";
            tc.orthographic.xmag = c.xmag;
            tc.orthographic.ymag = c.ymag;
            tc.orthographic.znear = c.znear;
            tc.orthographic.zfar = c.zfar;
        }
        model.cameras.push_back(tc);
    }
    for (const Light& l : s.lights) {
        tg::Light tl;
        tl.name = l.name;
        tl.type = l.type == Light::Type::directional ? "directional" : l.type == Light::Type::spot ? "spot" : "point";
        tl.color = {l.color.r, l.color.g, l.color.b};
        tl.intensity = l.intensity;
        tl.range = std::isinf(l.range) ? 0.0 : double(l.range);  // 0 = unset for tinygltf
        tl.spot.innerConeAngle = l.inner_cone;
        tl.spot.outerConeAngle = l.outer_cone;
        model.lights.push_back(tl);
    }
    if (!s.lights.empty()) add_used(model, "KHR_lights_punctual");
    for (std::size_t i = 0; i < s.nodes.size(); ++i) {
        const Node& n = s.nodes[i];
        if (!check_index(n.mesh, s.meshes.size()) || !check_index(n.camera, s.cameras.size()) ||
            !check_index(n.light, s.lights.size()))
            bad_scene("node " + std::to_string(i) + ": mesh, camera or light out of range");
        tg::Node tn;
        tn.name = n.name;
        tn.mesh = n.mesh;
        tn.camera = n.camera;
        if (n.matrix) {
            tn.matrix.resize(16);
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r) tn.matrix[static_cast<std::size_t>(c * 4 + r)] = (*n.matrix)[c][r];
        } else {
            tn.translation = {n.translation.x, n.translation.y, n.translation.z};
            tn.rotation = {n.rotation.x, n.rotation.y, n.rotation.z, n.rotation.w};  // glTF order x, y, z, w
            tn.scale = {n.scale.x, n.scale.y, n.scale.z};
        }
        if (n.light >= 0) set_node_light(tn, n.light);
        for (int c : n.children) {
            if (!check_index(c, s.nodes.size()) || c < 0) bad_scene("node " + std::to_string(i) + ": child out of range");
            tn.children.push_back(c);
        }
        model.nodes.push_back(tn);
    }
    tg::Scene ts;
    for (int r : s.roots) {
        if (!check_index(r, s.nodes.size()) || r < 0) bad_scene("root out of range");
        ts.nodes.push_back(r);
    }
    model.scenes.push_back(ts);
    model.defaultScene = 0;
}

}  // namespace

void write_glb(const std::filesystem::path& path, const Scene& scene) {
    tg::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "rasterlab";
    Writer w(model);
    write_meshes(model, w, scene);
    write_materials(model, scene);
    write_nodes(model, scene);

    // Serialise to memory and write the file ourselves: tinygltf's file writer
    // does not report a failed open or write.
    tg::TinyGLTF ctx;
    std::ostringstream bytes;
    if (!ctx.WriteGltfSceneToStream(&model, bytes, false, true))
        throw Error("write_glb: tinygltf could not serialise the scene for " + path.string());
    const std::string data = bytes.str();
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path.string(), "cannot open file for writing");
    out.write(data.data(), static_cast<std::streamsize>(data.size()));
    out.close();
    if (!out) throw InputError(path.string(), "write error");
}

}  // namespace rasterlab
