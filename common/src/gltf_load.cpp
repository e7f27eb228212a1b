// load_gltf: glTF 2.0 (.gltf / .glb) -> rasterlab::Scene, with every index,
// byte range and value checked before use so a bad file is an InputError and
// never a crash. tinygltf does the JSON, base64, external files and image
// decoding; everything after parsing is checked here, because tinygltf 2.7
// checks few accessor and buffer bounds itself.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "rasterlab/error.hpp"
#include "rasterlab/gltf.hpp"

namespace rasterlab {
namespace {

namespace tg = tinygltf;

// ---------------------------------------------------------------- small helpers
std::string one_line(const std::string& s) {
    // tinygltf joins messages with '\n'; the project prints one line per error.
    std::string out;
    for (char c : s) {
        if (c == '\n' || c == '\r') {
            if (!out.empty() && out.back() != ' ') out += "; ";
        } else {
            out += c;
        }
    }
    while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
    return out;
}

std::string label(const char* kind, const std::string& name, std::size_t index) {
    if (name.empty()) return std::string(kind) + " " + std::to_string(index);
    return std::string(kind) + " '" + name + "'";
}

const char* mode_name(int mode) {
    switch (mode) {
        case TINYGLTF_MODE_POINTS: return "POINTS";
        case TINYGLTF_MODE_LINE: return "LINES";
        case TINYGLTF_MODE_LINE_LOOP: return "LINE_LOOP";
        case TINYGLTF_MODE_LINE_STRIP: return "LINE_STRIP";
        case TINYGLTF_MODE_TRIANGLES: return "TRIANGLES";
        case TINYGLTF_MODE_TRIANGLE_STRIP: return "TRIANGLE_STRIP";
        case TINYGLTF_MODE_TRIANGLE_FAN: return "TRIANGLE_FAN";
        default: return nullptr;
    }
}

std::string component_name(int ct) {
    switch (ct) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
        case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
        case TINYGLTF_COMPONENT_TYPE_INT: return "INT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
        case TINYGLTF_COMPONENT_TYPE_DOUBLE: return "DOUBLE";
        default: return "component type " + std::to_string(ct);
    }
}

std::string type_name(int t) {
    switch (t) {
        case TINYGLTF_TYPE_SCALAR: return "SCALAR";
        case TINYGLTF_TYPE_VEC2: return "VEC2";
        case TINYGLTF_TYPE_VEC3: return "VEC3";
        case TINYGLTF_TYPE_VEC4: return "VEC4";
        case TINYGLTF_TYPE_MAT2: return "MAT2";
        case TINYGLTF_TYPE_MAT3: return "MAT3";
        case TINYGLTF_TYPE_MAT4: return "MAT4";
        default: return "type " + std::to_string(t);
    }
}

int component_size(int ct) {
    switch (ct) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_INT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;  // DOUBLE is not a glTF 2.0 accessor type
    }
}

int component_count(int t) {
    switch (t) {
        case TINYGLTF_TYPE_SCALAR: return 1;
        case TINYGLTF_TYPE_VEC2: return 2;
        case TINYGLTF_TYPE_VEC3: return 3;
        case TINYGLTF_TYPE_VEC4: return 4;
        case TINYGLTF_TYPE_MAT2: return 4;
        case TINYGLTF_TYPE_MAT3: return 9;
        case TINYGLTF_TYPE_MAT4: return 16;
        default: return 0;
    }
}

// offset + (count-1)*stride + elem <= limit, without overflow.
bool range_fits(std::size_t offset, std::size_t count, std::size_t stride, std::size_t elem,
                std::size_t limit) {
    if (offset > limit) return false;
    if (count == 0) return true;
    if (elem > limit - offset) return false;
    const std::size_t room = limit - offset - elem;
    return count - 1 <= room / stride;
}

// ---------------------------------------------------------------- accessors
// A checked window onto an accessor's bytes. data == nullptr means the
// accessor has no bufferView, which glTF defines as all zeros.
struct View {
    const unsigned char* data = nullptr;
    std::size_t stride = 0, count = 0;
    int ctype = 0, ncomp = 0;
    bool normalized = false;

    double get(std::size_t i, int c) const {
        if (!data) return 0.0;
        const unsigned char* p = data + i * stride + static_cast<std::size_t>(c) * component_size(ctype);
        switch (ctype) {
            case TINYGLTF_COMPONENT_TYPE_FLOAT: {
                float f;
                std::memcpy(&f, p, 4);
                return f;
            }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
                double v = p[0];
                return normalized ? v / 255.0 : v;
            }
            case TINYGLTF_COMPONENT_TYPE_BYTE: {
                std::int8_t s;
                std::memcpy(&s, p, 1);
                return normalized ? std::max(s / 127.0, -1.0) : s;
            }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                std::uint16_t u;
                std::memcpy(&u, p, 2);
                return normalized ? u / 65535.0 : u;
            }
            case TINYGLTF_COMPONENT_TYPE_SHORT: {
                std::int16_t s;
                std::memcpy(&s, p, 2);
                return normalized ? std::max(s / 32767.0, -1.0) : s;
            }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
                std::uint32_t u;
                std::memcpy(&u, p, 4);
                return u;
            }
            case TINYGLTF_COMPONENT_TYPE_INT: {
                std::int32_t s;
                std::memcpy(&s, p, 4);
                return s;
            }
            default: return 0.0;
        }
    }
    float getf(std::size_t i, int c) const {
        if (!data) return 0.0f;
        if (ctype == TINYGLTF_COMPONENT_TYPE_FLOAT) {  // bit-exact path
            float f;
            std::memcpy(&f, data + i * stride + static_cast<std::size_t>(c) * 4, 4);
            return f;
        }
        return static_cast<float>(get(i, c));
    }
    std::uint32_t getu(std::size_t i) const {
        if (!data) return 0;
        const unsigned char* p = data + i * stride;
        switch (ctype) {
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return p[0];
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                std::uint16_t u;
                std::memcpy(&u, p, 2);
                return u;
            }
            default: {
                std::uint32_t u;
                std::memcpy(&u, p, 4);
                return u;
            }
        }
    }
};

