// Lab 7 part 2 — bump, normal and displacement mapping (凹凸贴图, 位移贴图).
// The ONE source of solution and skeleton (tools/skelgen.py writes
// labs/07_textures/bump.cpp from it). Contracts: labs/07_textures/bump.hpp.
#include "07_textures/bump.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rasterlab/error.hpp"

namespace rasterlab::lab7 {

namespace {

[[maybe_unused]] bool finite3(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

UvTangents tangent_from_uv(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2, const glm::vec2& uv0,
                           const glm::vec2& uv1, const glm::vec2& uv2) {
    // BEGIN SOLUTION
    const glm::dvec3 e1 = glm::dvec3(p1) - glm::dvec3(p0), e2 = glm::dvec3(p2) - glm::dvec3(p0);
    const glm::dvec2 d1 = glm::dvec2(uv1) - glm::dvec2(uv0), d2 = glm::dvec2(uv2) - glm::dvec2(uv0);
    const double det = d1.x * d2.y - d2.x * d1.y;
    UvTangents r;
    if (!(std::abs(det) > 0) || !std::isfinite(det)) return r;
    r.dpdu = glm::vec3((d2.y * e1 - d1.y * e2) / det);
    r.dpdv = glm::vec3((-d2.x * e1 + d1.x * e2) / det);
    r.ok = finite3(r.dpdu) && finite3(r.dpdv);
    if (!r.ok) r.dpdu = r.dpdv = glm::vec3(0.0f);
    return r;
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T20): solve [e1 e2] = [dp/du dp/dv]·[Δ1 Δ2] with the 2×2 inverse; degenerate → ok = false.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: tangent_from_uv");
}

Frame orthonormal_basis(const glm::vec3& n) {
    // BEGIN SOLUTION
    Frame f;
    if (!finite3(n) || !(glm::dot(n, n) > 0.0f)) return f;
    const float s = std::copysign(1.0f, n.z);
    const float a = -1.0f / (s + n.z);
    const float c = n.x * n.y * a;
    f.n = n;
    f.t = glm::vec3(1.0f + s * n.x * n.x * a, s * c, -s * n.x);
    f.b = glm::vec3(c, s + n.y * n.y * a, -n.y);
    return f;
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T21): Duff et al. 2017's branchless basis (never divides by ~0, unlike √(x²+z²)).
    // STUDENT: throw rasterlab::NotImplemented("lab 7: orthonormal_basis");
}

Frame tbn_frame(const glm::vec3& n, const glm::vec4& tangent) {
    // BEGIN SOLUTION
    if (!finite3(n) || !(glm::dot(n, n) > 0.0f)) return Frame{};
    const glm::vec3 N = glm::normalize(n);
    const glm::vec3 t(tangent);
    const float sign = tangent.w < 0.0f ? -1.0f : 1.0f;
    const glm::vec3 p = t - glm::dot(t, N) * N;
    const float lp = glm::length(p), lt = glm::length(t);
    Frame f;
    if (finite3(t) && std::isfinite(lp) && lp > 1e-6f * lt && lp > 0.0f) {
        f.n = N;
        f.t = p / lp;
        f.b = sign * glm::cross(N, f.t);
    } else {
        f = orthonormal_basis(N);
        f.b *= sign;
    }
    return f;
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T22): Gram–Schmidt T against N, B = w·cross(N, T); degenerate tangent → orthonormal_basis.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: tbn_frame");
}

glm::vec3 normal_from_map(const Frame& frame, const glm::vec3& rgb, float scale) {
    // BEGIN SOLUTION
    const glm::vec3 ts = (2.0f * rgb - 1.0f) * glm::vec3(scale, scale, 1.0f);
    const glm::vec3 w = frame.to_world(ts);
    const float l = glm::length(w);
    if (!(l > 0.0f) || !std::isfinite(l)) return frame.n;
    return w / l;
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T23): n_ts = (2·rgb − 1)·(scale, scale, 1), into the world with the frame, normalise.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: normal_from_map");
}

