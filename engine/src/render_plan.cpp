#include "rasterlab/engine/render_plan.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>
#include <glm/glm.hpp>

#include "rasterlab/json.hpp"
#include "rasterlab/thread_pool.hpp"

namespace rasterlab {

std::string RenderPlan::format() const {
    // One item per line: a pass or buffer description can be long.
    auto list = [](const char* title, const std::vector<std::string>& v) {
        if (v.empty()) return fmt::format("  {:<10} none\n", title);
        std::string s = fmt::format("  {}\n", title);
        for (const std::string& x : v) s += fmt::format("    - {}\n", x);
        return s;
    };
    std::string s = "render plan\n";
    s += fmt::format("  target     {}x{}, {} thread(s), {}x{} tiles\n", width, height, threads, tile, tile);
    s += fmt::format("  camera     {}\n", camera);
    s += fmt::format("  culling    {}{}\n", cull == CullMode::back ? "back faces (counter-clockwise = front)" : "none",
                     cull_reason.empty() ? "" : " (" + cull_reason + ")");
    s += list("passes", passes);
    s += list("buffers", buffers);
    s += list("attributes", attributes);
    if (!left_out.empty()) {
        s += "  left out\n";
        for (const auto& [what, why] : left_out) s += fmt::format("    - {}: {}\n", what, why);
    }
    return s;
}

std::string RenderPlan::to_json() const {
    auto list = [](const std::vector<std::string>& v) {
        std::string s = "[";
        for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + json_string(v[i]);
        return s + "]";
    };
    std::string s = fmt::format("{{\"width\":{},\"height\":{},\"threads\":{},\"tile\":{},\"cull\":{},\"cull_reason\":{},"
                                "\"depth\":{},\"camera\":{}",
                                width, height, threads, tile, json_string(cull == CullMode::back ? "back" : "none"),
                                json_string(cull_reason), depth ? "true" : "false", json_string(camera));
    s += ",\"passes\":" + list(passes);
    s += ",\"buffers\":" + list(buffers);
    s += ",\"attributes\":" + list(attributes);
    s += ",\"left_out\":[";
    for (std::size_t i = 0; i < left_out.size(); ++i)
        s += fmt::format("{}{{\"what\":{},\"why\":{}}}", i ? "," : "", json_string(left_out[i].first),
                         json_string(left_out[i].second));
    return s + "]}";
}

namespace {

void world_triangles(const Scene& s, int node, const glm::dmat4& parent, std::vector<std::array<glm::dvec3, 3>>& out) {
    const Node& n = s.nodes[static_cast<std::size_t>(node)];
    const glm::dmat4 world = parent * glm::dmat4(node_local_matrix_glm(n));
    if (n.mesh >= 0)
        for (const Primitive& p : s.meshes[static_cast<std::size_t>(n.mesh)].primitives)
            for (std::size_t i = 0; i + 2 < p.indices.size(); i += 3) {
                std::array<glm::dvec3, 3> t;
                for (int k = 0; k < 3; ++k)
                    t[static_cast<std::size_t>(k)] =
                        glm::dvec3(world * glm::dvec4(glm::dvec3(p.positions[p.indices[i + static_cast<std::size_t>(k)]]), 1.0));
                out.push_back(t);
            }
    for (int c : n.children) world_triangles(s, c, world, out);
}

using Tri2 = std::array<glm::dvec2, 3>;

// Interiors overlap unless one of the six edge normals separates them
// (touching, within eps, counts as separated).
bool interiors_overlap(const Tri2& a, const Tri2& b, double eps) {
    for (const Tri2* t : {&a, &b})
        for (int i = 0; i < 3; ++i) {
            const glm::dvec2 e = (*t)[static_cast<std::size_t>((i + 1) % 3)] - (*t)[static_cast<std::size_t>(i)];
            const glm::dvec2 axis(-e.y, e.x);
            double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
            for (int k = 0; k < 3; ++k) {
                const double pa = glm::dot(axis, a[static_cast<std::size_t>(k)]), pb = glm::dot(axis, b[static_cast<std::size_t>(k)]);
                amin = std::min(amin, pa), amax = std::max(amax, pa), bmin = std::min(bmin, pb), bmax = std::max(bmax, pb);
            }
            const double scale = eps * glm::length(axis);
            if (amax <= bmin + scale || bmax <= amin + scale) return false;
        }
    return true;
}

}  // namespace

DepthNeed scene_depth_need(const Scene& scene) {
    std::vector<std::array<glm::dvec3, 3>> all;
    for (int r : scene.roots) world_triangles(scene, r, glm::dmat4(1.0), all);
    // Bounds and the non-degenerate triangles.
    glm::dvec3 lo(1e300), hi(-1e300);
    for (const auto& t : all)
        for (const glm::dvec3& p : t) lo = glm::min(lo, p), hi = glm::max(hi, p);
    const double extent = all.empty() ? 0.0 : glm::length(hi - lo);
    std::vector<std::array<glm::dvec3, 3>> tris;
    for (const auto& t : all)
        if (glm::length(glm::cross(t[1] - t[0], t[2] - t[0])) > 1e-12 * extent * extent) tris.push_back(t);
    if (tris.size() <= 1)
        return {false, fmt::format("{} triangle(s) of non-zero area: nothing can hide anything", tris.size())};
    const glm::dvec3 nrm = glm::normalize(glm::cross(tris[0][1] - tris[0][0], tris[0][2] - tris[0][0]));
    const double c = glm::dot(nrm, tris[0][0]), tol = 1e-6 * extent;
    for (const auto& t : tris)
        for (const glm::dvec3& p : t)
            if (std::abs(glm::dot(nrm, p) - c) > tol)
                return {true, fmt::format("{} triangles, not all in one plane", tris.size())};
    // One plane: 2D coordinates in it, then look for an overlapping pair among
    // triangles that share a cell of a uniform grid over their boxes.
    const glm::dvec3 u = glm::normalize(tris[0][1] - tris[0][0]), v = glm::cross(nrm, u);
    std::vector<Tri2> t2(tris.size());
    glm::dvec2 mn(1e300), mx(-1e300);
    for (std::size_t i = 0; i < tris.size(); ++i)
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3 d = tris[i][static_cast<std::size_t>(k)] - tris[0][0];
            t2[i][static_cast<std::size_t>(k)] = {glm::dot(d, u), glm::dot(d, v)};
            mn = glm::min(mn, t2[i][static_cast<std::size_t>(k)]), mx = glm::max(mx, t2[i][static_cast<std::size_t>(k)]);
        }
    const int cells = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(tris.size()))));
    const glm::dvec2 size = glm::max(mx - mn, glm::dvec2(1e-300));
    std::vector<std::vector<std::uint32_t>> grid(static_cast<std::size_t>(cells) * static_cast<std::size_t>(cells));
    auto cell = [&](double x, double lo_, double span) {
        return std::clamp(static_cast<int>((x - lo_) / span * cells), 0, cells - 1);
    };
    for (std::size_t i = 0; i < t2.size(); ++i) {
        glm::dvec2 a = glm::min(glm::min(t2[i][0], t2[i][1]), t2[i][2]), b = glm::max(glm::max(t2[i][0], t2[i][1]), t2[i][2]);
        for (int y = cell(a.y, mn.y, size.y); y <= cell(b.y, mn.y, size.y); ++y)
            for (int x = cell(a.x, mn.x, size.x); x <= cell(b.x, mn.x, size.x); ++x)
                grid[static_cast<std::size_t>(y) * static_cast<std::size_t>(cells) + static_cast<std::size_t>(x)].push_back(static_cast<std::uint32_t>(i));
    }
    const double eps = 1e-9 * extent;
    long long pairs = 0;
    for (const auto& g : grid)
        for (std::size_t i = 0; i < g.size(); ++i)
            for (std::size_t j = i + 1; j < g.size(); ++j) {
                if (++pairs > 5000000)
                    return {true, fmt::format("{} coplanar triangles: too many to check for overlaps", tris.size())};
                if (interiors_overlap(t2[g[i]], t2[g[j]], eps))
                    return {true, fmt::format("{} triangles in one plane, but some overlap (draw order would decide)",
                                              tris.size())};
            }
    return {false, fmt::format("a flat scene: {} triangles in one plane, none overlapping, so nothing can hide "
                               "anything (drawn in submission order)",
                               tris.size())};
}