class Loader {
public:
    Loader(const tg::Model& m, std::string path) : m_(m), path_(std::move(path)) {}

    Scene run();

private:
    [[noreturn]] void fail(const std::string& reason) const { throw InputError(path_, reason); }
    void note(const std::string& feature) { unsupported_.insert(feature); }

    View view(int accessor, const std::string& what) const;
    void check_extensions();
    Mesh load_mesh(std::size_t mi);
    Primitive load_primitive(const tg::Primitive& p, const std::string& where);
    void load_images(Scene& s);
    void load_textures(Scene& s);
    void load_materials(Scene& s);
    void load_cameras(Scene& s);
    void load_lights(Scene& s);
    void load_nodes(Scene& s);
    void check_texture_ref(int index, const std::string& where, const Scene& s) const;

    const tg::Model& m_;
    std::string path_;
    std::set<std::string> unsupported_;
};

View Loader::view(int ai, const std::string& what) const {
    if (ai < 0 || static_cast<std::size_t>(ai) >= m_.accessors.size())
        fail(what + ": accessor " + std::to_string(ai) + " out of range (file has " +
             std::to_string(m_.accessors.size()) + " accessors)");
    const tg::Accessor& a = m_.accessors[static_cast<std::size_t>(ai)];
    const std::string where = what + " (accessor " + std::to_string(ai) + ")";
    if (a.sparse.isSparse) fail(where + ": sparse accessors are not supported");
    View v;
    v.ctype = a.componentType;
    v.ncomp = component_count(a.type);
    v.count = a.count;
    v.normalized = a.normalized;
    const int csize = component_size(a.componentType);
    if (csize == 0) fail(where + ": invalid " + component_name(a.componentType));
    if (v.ncomp == 0) fail(where + ": invalid " + type_name(a.type));
    const std::size_t elem = static_cast<std::size_t>(csize) * static_cast<std::size_t>(v.ncomp);
    if (a.bufferView < 0) {
        // No bufferView: zeros (glTF 2.0 section 3.6.2.3). Bound the count so a
        // bogus huge count cannot make us allocate the world.
        if (a.count > (std::size_t{1} << 28))
            fail(where + ": count " + std::to_string(a.count) + " without a bufferView is too large");
        v.stride = elem;
        return v;
    }
    if (static_cast<std::size_t>(a.bufferView) >= m_.bufferViews.size())
        fail(where + ": bufferView " + std::to_string(a.bufferView) + " out of range (file has " +
             std::to_string(m_.bufferViews.size()) + " bufferViews)");
    const tg::BufferView& bv = m_.bufferViews[static_cast<std::size_t>(a.bufferView)];
    const std::string bvname = "bufferView " + std::to_string(a.bufferView);
    if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= m_.buffers.size())
        fail(where + ": " + bvname + " names buffer " + std::to_string(bv.buffer) +
             " which does not exist");
    const tg::Buffer& buf = m_.buffers[static_cast<std::size_t>(bv.buffer)];
    if (!range_fits(bv.byteOffset, 1, 1, bv.byteLength, buf.data.size()))
        fail(where + ": " + bvname + " (bytes " + std::to_string(bv.byteOffset) + " + " +
             std::to_string(bv.byteLength) + ") is outside buffer " + std::to_string(bv.buffer) +
             " (" + std::to_string(buf.data.size()) + " bytes)");
    std::size_t stride = elem;
    if (bv.byteStride != 0) {
        if (bv.byteStride < elem)
            fail(where + ": " + bvname + " byteStride " + std::to_string(bv.byteStride) +
                 " is smaller than one element (" + std::to_string(elem) + " bytes)");
        stride = bv.byteStride;
    }
    if (!range_fits(a.byteOffset, a.count, stride, elem, bv.byteLength))
        fail(where + ": " + std::to_string(a.count) + " elements of " + std::to_string(elem) +
             " bytes from offset " + std::to_string(a.byteOffset) + " exceed " + bvname + " (" +
             std::to_string(bv.byteLength) + " bytes)");
    v.data = buf.data.data() + bv.byteOffset + a.byteOffset;
    v.stride = stride;
    return v;
}

