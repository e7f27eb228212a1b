// rasterlab_inspect: print what a glTF scene holds, as rasterlab reads it.
//
//   rasterlab_inspect SCENE.gltf|SCENE.glb
//   rasterlab_inspect --write-benchmark OUT.glb   (the standard benchmark scene)
//
// A bad file prints one line "rasterlab inspect: <path>: <reason>" to stderr
// and exits 1; a usage error exits 2.
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "rasterlab/error.hpp"
#include "rasterlab/gltf.hpp"
#include "rasterlab/procedural.hpp"

namespace {

using namespace rasterlab;

// fmt rather than operator+: g++ 12 -O3 reports a false -Wrestrict on string concatenation.
std::string quoted(const std::string& name) { return name.empty() ? std::string() : fmt::format(" '{}'", name); }

const char* wrap_name(Wrap w) {
    switch (w) {
        case Wrap::clamp_to_edge: return "clamp_to_edge";
        case Wrap::mirrored_repeat: return "mirrored_repeat";
        default: return "repeat";
    }
}

const char* filter_name(Filter f) {
    switch (f) {
        case Filter::nearest: return "nearest";
        case Filter::linear: return "linear";
        case Filter::nearest_mipmap_nearest: return "nearest_mipmap_nearest";
        case Filter::linear_mipmap_nearest: return "linear_mipmap_nearest";
        case Filter::nearest_mipmap_linear: return "nearest_mipmap_linear";
        case Filter::linear_mipmap_linear: return "linear_mipmap_linear";
        default: return "unset";
    }
}

const char* alpha_name(AlphaMode a) {
    switch (a) {
        case AlphaMode::mask: return "mask";
        case AlphaMode::blend: return "blend";
        default: return "opaque";
    }
}

std::string num(float v) { return std::isinf(v) ? std::string("unset") : fmt::format("{:g}", v); }

void print_node(const Scene& s, int index, int depth) {
    const Node& n = s.nodes[static_cast<std::size_t>(index)];
    std::string what;
    if (n.mesh >= 0) what += fmt::format(" mesh {}", n.mesh);
    if (n.camera >= 0) what += fmt::format(" camera {}", n.camera);
    if (n.light >= 0) what += fmt::format(" light {}", n.light);
    std::string xf;
    if (n.matrix) {
        xf = " matrix";
    } else {
        if (n.translation != glm::vec3(0.0f))
            xf += fmt::format(" T({:g}, {:g}, {:g})", n.translation.x, n.translation.y, n.translation.z);
        if (n.rotation != glm::quat(1.0f, 0.0f, 0.0f, 0.0f))
            xf += fmt::format(" R(xyzw {:g}, {:g}, {:g}, {:g})", n.rotation.x, n.rotation.y, n.rotation.z,
                              n.rotation.w);
        if (n.scale != glm::vec3(1.0f)) xf += fmt::format(" S({:g}, {:g}, {:g})", n.scale.x, n.scale.y, n.scale.z);
    }
    fmt::print("  {:{}}node {}{}:{}{}\n", "", 2 * depth, index, quoted(n.name), what.empty() ? " (group)" : what, xf);
    for (int c : n.children) print_node(s, c, depth + 1);
}

void print_scene(const Scene& s) {
    fmt::print("scene: {}\n", s.source);
    fmt::print("meshes: {} ({} triangles, {} vertices)\n", s.meshes.size(), triangle_count(s), vertex_count(s));
    for (std::size_t i = 0; i < s.meshes.size(); ++i) {
        const Mesh& m = s.meshes[i];
        fmt::print("  mesh {}{}: {} primitive(s)\n", i, quoted(m.name), m.primitives.size());
        for (std::size_t k = 0; k < m.primitives.size(); ++k) {
            const Primitive& p = m.primitives[k];
            std::string attrs = "POSITION";
            if (!p.normals.empty()) attrs.append(" NORMAL");
            if (!p.uvs.empty()) attrs.append(" TEXCOORD_0");
            if (!p.tangents.empty()) attrs.append(" TANGENT");
            fmt::print("    primitive {}: {} triangles, {} vertices, {}, material {}\n", k, triangle_count(p),
                       vertex_count(p), attrs, p.material < 0 ? std::string("default") : std::to_string(p.material));
        }
    }
    fmt::print("materials: {}\n", s.materials.size());
    for (std::size_t i = 0; i < s.materials.size(); ++i) {
        const Material& m = s.materials[i];
        const glm::vec4& c = m.base_color_factor;
        std::string tex;
        if (m.base_color_texture >= 0)
            tex += fmt::format(", base colour texture {} (TEXCOORD_{})", m.base_color_texture, m.base_color_texcoord);
        if (m.normal_texture >= 0) tex += fmt::format(", normal texture {} (scale {:g})", m.normal_texture, m.normal_scale);
        fmt::print("  material {}{}: base colour ({:g}, {:g}, {:g}, {:g}){}, metallic {:g}, roughness {:g}, "
                   "emissive ({:g}, {:g}, {:g}), {}{}{}\n",
                   i, quoted(m.name), c.r, c.g, c.b, c.a, tex, m.metallic, m.roughness, m.emissive.r, m.emissive.g,
                   m.emissive.b, alpha_name(m.alpha_mode), m.double_sided ? ", double-sided" : "",
                   m.unlit ? ", unlit" : "");
    }
    fmt::print("textures: {}\n", s.textures.size());
    for (std::size_t i = 0; i < s.textures.size(); ++i) {
        const Texture& t = s.textures[i];
        fmt::print("  texture {}: image {}, wrap {}/{}, mag {}, min {}\n", i,
                   t.image < 0 ? std::string("none") : std::to_string(t.image), wrap_name(t.sampler.wrap_s),
                   wrap_name(t.sampler.wrap_t), filter_name(t.sampler.mag), filter_name(t.sampler.min));
    }
    fmt::print("images: {}\n", s.images.size());
    for (std::size_t i = 0; i < s.images.size(); ++i)
        fmt::print("  image {}{}: {}x{} RGBA8\n", i, quoted(s.images[i].name), s.images[i].pixels.width(),
                   s.images[i].pixels.height());
    fmt::print("cameras: {}\n", s.cameras.size());
    for (std::size_t i = 0; i < s.cameras.size(); ++i) {
        const Camera& c = s.cameras[i];
        if (c.type == Camera::Type::perspective)
            fmt::print("  camera {}{}: perspective, yfov {:g} deg, aspect {}, znear {:g}, zfar {}\n", i, quoted(c.name),
                       c.yfov * 180.0 / 3.14159265358979323846, c.aspect == 0.0f ? std::string("unset") : num(c.aspect),
                       c.znear, num(c.zfar));
        else
            fmt::print("  camera {}{}: orthographic, xmag {:g}, ymag {:g}, znear {:g}, zfar {:g}\n", i, quoted(c.name),
                       c.xmag, c.ymag, c.znear, c.zfar);
    }
    fmt::print("lights: {}\n", s.lights.size());
    for (std::size_t i = 0; i < s.lights.size(); ++i) {
        const Light& l = s.lights[i];
        const char* type = l.type == Light::Type::directional ? "directional"
                           : l.type == Light::Type::spot      ? "spot"
                                                              : "point";
        std::string cone;
        if (l.type == Light::Type::spot)
            cone = fmt::format(", cone {:g}..{:g} rad", l.inner_cone, l.outer_cone);
        fmt::print("  light {}{}: {}, colour ({:g}, {:g}, {:g}), intensity {:g}, range {}{}\n", i, quoted(l.name), type,
                   l.color.r, l.color.g, l.color.b, l.intensity, num(l.range), cone);
    }
    std::string roots;
    for (int r : s.roots) roots += fmt::format(" {}", r);
    fmt::print("nodes: {} (roots:{})\n", s.nodes.size(), roots.empty() ? " none" : roots);
    for (int r : s.roots) print_node(s, r, 0);
    // Nodes outside the default scene are kept in Scene::nodes but never drawn.
    std::vector<int> seen(s.roots.begin(), s.roots.end());
    std::size_t reached = 0;
    while (!seen.empty()) {
        const int k = seen.back();
        seen.pop_back();
        ++reached;
        const auto& ch = s.nodes[static_cast<std::size_t>(k)].children;
        seen.insert(seen.end(), ch.begin(), ch.end());
    }
    if (reached < s.nodes.size())
        fmt::print("  ({} node(s) not in the default scene)\n", s.nodes.size() - reached);
    if (s.unsupported.empty()) {
        fmt::print("unsupported (ignored): none\n");
    } else {
        fmt::print("unsupported (ignored): {}\n", s.unsupported.size());
        for (const std::string& u : s.unsupported) fmt::print("  {}\n", u);
    }
}

int usage() {
    std::fputs("usage: rasterlab_inspect SCENE.gltf|SCENE.glb\n"
               "       rasterlab_inspect --write-benchmark OUT.glb\n",
               stderr);
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (args.size() == 1 && (args[0] == "-h" || args[0] == "--help")) {
        usage();
        return 0;
    }
    try {
        if (args.size() == 2 && args[0] == "--write-benchmark") {
            write_glb(args[1], make_benchmark_scene());
            fmt::print("wrote {}\n", args[1]);
            return 0;
        }
        if (args.size() != 1 || args[0].empty() || args[0][0] == '-') return usage();
        print_scene(load_gltf(args[0]));
        return 0;
    } catch (const rasterlab::InputError& e) {
        std::fprintf(stderr, "rasterlab inspect: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rasterlab inspect: %s\n", e.what());
        return 1;
    }
}