RenderPlan make_render_plan(const Scene& scene, const RenderOptions& o, const std::string& camera) {
    RenderPlan p;
    p.width = o.width;
    p.height = o.height;
    p.threads = o.threads > 0 ? o.threads : ThreadPool::hardware_threads();
    p.cull = o.cull;
    p.cull_reason = o.cull_reason;
    p.camera = camera;
    const AntialiasingOptions& aa = o.aa;
    const ShadingPlan& sh = o.shading;
    p.passes = {"main: " + (sh.declared ? sh.main : std::string("flat colour per material (base colour factor)"))};
    p.buffers = {fmt::format("colour RGBA32F {}x{}", o.width, o.height)};
    if (aa.samples > 1) {
        p.passes[0] += fmt::format(", {} samples per pixel, shaded {} ({})", aa.samples,
                                   aa.per_sample_shading ? "per sample" : "once per pixel", aa.method);
        p.passes.emplace_back(fmt::format("resolve: average of the {} samples, at the end of each tile", aa.samples));
        // One tile's samples per worker; never a full-frame sample buffer.
        p.buffers.push_back(fmt::format("sample colour RGBA32F {}x{}x{} per worker thread (one tile)", p.tile, p.tile,
                                        aa.samples));
    }
    if (aa.frames > 1) {
        p.passes[0] += fmt::format(", {} frames jittered by Halton(2,3) ({})", aa.frames, aa.method);
        p.passes.emplace_back("history: running mean of the frames (static scene: no reprojection)");
        p.buffers.push_back(fmt::format("TAA history RGBA32F {}x{}", o.width, o.height));
    }
    if (aa.post_process) {
        p.passes.emplace_back(fmt::format("post-process: {} on the finished image", aa.method));
        p.buffers.push_back(fmt::format("post-process output RGBA32F {}x{}", o.width, o.height));
    }
    const DepthNeed need = o.depth_unavailable.empty() ? scene_depth_need(scene) : DepthNeed{false, o.depth_unavailable};
    p.depth = need.needed;
    if (p.depth) {
        p.passes[0] += ", depth test LESS (window depth, Lab 5)";
        p.buffers.push_back(aa.samples > 1 ? fmt::format("depth float32 {}x{}x{} (one per sample)", o.width, o.height, aa.samples)
                                           : fmt::format("depth float32 {}x{}", o.width, o.height));
    } else {
        p.left_out.emplace_back("depth buffer", need.reason);
    }
    if (sh.declared) {
        p.passes.insert(p.passes.begin(), sh.before.begin(), sh.before.end());
        p.buffers.insert(p.buffers.end(), sh.buffers.begin(), sh.buffers.end());
        p.attributes = sh.attributes;
        p.passes.insert(p.passes.end(), sh.passes.begin(), sh.passes.end());
        p.left_out.insert(p.left_out.end(), sh.left_out.begin(), sh.left_out.end());
        if (p.attributes.empty()) p.left_out.emplace_back("vertex attributes", "the shading interpolates none");
    } else {
        p.left_out.emplace_back("vertex attributes", "flat colour needs none interpolated");
        if (!scene.textures.empty())
            p.left_out.emplace_back(fmt::format("{} texture(s)", scene.textures.size()),
                                    "not sampled: flat colour uses the base colour factor only");
        if (!scene.lights.empty())
            p.left_out.emplace_back(fmt::format("{} light(s)", scene.lights.size()), "not used: flat colour is unlit");
    }
    if (aa.samples <= 1)
        p.left_out.emplace_back("sample buffer", aa.method == "none" ? "one sample per pixel at the pixel centre (--aa none)"
                                                                     : fmt::format("--aa {} takes one sample per pixel", aa.method));
    if (aa.method == "none")
        p.left_out.emplace_back("antialiasing", "--aa none: one sample per pixel at the pixel centre (Lab 4's methods: --aa)");
    for (const std::string& u : scene.unsupported)
        p.left_out.emplace_back(u, "in the file but not supported by the loader");
    return p;
}

void record_left_out(const RenderPlan& plan, RunReport& report) {
    for (const auto& [what, why] : plan.left_out) report.left_out(what, why);
}

}  // namespace rasterlab