// ---------------------------------------------------------------- extensions
void Loader::check_extensions() {
    static const std::set<std::string> supported = {"KHR_lights_punctual", "KHR_materials_unlit"};
    static const std::set<std::string> geometry_breaking = {
        "KHR_draco_mesh_compression", "EXT_meshopt_compression", "KHR_mesh_quantization"};
    for (const std::string& e : m_.extensionsRequired) {
        if (supported.count(e)) continue;
        if (geometry_breaking.count(e))
            fail("required extension " + e + " is not supported (the geometry cannot be read)");
        fail("required extension " + e + " is not supported");
    }
    for (const std::string& e : m_.extensionsUsed) {
        if (supported.count(e)) continue;
        if (e == "KHR_draco_mesh_compression" || e == "EXT_meshopt_compression") {
            // Used but not required: the file promises an uncompressed fallback,
            // but a primitive that carries the extension is still refused below.
            note(e + " (uncompressed data used)");
            continue;
        }
        note(e);
    }
    if (!m_.animations.empty()) note("animations");
    if (!m_.skins.empty()) note("skins");
    if (m_.scenes.size() > 1) note("multiple scenes (only the default scene is used)");
}

// ---------------------------------------------------------------- meshes
Primitive Loader::load_primitive(const tg::Primitive& p, const std::string& where) {
    if (p.extensions.count("KHR_draco_mesh_compression"))
        fail(where + ": KHR_draco_mesh_compression is not supported (the geometry cannot be read)");
    const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
    const char* mname = mode_name(mode);
    if (!mname) fail(where + ": unknown mode " + std::to_string(mode));
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        mode != TINYGLTF_MODE_TRIANGLE_FAN)
        fail(where + ": mode " + mname + " is not supported (triangles only)");
    if (p.material >= 0 && static_cast<std::size_t>(p.material) >= m_.materials.size())
        fail(where + ": material " + std::to_string(p.material) + " out of range (file has " +
             std::to_string(m_.materials.size()) + " materials)");
    if (p.material < -1) fail(where + ": material " + std::to_string(p.material) + " out of range");
    if (!p.targets.empty()) note("morph targets");

    auto pos_it = p.attributes.find("POSITION");
    if (pos_it == p.attributes.end()) fail(where + ": has no POSITION attribute");

    Primitive out;
    out.material = p.material;

    auto expect = [&](const View& v, const std::string& attr, int type, bool float_only) {
        const tg::Accessor& a = m_.accessors[static_cast<std::size_t>(p.attributes.at(attr))];
        if (a.type != type || (float_only && a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT))
            fail(where + ": " + attr + " must be " + type_name(type) + " of FLOAT (got " +
                 type_name(a.type) + " of " + component_name(a.componentType) + ")");
        (void)v;
    };
    auto finite_check = [&](float x, const char* what, std::size_t i) {
        if (std::isnan(x)) fail(where + ": " + what + " " + std::to_string(i) + " is NaN");
        if (std::isinf(x)) fail(where + ": " + what + " " + std::to_string(i) + " is infinite");
    };

    const View pv = view(pos_it->second, where + ": POSITION");
    expect(pv, "POSITION", TINYGLTF_TYPE_VEC3, true);
    if (pv.count > 0xFFFFFFFFull) fail(where + ": more than 2^32 vertices");
    const std::size_t n = pv.count;
    out.positions.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        glm::vec3 q(pv.getf(i, 0), pv.getf(i, 1), pv.getf(i, 2));
        for (int c = 0; c < 3; ++c) finite_check(q[c], "position", i);
        out.positions[i] = q;
    }
    auto same_count = [&](const View& v, const std::string& attr) {
        if (v.count != n)
            fail(where + ": " + attr + " has " + std::to_string(v.count) + " elements, POSITION has " +
                 std::to_string(n));
    };

    for (const auto& [attr, ai] : p.attributes) {
        if (attr == "POSITION") continue;
        if (attr == "NORMAL") {
            const View v = view(ai, where + ": NORMAL");
            expect(v, attr, TINYGLTF_TYPE_VEC3, true);
            same_count(v, attr);
            out.normals.resize(n);
            for (std::size_t i = 0; i < n; ++i) {
                glm::vec3 q(v.getf(i, 0), v.getf(i, 1), v.getf(i, 2));
                for (int c = 0; c < 3; ++c) finite_check(q[c], "normal", i);
                out.normals[i] = q;
            }
        } else if (attr == "TANGENT") {
            const View v = view(ai, where + ": TANGENT");
            expect(v, attr, TINYGLTF_TYPE_VEC4, true);
            same_count(v, attr);
            out.tangents.resize(n);
            for (std::size_t i = 0; i < n; ++i) {
                glm::vec4 q(v.getf(i, 0), v.getf(i, 1), v.getf(i, 2), v.getf(i, 3));
                for (int c = 0; c < 4; ++c) finite_check(q[c], "tangent", i);
                out.tangents[i] = q;
            }
        } else if (attr == "TEXCOORD_0") {
            const View v = view(ai, where + ": TEXCOORD_0");
            const tg::Accessor& a = m_.accessors[static_cast<std::size_t>(ai)];
            const bool ok_ct = a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                               (a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                                 a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT));
            if (a.type != TINYGLTF_TYPE_VEC2 || !ok_ct)
                fail(where + ": TEXCOORD_0 must be VEC2 of FLOAT or normalized UNSIGNED_BYTE/UNSIGNED_SHORT (got " +
                     type_name(a.type) + " of " + component_name(a.componentType) +
                     (a.normalized ? ", normalized" : "") + ")");
            same_count(v, attr);
            out.uvs.resize(n);
            for (std::size_t i = 0; i < n; ++i) {
                const float u = v.getf(i, 0), w = v.getf(i, 1);
                finite_check(u, "texcoord", i);
                finite_check(w, "texcoord", i);
                out.uvs[i] = glm::vec2(u, 1.0f - w);  // glTF v points down the image; ours points up
            }
        } else if (attr.rfind("TEXCOORD_", 0) == 0) {
            note("texture coordinate sets other than TEXCOORD_0");
        } else if (attr.rfind("COLOR_", 0) == 0) {
            note("vertex colours (COLOR_n)");
        } else if (attr.rfind("JOINTS_", 0) == 0 || attr.rfind("WEIGHTS_", 0) == 0) {
            note("skins");
        }
        // Other application-specific attributes (_FOO) are ignored silently.
    }

    // Indices of the primitive as drawn, before strip/fan conversion.
    std::vector<std::uint32_t> raw;
    if (p.indices >= 0) {
        const View iv = view(p.indices, where + ": indices");
        const tg::Accessor& a = m_.accessors[static_cast<std::size_t>(p.indices)];
        const bool ok = a.type == TINYGLTF_TYPE_SCALAR &&
                        (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                         a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                         a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
        if (!ok)
            fail(where + ": indices must be SCALAR of UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT (got " +
                 type_name(a.type) + " of " + component_name(a.componentType) + ")");
        raw.resize(iv.count);
        for (std::size_t i = 0; i < iv.count; ++i) {
            const std::uint32_t k = iv.getu(i);
            if (k >= n)
                fail(where + ": index " + std::to_string(k) + " >= vertex count " + std::to_string(n));
            raw[i] = k;
        }
    } else {
        raw.resize(n);
        for (std::size_t i = 0; i < n; ++i) raw[i] = static_cast<std::uint32_t>(i);
    }

    if (mode == TINYGLTF_MODE_TRIANGLES) {
        if (raw.size() % 3 != 0)
            fail(where + ": " + (p.indices >= 0 ? "index" : "vertex") + " count " +
                 std::to_string(raw.size()) + " is not a multiple of 3");
        out.indices = std::move(raw);
    } else if (raw.size() >= 3) {
        // glTF 2.0 section 3.7.2.1: strip triangle i = (i, i+1+i%2, i+2-i%2),
        // fan triangle i = (i+1, i+2, 0). Both keep the strip's front face.
        const std::size_t tris = raw.size() - 2;
        out.indices.reserve(tris * 3);
        for (std::size_t i = 0; i < tris; ++i) {
            if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
                out.indices.push_back(raw[i]);
                out.indices.push_back(raw[i + 1 + i % 2]);
                out.indices.push_back(raw[i + 2 - i % 2]);
            } else {
                out.indices.push_back(raw[i + 1]);
                out.indices.push_back(raw[i + 2]);
                out.indices.push_back(raw[0]);
            }
        }
    }
    return out;
}