glm::dvec2 height_derivatives(const ImageF& height, const glm::dvec2& uv, WrapMode wrap) {
    // BEGIN SOLUTION
    const int W = height.width(), H = height.height();
    if (W <= 0 || H <= 0) return {0.0, 0.0};
    const double du = 1.0 / W, dv = 1.0 / H;
    const double hu1 = sample_bilinear(height, {uv.x + du, uv.y}, wrap)[0];
    const double hu0 = sample_bilinear(height, {uv.x - du, uv.y}, wrap)[0];
    const double hv1 = sample_bilinear(height, {uv.x, uv.y + dv}, wrap)[0];
    const double hv0 = sample_bilinear(height, {uv.x, uv.y - dv}, wrap)[0];
    return {(hu1 - hu0) * W * 0.5, (hv1 - hv0) * H * 0.5};
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T24a): central differences of bilinear lookups one texel apart, per uv unit.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: height_derivatives");
}

glm::vec3 bump_normal(const glm::vec3& n, const glm::vec3& dpdu, const glm::vec3& dpdv, const glm::dvec2& dh,
                      float k) {
    // BEGIN SOLUTION
    const glm::vec3 tu = dpdu - glm::dot(dpdu, n) * n, tv = dpdv - glm::dot(dpdv, n) * n;
    const glm::vec3 pu = tu + k * static_cast<float>(dh.x) * n;
    const glm::vec3 pv = tv + k * static_cast<float>(dh.y) * n;
    glm::vec3 c = glm::cross(pu, pv);
    const float l = glm::length(c);
    if (!(l > 0.0f) || !std::isfinite(l)) return n;
    c /= l;
    return glm::dot(glm::cross(tu, tv), n) < 0.0f ? -c : c;
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T24b): tangents ⟂ n, tilted by k·dh·n, crossed; keep n's side.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: bump_normal");
}

std::vector<glm::vec3> displace(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                                std::span<const glm::vec2> uvs, const ImageF& height, float k, WrapMode wrap) {
    // BEGIN SOLUTION
    if (normals.size() != positions.size() || uvs.size() != positions.size())
        throw InputError("displace", "need one normal and one uv per position (" + std::to_string(positions.size()) +
                                         " positions, " + std::to_string(normals.size()) + " normals, " +
                                         std::to_string(uvs.size()) + " uvs)");
    std::vector<glm::vec3> out(positions.begin(), positions.end());
    if (height.width() <= 0 || height.height() <= 0) return out;
    for (std::size_t i = 0; i < out.size(); ++i) {
        const float h = sample_bilinear(height, glm::dvec2(uvs[i]), wrap)[0];
        out[i] = positions[i] + k * h * normals[i];
    }
    return out;
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T25): p' = p + k·h(uv)·n per vertex (check the sizes).
    // STUDENT: throw rasterlab::NotImplemented("lab 7: displace");
}

// ---------------------------------------------------------------------------
// Given (not tasks)
// ---------------------------------------------------------------------------

std::vector<glm::vec4> vertex_tangents(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                                       std::span<const glm::vec2> uvs, std::span<const std::uint32_t> indices) {
    if (normals.size() != positions.size() || uvs.size() != positions.size())
        throw InputError("vertex_tangents", "need one normal and one uv per position");
    std::vector<glm::dvec3> su(positions.size(), glm::dvec3(0.0)), sv(positions.size(), glm::dvec3(0.0));
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        const std::uint32_t i0 = indices[t], i1 = indices[t + 1], i2 = indices[t + 2];
        if (i0 >= positions.size() || i1 >= positions.size() || i2 >= positions.size())
            throw InputError("vertex_tangents", "index out of range");
        const UvTangents g = tangent_from_uv(positions[i0], positions[i1], positions[i2], uvs[i0], uvs[i1], uvs[i2]);
        if (!g.ok) continue;
        const glm::dvec2 d1 = glm::dvec2(uvs[i1]) - glm::dvec2(uvs[i0]), d2 = glm::dvec2(uvs[i2]) - glm::dvec2(uvs[i0]);
        const double area = std::abs(d1.x * d2.y - d2.x * d1.y);
        for (std::uint32_t i : {i0, i1, i2}) {
            su[i] += area * glm::dvec3(g.dpdu);
            sv[i] += area * glm::dvec3(g.dpdv);
        }
    }
    std::vector<glm::vec4> out(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
        const Frame f = tbn_frame(normals[i], glm::vec4(glm::vec3(su[i]), 1.0f));
        const float w = glm::dot(glm::dvec3(glm::cross(f.n, f.t)), sv[i]) < 0.0 ? -1.0f : 1.0f;
        out[i] = glm::vec4(f.t, w);
    }
    return out;
}

}  // namespace rasterlab::lab7