Mesh Loader::load_mesh(std::size_t mi) {
    const tg::Mesh& tm = m_.meshes[mi];
    Mesh mesh;
    mesh.name = tm.name;
    const std::string ml = label("mesh", tm.name, mi);
    if (tm.primitives.empty()) fail(ml + ": has no primitives");
    for (std::size_t pi = 0; pi < tm.primitives.size(); ++pi)
        mesh.primitives.push_back(load_primitive(tm.primitives[pi], ml + " primitive " + std::to_string(pi)));
    return mesh;
}

// ---------------------------------------------------------------- images, textures, materials
void Loader::load_images(Scene& s) {
    for (std::size_t i = 0; i < m_.images.size(); ++i) {
        const tg::Image& im = m_.images[i];
        const std::string il = label("image", im.name, i);
        if (im.width < 1 || im.height < 1 || im.image.empty())
            fail(il + (im.uri.empty() || im.uri.rfind("data:", 0) == 0 ? std::string()
                                                                       : " ('" + im.uri + "')") +
                 ": could not be read or decoded");
        if ((im.bits != 8 && im.bits != 16) || im.component < 1 || im.component > 4)
            fail(il + ": unsupported pixel format (" + std::to_string(im.component) + " channels of " +
                 std::to_string(im.bits) + " bits)");
        const std::size_t w = static_cast<std::size_t>(im.width), h = static_cast<std::size_t>(im.height);
        const std::size_t bpc = static_cast<std::size_t>(im.bits / 8);
        const std::size_t nc = static_cast<std::size_t>(im.component);
        if (im.image.size() < w * h * nc * bpc) fail(il + ": pixel data is shorter than its size says");
        TextureImage ti;
        ti.name = !im.name.empty() ? im.name : (im.uri.rfind("data:", 0) == 0 ? std::string() : im.uri);
        ti.pixels = Image8(im.width, im.height, 4);
        for (std::size_t y = 0; y < h; ++y) {
            const std::size_t file_row = h - 1 - y;  // files store the top row first; our row 0 is the bottom
            for (std::size_t x = 0; x < w; ++x) {
                std::array<int, 4> c{0, 0, 0, 255};
                for (std::size_t k = 0; k < nc; ++k) {
                    const std::size_t off = ((file_row * w + x) * nc + k) * bpc;
                    int v = im.image[off];
                    if (bpc == 2) {
                        std::uint16_t u;
                        std::memcpy(&u, &im.image[off], 2);
                        v = (u * 255 + 32767) / 65535;  // nearest 8-bit value
                    }
                    c[k] = v;
                }
                if (nc <= 2) {  // grey (+ alpha)
                    const int a = nc == 2 ? c[1] : 255;
                    c = {c[0], c[0], c[0], a};
                }
                std::uint8_t* px = ti.pixels.pixel(static_cast<int>(x), static_cast<int>(y));
                for (int k = 0; k < 4; ++k) px[k] = static_cast<std::uint8_t>(c[static_cast<std::size_t>(k)]);
            }
        }
        s.images.push_back(std::move(ti));
    }
}

Wrap to_wrap(int w) {
    switch (w) {
        case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return Wrap::clamp_to_edge;
        case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return Wrap::mirrored_repeat;
        default: return Wrap::repeat;
    }
}

Filter to_filter(int f) {
    switch (f) {
        case TINYGLTF_TEXTURE_FILTER_NEAREST: return Filter::nearest;
        case TINYGLTF_TEXTURE_FILTER_LINEAR: return Filter::linear;
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST: return Filter::nearest_mipmap_nearest;
        case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST: return Filter::linear_mipmap_nearest;
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR: return Filter::nearest_mipmap_linear;
        case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR: return Filter::linear_mipmap_linear;
        default: return Filter::unset;
    }
}

void Loader::load_textures(Scene& s) {
    for (std::size_t i = 0; i < m_.textures.size(); ++i) {
        const tg::Texture& tt = m_.textures[i];
        const std::string tl = label("texture", tt.name, i);
        Texture t;
        if (tt.source >= 0) {
            if (static_cast<std::size_t>(tt.source) >= s.images.size())
                fail(tl + ": image " + std::to_string(tt.source) + " out of range (file has " +
                     std::to_string(s.images.size()) + " images)");
            t.image = tt.source;
        } else {
            // Only an extension image (e.g. EXT_texture_webp, KHR_texture_basisu).
            for (const auto& [ext, value] : tt.extensions) note(ext + " texture images");
        }
        if (tt.sampler >= 0) {
            if (static_cast<std::size_t>(tt.sampler) >= m_.samplers.size())
                fail(tl + ": sampler " + std::to_string(tt.sampler) + " out of range (file has " +
                     std::to_string(m_.samplers.size()) + " samplers)");
            const tg::Sampler& ts = m_.samplers[static_cast<std::size_t>(tt.sampler)];
            t.sampler.wrap_s = to_wrap(ts.wrapS);
            t.sampler.wrap_t = to_wrap(ts.wrapT);
            t.sampler.mag = to_filter(ts.magFilter);
            t.sampler.min = to_filter(ts.minFilter);
        }
        s.textures.push_back(t);
    }
}

void Loader::check_texture_ref(int index, const std::string& where, const Scene& s) const {
    if (index < 0) return;
    if (static_cast<std::size_t>(index) >= s.textures.size())
        fail(where + " " + std::to_string(index) + " out of range (file has " +
             std::to_string(s.textures.size()) + " textures)");
}

void Loader::load_materials(Scene& s) {
    for (std::size_t i = 0; i < m_.materials.size(); ++i) {
        const tg::Material& tm = m_.materials[i];
        const std::string ml = label("material", tm.name, i);
        const tg::PbrMetallicRoughness& pbr = tm.pbrMetallicRoughness;
        Material mat;
        mat.name = tm.name;
        if (pbr.baseColorFactor.size() != 4) fail(ml + ": baseColorFactor must have 4 numbers");
        for (int k = 0; k < 4; ++k) mat.base_color_factor[k] = static_cast<float>(pbr.baseColorFactor[static_cast<std::size_t>(k)]);
        check_texture_ref(pbr.baseColorTexture.index, ml + ": baseColorTexture", s);
        mat.base_color_texture = pbr.baseColorTexture.index;
        mat.base_color_texcoord = pbr.baseColorTexture.texCoord;
        if (mat.base_color_texture >= 0 && mat.base_color_texcoord != 0)
            note("texture coordinate sets other than TEXCOORD_0");
        check_texture_ref(tm.normalTexture.index, ml + ": normalTexture", s);
        mat.normal_texture = tm.normalTexture.index;
        mat.normal_scale = static_cast<float>(tm.normalTexture.scale);
        mat.metallic = static_cast<float>(pbr.metallicFactor);
        mat.roughness = static_cast<float>(pbr.roughnessFactor);
        if (tm.emissiveFactor.size() == 3)
            mat.emissive = glm::vec3(static_cast<float>(tm.emissiveFactor[0]), static_cast<float>(tm.emissiveFactor[1]),
                                     static_cast<float>(tm.emissiveFactor[2]));
        mat.double_sided = tm.doubleSided;
        if (tm.alphaMode == "MASK") mat.alpha_mode = AlphaMode::mask;
        else if (tm.alphaMode == "BLEND") mat.alpha_mode = AlphaMode::blend;
        else if (tm.alphaMode == "OPAQUE" || tm.alphaMode.empty()) mat.alpha_mode = AlphaMode::opaque;
        else fail(ml + ": unknown alphaMode '" + tm.alphaMode + "'");
        mat.alpha_cutoff = static_cast<float>(tm.alphaCutoff);
        if (pbr.metallicRoughnessTexture.index >= 0) note("metallicRoughnessTexture");
        if (tm.occlusionTexture.index >= 0) note("occlusionTexture");
        if (tm.emissiveTexture.index >= 0) note("emissiveTexture");
        for (const auto& [ext, value] : tm.extensions) {
            if (ext == "KHR_materials_unlit") mat.unlit = true;
            else note(ext);
        }
        for (const auto* info : {&pbr.baseColorTexture.extensions, &tm.normalTexture.extensions})
            for (const auto& [ext, value] : *info) note(ext);
        s.materials.push_back(mat);
    }
}

// ---------------------------------------------------------------- cameras, lights
void Loader::load_cameras(Scene& s) {
    for (std::size_t i = 0; i < m_.cameras.size(); ++i) {
        const tg::Camera& tc = m_.cameras[i];
        const std::string cl = label("camera", tc.name, i);
        Camera c;
        c.name = tc.name;
        if (tc.type == "perspective") {
            const tg::PerspectiveCamera& p = tc.perspective;
            c.type = Camera::Type::perspective;
            if (!(p.yfov > 0.0) || !std::isfinite(p.yfov)) fail(cl + ": yfov must be > 0");
            if (!(p.znear > 0.0) || !std::isfinite(p.znear)) fail(cl + ": znear must be > 0");
            c.yfov = static_cast<float>(p.yfov);
            c.aspect = p.aspectRatio > 0.0 ? static_cast<float>(p.aspectRatio) : 0.0f;
            c.znear = static_cast<float>(p.znear);
            c.zfar = p.zfar > 0.0 ? static_cast<float>(p.zfar) : kUnset;
            if (c.zfar <= c.znear) fail(cl + ": zfar must be > znear");
        } else if (tc.type == "orthographic") {
            const tg::OrthographicCamera& o = tc.orthographic;
            c.type = Camera::Type::orthographic;
            if (o.xmag == 0.0 || o.ymag == 0.0) fail(cl + ": xmag and ymag must not be zero");
            if (!(o.zfar > o.znear)) fail(cl + ": zfar must be > znear");
            c.xmag = static_cast<float>(o.xmag);
            c.ymag = static_cast<float>(o.ymag);
            c.znear = static_cast<float>(o.znear);
            c.zfar = static_cast<float>(o.zfar);
        } else {
            fail(cl + ": unknown camera type '" + tc.type + "'");
        }
        s.cameras.push_back(c);
    }
}

void Loader::load_lights(Scene& s) {
    for (std::size_t i = 0; i < m_.lights.size(); ++i) {
        const tg::Light& tl = m_.lights[i];
        const std::string ll = label("light", tl.name, i);
        Light l;
        l.name = tl.name;
        if (tl.type == "directional") l.type = Light::Type::directional;
        else if (tl.type == "point") l.type = Light::Type::point;
        else if (tl.type == "spot") l.type = Light::Type::spot;
        else fail(ll + ": unknown light type '" + tl.type + "'");
        if (tl.color.size() == 3)
            l.color = glm::vec3(static_cast<float>(tl.color[0]), static_cast<float>(tl.color[1]),
                                static_cast<float>(tl.color[2]));
        else if (!tl.color.empty())
            fail(ll + ": color must have 3 numbers");
        // KHR_lights_punctual's ranges: colour and intensity are non-negative,
        // a given range is positive, and 0 <= innerConeAngle < outerConeAngle <= pi/2.
        for (double c : tl.color)
            if (!std::isfinite(c) || c < 0.0) fail(ll + ": color must be finite and non-negative");
        if (!std::isfinite(tl.intensity) || tl.intensity < 0.0)
            fail(ll + ": intensity must be finite and non-negative (it is " + std::to_string(tl.intensity) + ")");
        if (!std::isfinite(tl.range) || tl.range < 0.0)
            fail(ll + ": range must be positive (it is " + std::to_string(tl.range) + ")");
        if (l.type == Light::Type::spot) {
            const double in = tl.spot.innerConeAngle, out = tl.spot.outerConeAngle;
            if (!std::isfinite(in) || !std::isfinite(out) || in < 0.0 || in >= out || out > 1.5707963267948966 + 1e-9)
                fail(ll + ": spot cone angles must satisfy 0 <= innerConeAngle < outerConeAngle <= pi/2 (they are " +
                     std::to_string(in) + " and " + std::to_string(out) + ")");
        }
        l.intensity = static_cast<float>(tl.intensity);
        l.range = tl.range > 0.0 ? static_cast<float>(tl.range) : kUnset;
        l.inner_cone = static_cast<float>(tl.spot.innerConeAngle);
        l.outer_cone = static_cast<float>(tl.spot.outerConeAngle);
        s.lights.push_back(l);
    }
}

// ---------------------------------------------------------------- nodes
void Loader::load_nodes(Scene& s) {
    const std::size_t count = m_.nodes.size();
    auto in_range = [](int i, std::size_t n) { return i >= 0 && static_cast<std::size_t>(i) < n; };
    for (std::size_t i = 0; i < count; ++i) {
        const tg::Node& tn = m_.nodes[i];
        const std::string nl = label("node", tn.name, i);
        Node n;
        n.name = tn.name;
        if (tn.mesh >= 0 && !in_range(tn.mesh, s.meshes.size()))
            fail(nl + ": mesh " + std::to_string(tn.mesh) + " out of range (file has " +
                 std::to_string(s.meshes.size()) + " meshes)");
        n.mesh = tn.mesh < 0 ? -1 : tn.mesh;
        if (tn.camera >= 0 && !in_range(tn.camera, s.cameras.size()))
            fail(nl + ": camera " + std::to_string(tn.camera) + " out of range (file has " +
                 std::to_string(s.cameras.size()) + " cameras)");
        n.camera = tn.camera < 0 ? -1 : tn.camera;
        auto ext = tn.extensions.find("KHR_lights_punctual");
        if (ext != tn.extensions.end() && ext->second.IsObject() && ext->second.Has("light")) {
            const tg::Value& lv = ext->second.Get("light");
            const int li = lv.IsNumber() ? lv.GetNumberAsInt() : -1;
            if (!in_range(li, s.lights.size()))
                fail(nl + ": light " + std::to_string(li) + " out of range (file has " +
                     std::to_string(s.lights.size()) + " lights)");
            n.light = li;
        }
        if (tn.skin >= 0) note("skins");
        auto finite_all = [&](const std::vector<double>& v, const char* what) {
            for (double d : v)
                if (!std::isfinite(d)) fail(nl + ": " + what + " is not finite");
        };
        if (!tn.matrix.empty()) {
            if (tn.matrix.size() != 16) fail(nl + ": matrix must have 16 numbers");
            finite_all(tn.matrix, "matrix");
            glm::mat4 mtx;
            for (int c = 0; c < 4; ++c)  // glTF and GLM are both column-major
                for (int r = 0; r < 4; ++r) mtx[c][r] = static_cast<float>(tn.matrix[static_cast<std::size_t>(c * 4 + r)]);
            n.matrix = mtx;
        }
        if (!tn.translation.empty()) {
            if (tn.translation.size() != 3) fail(nl + ": translation must have 3 numbers");
            finite_all(tn.translation, "translation");
            n.translation = glm::vec3(static_cast<float>(tn.translation[0]), static_cast<float>(tn.translation[1]),
                                      static_cast<float>(tn.translation[2]));
        }
        if (!tn.rotation.empty()) {
            if (tn.rotation.size() != 4) fail(nl + ": rotation must have 4 numbers");
            finite_all(tn.rotation, "rotation");
            // glTF stores x, y, z, w; glm::quat's constructor takes w first.
            n.rotation = glm::quat(static_cast<float>(tn.rotation[3]), static_cast<float>(tn.rotation[0]),
                                   static_cast<float>(tn.rotation[1]), static_cast<float>(tn.rotation[2]));
        }
        if (!tn.scale.empty()) {
            if (tn.scale.size() != 3) fail(nl + ": scale must have 3 numbers");
            finite_all(tn.scale, "scale");
            n.scale = glm::vec3(static_cast<float>(tn.scale[0]), static_cast<float>(tn.scale[1]),
                                static_cast<float>(tn.scale[2]));
        }
        for (int c : tn.children) {
            if (!in_range(c, count))
                fail(nl + ": child " + std::to_string(c) + " out of range (file has " + std::to_string(count) +
                     " nodes)");
            n.children.push_back(c);
        }
        s.nodes.push_back(std::move(n));
    }

    // The node graph must be a forest, or a renderer walking it would loop.
    std::vector<int> parent(count, -1);
    for (std::size_t i = 0; i < count; ++i)
        for (int c : s.nodes[i].children) {
            const std::size_t cu = static_cast<std::size_t>(c);
            if (cu == i) fail("node " + std::to_string(i) + " is its own child");
            if (parent[cu] != -1)
                fail("node " + std::to_string(c) + " has two parents (nodes " + std::to_string(parent[cu]) +
                     " and " + std::to_string(i) + ")");
            parent[cu] = static_cast<int>(i);
        }
    // With one parent each, a cycle is a parent chain that comes back. Walk
    // each chain once: 0 = unvisited, 1 = on the current walk, 2 = reaches a root.
    std::vector<char> state(count, 0);
    std::vector<std::size_t> walk;
    for (std::size_t i = 0; i < count; ++i) {
        walk.clear();
        std::size_t k = i;
        while (true) {
            if (state[k] == 2) break;
            if (state[k] == 1) fail("node " + std::to_string(k) + " is its own ancestor (the node graph has a cycle)");
            state[k] = 1;
            walk.push_back(k);
            if (parent[k] < 0) break;
            k = static_cast<std::size_t>(parent[k]);
        }
        for (std::size_t w : walk) state[w] = 2;
    }

    if (m_.scenes.empty()) {
        for (std::size_t i = 0; i < count; ++i)
            if (parent[i] < 0) s.roots.push_back(static_cast<int>(i));
    } else {
        const int si = m_.defaultScene >= 0 ? m_.defaultScene : 0;
        if (!in_range(si, m_.scenes.size()))
            fail("default scene " + std::to_string(si) + " out of range (file has " +
                 std::to_string(m_.scenes.size()) + " scenes)");
        for (int r : m_.scenes[static_cast<std::size_t>(si)].nodes) {
            if (!in_range(r, count))
                fail("scene " + std::to_string(si) + ": node " + std::to_string(r) + " out of range (file has " +
                     std::to_string(count) + " nodes)");
            if (parent[static_cast<std::size_t>(r)] >= 0)
                fail("scene " + std::to_string(si) + ": root node " + std::to_string(r) + " is a child of node " +
                     std::to_string(parent[static_cast<std::size_t>(r)]));
            if (std::find(s.roots.begin(), s.roots.end(), r) != s.roots.end())
                fail("scene " + std::to_string(si) + ": node " + std::to_string(r) + " is listed twice");
            s.roots.push_back(r);
        }
    }
}

Scene Loader::run() {
    check_extensions();
    if (m_.meshes.empty()) fail("no meshes");
    Scene s;
    s.source = path_;
    for (std::size_t mi = 0; mi < m_.meshes.size(); ++mi) s.meshes.push_back(load_mesh(mi));
    load_images(s);
    load_textures(s);
    load_materials(s);
    load_cameras(s);
    load_lights(s);
    load_nodes(s);

    // Something must be drawn: a node with a mesh under the default scene.
    bool drawn = false;
    std::vector<int> stack(s.roots.begin(), s.roots.end());
    while (!stack.empty() && !drawn) {
        const Node& n = s.nodes[static_cast<std::size_t>(stack.back())];
        stack.pop_back();
        drawn = n.mesh >= 0;
        stack.insert(stack.end(), n.children.begin(), n.children.end());
    }
    if (!drawn) fail("the default scene has no node with a mesh (nothing to draw)");

    s.unsupported.assign(unsupported_.begin(), unsupported_.end());
    return s;
}

// ---------------------------------------------------------------- file level
std::vector<unsigned char> read_file(const std::filesystem::path& path, const std::string& where) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw InputError(where, "file not found");
    if (!std::filesystem::is_regular_file(path, ec)) throw InputError(where, "not a regular file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(where, "cannot open file");
    std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw InputError(where, "read error");
    return bytes;
}

std::uint32_t le32(const unsigned char* p) {
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

// Checks the GLB container before tinygltf sees it, for precise reasons.
// Returns the length to hand to the parser (the header's).
std::size_t check_glb(const std::vector<unsigned char>& b, const std::string& where) {
    const std::size_t size = b.size();
    if (size < 12) throw InputError(where, "truncated .glb: " + std::to_string(size) + " bytes, the header alone needs 12");
    const std::uint32_t version = le32(&b[4]), length = le32(&b[8]);
    if (version != 2) throw InputError(where, "unsupported .glb version " + std::to_string(version) + " (only glTF 2.0)");
    if (length > size)
        throw InputError(where, "truncated .glb: header says " + std::to_string(length) + " bytes, file has " +
                                    std::to_string(size));
    if (length < 20) throw InputError(where, "truncated .glb: no JSON chunk");
    const std::uint32_t json_len = le32(&b[12]), json_type = le32(&b[16]);
    if (json_type != 0x4E4F534Au) throw InputError(where, "invalid .glb: the first chunk is not JSON");
    if (json_len > length - 20)
        throw InputError(where, "truncated .glb: JSON chunk needs " + std::to_string(json_len) + " bytes, " +
                                    std::to_string(length - 20) + " left");
    const std::size_t bin_at = 20 + static_cast<std::size_t>(json_len);
    if (length - bin_at >= 8) {
        const std::uint32_t bin_len = le32(&b[bin_at]), bin_type = le32(&b[bin_at + 4]);
        if (bin_type == 0x004E4942u && bin_len > length - bin_at - 8)
            throw InputError(where, "truncated .glb: BIN chunk needs " + std::to_string(bin_len) + " bytes, " +
                                        std::to_string(length - bin_at - 8) + " left");
    } else if (length != bin_at) {
        throw InputError(where, "truncated .glb: " + std::to_string(length - bin_at) +
                                    " stray bytes after the JSON chunk");
    }
    return length;
}

}  // namespace

Scene load_gltf(const std::filesystem::path& path) {
    const std::string where = path.string();
    const std::vector<unsigned char> bytes = read_file(path, where);
    if (bytes.empty()) throw InputError(where, "empty file");
    const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;

    tg::TinyGLTF ctx;
    tg::Model model;
    std::string err, warn;
    std::string base = path.parent_path().string();
    if (base.empty()) base = ".";
    bool ok = false;
    if (bytes.size() > 0xFFFFFFFFull) throw InputError(where, "file larger than 4 GiB");
    if (binary) {
        const std::size_t length = check_glb(bytes, where);
        ok = ctx.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), static_cast<unsigned>(length), base);
    } else {
        ok = ctx.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                     static_cast<unsigned>(bytes.size()), base);
    }
    if (!ok) {
        std::string reason = one_line(err);
        if (reason.empty()) reason = one_line(warn);
        if (reason.empty()) reason = "tinygltf could not parse the file";
        // nlohmann's "[json.exception.parse_error.101] parse error at ..." -> "invalid JSON: parse error at ..."
        if (reason.rfind("[json.exception", 0) == 0) {
            const std::size_t close = reason.find("] ");
            reason = "invalid JSON: " + (close == std::string::npos ? reason : reason.substr(close + 2));
        }
        // Draco-only files fail inside tinygltf (accessors without bufferViews)
        // with a message that does not say why; name the real cause.
        static const std::string draco = "KHR_draco_mesh_compression";
        if (std::search(bytes.begin(), bytes.end(), draco.begin(), draco.end()) != bytes.end())
            reason = draco + " is not supported (the geometry cannot be read; tinygltf: " + reason + ")";
        throw InputError(where, reason);
    }
    // Images that failed to load are only warnings in tinygltf; load_images
    // turns them into errors and this keeps tinygltf's detail.
    try {
        return Loader(model, where).run();
    } catch (const InputError& e) {
        const std::string w = one_line(warn);
        if (!w.empty() && e.reason().find("could not be read") != std::string::npos)
            throw InputError(where, e.reason() + " (" + w + ")");
        throw;
    }
}

}  // namespace rasterlab
