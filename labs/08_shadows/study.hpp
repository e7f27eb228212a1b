#pragma once
// Lab 8's error-against-time study: shadow-map visibility (any resolution,
// any PCF size) against the exact, ray-cast visibility (raycast.hpp).
//
// How a configuration is measured (the same for every row):
//   * The shaded points come from primary rays through the pixel centres
//     (double precision, the BVH's nearest hit): P and the geometric normal n
//     (the hit triangle's, turned to face the eye). Both methods are asked
//     about the SAME points, so the error is the visibility's alone, not a
//     difference in where the eye pass put its samples.
//   * A pixel counts ("shaded pixel") when its ray hits the scene and n·l > 0:
//     where n·l ≤ 0 the direct term is 0 whatever the visibility, so no method
//     can be wrong there.
//   * Reference: visible ⇔ no triangle meets the segment from P + ε·n to the
//     light (point/spot: t ∈ (0, 1) on dir = light − origin; directional:
//     t ∈ (0, ∞) on dir = −direction), ε = kOffset × the scene's diagonal.
//   * Binary error: the fraction of shaded pixels where (v ≥ 0.5) differs from
//     the reference (PCF 1 gives v ∈ {0, 1}, so this is "wrong visibility").
//     RMSE: sqrt(mean (v − v_ref)²) over the shaded pixels (for PCF 1 its
//     square equals the binary error exactly).
//   * Time: pass 1 (build the light's depth map) + pass 2B (visibility of
//     every shaded point), process CPU time, one thread. The eye pass is the
//     same for every row and is left out.
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "06_shading/shading.hpp"
#include "08_shadows/raycast.hpp"
#include "08_shadows/shadow_shader.hpp"
#include "rasterlab/procedural.hpp"
#include "rasterlab/timer.hpp"
#include "rasterlab/engine/counters.hpp"

namespace rasterlab::lab8::study {

// One triangle mesh placed in the world.
struct StudyMesh {
    std::string name;
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> indices;
    glm::mat4 model{1.0f};
};

struct StudyCamera {
    glm::dvec3 eye{0.0, 0.0, 5.0}, centre{0.0}, up{0.0, 1.0, 0.0};
    double fovy_deg = 45.0, znear = 0.1, zfar = 100.0;
};

struct StudyScene {
    std::string name, description;
    int width = 0, height = 0;
    std::vector<StudyMesh> meshes;
    StudyCamera camera;
    lab6::PunctualLight light;
    CullMode cull = CullMode::back;  // of the shadow pass (the main pass's mode)
};

// Self-intersection offset of the shadow rays, relative to the scene's diagonal.
inline constexpr double kOffset = 1e-7;

// Every triangle of the scene in world space (double), in draw order.
inline std::vector<Triangle> world_triangles(const StudyScene& s) {
    std::vector<Triangle> out;
    for (const StudyMesh& m : s.meshes) {
        const glm::dmat4 M(m.model);
        for (std::size_t i = 0; i + 2 < m.indices.size(); i += 3) {
            Triangle t;
            for (int k = 0; k < 3; ++k)
                t[static_cast<std::size_t>(k)] =
                    glm::dvec3(M * glm::dvec4(glm::dvec3(m.positions[m.indices[i + static_cast<std::size_t>(k)]]), 1.0));
            out.push_back(t);
        }
    }
    return out;
}

// The eye's view of the scene: per pixel (row 0 = bottom) the surface point,
// its geometric normal and whether it counts for the comparison.
struct EyePoints {
    int width = 0, height = 0;
    std::vector<glm::dvec3> p, n;   // per pixel
    std::vector<unsigned char> hit;  // the primary ray hit the scene
    std::vector<unsigned char> shaded;  // hit and n·l > 0
    double diagonal = 1.0;           // of the scene's bounding box
    long long shaded_count = 0;
};

// Toward the light from P (unit), and the shadow ray's t_max (1 for a point or
// spot light on dir = light − origin, +∞ for a directional light on dir = l).
inline glm::dvec3 to_light(const lab6::PunctualLight& L, const glm::dvec3& P) {
    if (L.type == Light::Type::directional) return -glm::normalize(glm::dvec3(L.direction));
    return glm::normalize(glm::dvec3(L.position) - P);
}

inline Ray shadow_ray(const lab6::PunctualLight& L, const glm::dvec3& P, const glm::dvec3& n, double eps,
                      double* t_max) {
    const glm::dvec3 o = P + eps * n;
    if (L.type == Light::Type::directional) {
        *t_max = std::numeric_limits<double>::infinity();
        return {o, -glm::normalize(glm::dvec3(L.direction))};
    }
    *t_max = 1.0;
    return {o, glm::dvec3(L.position) - o};
}

// Exact visibility of P (normal n facing the light side) from the light.
inline bool ray_visible(const Bvh& bvh, const lab6::PunctualLight& L, const glm::dvec3& P, const glm::dvec3& n,
                        double eps) {
    double t_max = 0.0;
    const Ray r = shadow_ray(L, P, n, eps, &t_max);
    return !bvh.occluded(r, 0.0, t_max);
}

inline glm::dmat4 camera_view_proj(const StudyScene& s) {
    const StudyCamera& c = s.camera;
    return glm::perspective(glm::radians(c.fovy_deg), static_cast<double>(s.width) / s.height, c.znear, c.zfar) *
           glm::lookAt(c.eye, c.centre, c.up);
}

// Primary rays through the pixel centres ((x + ½, y + ½), y up).
inline EyePoints eye_points(const StudyScene& s, const Bvh& bvh) {
    EyePoints e;
    e.width = s.width;
    e.height = s.height;
    const std::size_t n = static_cast<std::size_t>(s.width) * static_cast<std::size_t>(s.height);
    e.p.assign(n, glm::dvec3(0.0));
    e.n.assign(n, glm::dvec3(0.0));
    e.hit.assign(n, 0);
    e.shaded.assign(n, 0);
    Aabb box;
    for (const Triangle& t : bvh.soup())
        for (const glm::dvec3& q : t) box.grow(q);
    e.diagonal = bvh.triangles() ? std::max(glm::length(box.hi - box.lo), 1e-300) : 1.0;
    const glm::dmat4 inv = glm::inverse(camera_view_proj(s));
    const std::span<const Triangle> soup = bvh.soup();
    for (int y = 0; y < s.height; ++y)
        for (int x = 0; x < s.width; ++x) {
            const double nx = 2.0 * (x + 0.5) / s.width - 1.0, ny = 2.0 * (y + 0.5) / s.height - 1.0;
            // From the eye to the far plane's point of the pixel centre: t ∈ (0, 1).
            const glm::dvec4 b = inv * glm::dvec4(nx, ny, 1.0, 1.0);
            const glm::dvec3 o = s.camera.eye, far = glm::dvec3(b) / b.w;
            int tri = -1;
            const RayHit h = bvh.closest({o, far - o}, 0.0, 1.0, &tri);
            if (!h.hit) continue;
            const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(s.width) +
                                  static_cast<std::size_t>(x);
            const Triangle& t = soup[static_cast<std::size_t>(tri)];
            glm::dvec3 ng = glm::normalize(glm::cross(t[1] - t[0], t[2] - t[0]));
            if (glm::dot(ng, far - o) > 0.0) ng = -ng;  // face the eye
            const glm::dvec3 P = o + h.t * (far - o);
            e.p[i] = P;
            e.n[i] = ng;
            e.hit[i] = 1;
            if (glm::dot(ng, to_light(s.light, P)) > 0.0) {
                e.shaded[i] = 1;
                ++e.shaded_count;
            }
        }
    return e;
}

// The reference visibility per pixel (1 lit, 0 shadowed; 0 where not shaded).
inline std::vector<float> reference_visibility(const StudyScene& s, const Bvh& bvh, const EyePoints& e) {
    std::vector<float> v(e.p.size(), 0.0f);
    for (std::size_t i = 0; i < v.size(); ++i)
        if (e.shaded[i]) v[i] = ray_visible(bvh, s.light, e.p[i], e.n[i], kOffset * e.diagonal) ? 1.0f : 0.0f;
    return v;
}

// What the study asks of a shadow-mapping method.
class ShadowMethod {
public:
    virtual ~ShadowMethod() = default;
    // Pass 1: the light's depth map at resolution × resolution.
    virtual void build(const StudyScene& s, int resolution) = 0;
    // Pass 2B: visibility in [0, 1] of world point P (geometric normal n) with a k×k PCF kernel.
    virtual float visibility(const glm::dvec3& P, const glm::dvec3& n, int pcf) const = 0;
    virtual std::string describe() const = 0;
};

// ----------------------------------------------------------------------------
// Lab 8's shadow mapping as a ShadowMethod
// ----------------------------------------------------------------------------

// The bias of the study's maps, in window depth. Acne comes from comparing a
// surface with its own depth image: a tap r texels from the point's texel
// differs from the point's depth by about (r + ½) texels times the depth slope
// (texel size × tan θ × depth per unit length), so the bias is
//   constant = c256·256/R,
//   slope    = s256·256/R·(r + 1)    (r = (k − 1)/2, the PCF kernel's radius),
//   max      = constant + max_tan·slope  (tan θ is clamped at max_tan: grazing light),
// a fit at 256² that scales with the texel (a bias fitted to one resolution
// is too large — peter-panning — at a finer one) and with the kernel.
struct StudyBias {
    float c256 = 0.003f, s256 = 0.006f, max_tan = 40.0f;
};

inline lab8::ShadowBias study_bias(const StudyBias& sb, int resolution, int pcf) {
    const float f = 256.0f / static_cast<float>(std::max(1, resolution));
    const float r = static_cast<float>(std::max(0, (pcf - 1) / 2));
    lab8::ShadowBias b;
    b.constant = sb.c256 * f;
    b.slope = sb.s256 * f * (r + 1.0f);
    b.max = b.constant + sb.max_tan * b.slope;
    return b;
}

// Lab 8's shadow mapping exactly as the renderer runs it (shadow_shader.hpp):
// pass 1 = light_cameras (T1 directional, fitted to the scene's box; T2 spot;
// T3b × 6 for a point light) + render_light_shadow (ShadowPass); pass 2B =
// light_visibility (T3a cube_face, T4 shadow_coord, T5 depth_bias with n·l of
// the geometric normal, T6 / T7). The box is every triangle of the scene (the
// study's scenes are all visible receivers and casters).
class Lab8ShadowMaps : public ShadowMethod {
public:
    explicit Lab8ShadowMaps(int threads = 1, StudyBias bias = {}) : pass_(threads), sbias_(bias) {}

    void build(const StudyScene& s, int resolution) override {
        casters_.clear();
        Aabb box;
        for (const StudyMesh& m : s.meshes) {
            casters_.push_back({m.positions, m.indices, glm::dmat4(m.model)});
            const glm::dmat4 M(m.model);
            for (const glm::vec3& p : m.positions) box.grow(glm::dvec3(M * glm::dvec4(glm::dvec3(p), 1.0)));
        }
        light_ = s.light;
        resolution_ = resolution;
        RunReport report;
        render_light_shadow(pass_, casters_, light_cameras(s.light, Box{box.lo, box.hi}), glm::dvec3(s.light.position),
                            resolution, s.cull, shadow_, report);
        passes_ = report.count(counters::shadow_passes);
    }

    float visibility(const glm::dvec3& P, const glm::dvec3& n, int k) const override {
        shadow_.bias = study_bias(sbias_, resolution_, k);
        shadow_.pcf = k;
        return light_visibility(shadow_, P, glm::dot(n, to_light(light_, P)));
    }

    std::string describe() const override {
        return fmt::format("Lab 8 shadow maps ({} map(s) per frame; bias in window depth: c = {}*256/R, "
                           "s = {}*256/R*(r+1), max = c + {}*s)",
                           passes_, sbias_.c256, sbias_.s256, sbias_.max_tan);
    }

    const LightShadow& shadow() const { return shadow_; }
    // The maps for a caller that sets its own bias and filter (instead of copying
    // six 2048² maps to change two numbers); visibility() sets them again per query.
    LightShadow& shadow() { return shadow_; }

private:
    ShadowPass pass_;
    std::vector<Caster> casters_;
    mutable LightShadow shadow_;  // bias and pcf are set per query (the study calls from one thread)
    lab6::PunctualLight light_;
    StudyBias sbias_;
    int resolution_ = 1;
    long long passes_ = 0;
};

// Pass 2B over every shaded pixel (0 elsewhere).
inline std::vector<float> method_visibility(const ShadowMethod& m, const EyePoints& e, int pcf) {
    std::vector<float> v(e.p.size(), 0.0f);
    for (std::size_t i = 0; i < v.size(); ++i)
        if (e.shaded[i]) v[i] = m.visibility(e.p[i], e.n[i], pcf);
    return v;
}

struct Errors {
    long long shaded = 0, wrong = 0;  // wrong: (v ≥ ½) ≠ reference
    long long false_shadow = 0;      // reference lit, method dark (acne, blocky edges)
    long long false_light = 0;       // reference dark, method lit (peter-panning, outside the map)
    double wrong_fraction = 0.0, rmse = 0.0;
    bool finite = true;              // every visibility finite and in [0, 1]
};

inline Errors compare(const EyePoints& e, const std::vector<float>& ref, const std::vector<float>& v) {
    Errors r;
    double sq = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (!e.shaded[i]) continue;
        ++r.shaded;
        if (!(v[i] >= 0.0f && v[i] <= 1.0f)) {
            r.finite = false;
            ++r.wrong;
            sq += 1.0;
            continue;
        }
        const bool lit = v[i] >= 0.5f, ref_lit = ref[i] >= 0.5f;
        if (lit != ref_lit) {
            ++r.wrong;
            ++(lit ? r.false_light : r.false_shadow);
        }
        const double d = static_cast<double>(v[i]) - static_cast<double>(ref[i]);
        sq += d * d;
    }
    if (r.shaded > 0) {
        r.wrong_fraction = static_cast<double>(r.wrong) / static_cast<double>(r.shaded);
        r.rmse = std::sqrt(sq / static_cast<double>(r.shaded));
    }
    return r;
}

// ----------------------------------------------------------------------------
// Scenes
// ----------------------------------------------------------------------------

inline StudyMesh mesh_of(const Mesh& m, const glm::mat4& model = glm::mat4(1.0f)) {
    StudyMesh s;
    s.name = m.name;
    for (const Primitive& p : m.primitives) {
        const auto base = static_cast<std::uint32_t>(s.positions.size());
        s.positions.insert(s.positions.end(), p.positions.begin(), p.positions.end());
        for (std::uint32_t i : p.indices) s.indices.push_back(base + i);
    }
    s.model = model;
    return s;
}

// The standard benchmark scene, make_benchmark_scene() (rasterlab/procedural.hpp;
// docs/performance.md) (sphere 256×128 on
// the 64×64-cell ground, point light at (3, 5, 2), the spec's camera) at
// width × height (the spec's 1920×1080 scaled down; the aspect is the spec's
// only when 16:9).
inline StudyScene bench_scene(int width = 480, int height = 270) {
    const Scene b = make_benchmark_scene();
    StudyScene s;
    s.name = "bench";
    s.description = fmt::format("the benchmark scene (sphere + ground, point light at (3,5,2)) at {}x{}", width, height);
    s.width = width;
    s.height = height;
    for (const Mesh& m : b.meshes) s.meshes.push_back(mesh_of(m));
    s.camera = {{0.0, 1.5, 4.0}, {0.0, 0.5, 0.0}, {0.0, 1.0, 0.0}, 45.0, 0.1, 100.0};
    s.light.type = Light::Type::point;
    s.light.position = {3.0f, 5.0f, 2.0f};
    s.light.intensity = 30.0f;
    return s;
}

// The analytic scene: a 1×1 square occluder at height h (x, z in
// [−½, ½], normal +y) over the ground y = 0 (x, z in [−4, 4]), under a
// directional light travelling along `dir`. The exact shadow is the square
// moved along dir onto the ground: a ground point Q is shadowed iff
// Q + (h / l.y)·l (l = −dir) lies in the square (tests/lab08/study_util.hpp).
inline StudyScene square_scene(int width = 160, int height = 120, glm::vec3 dir = {-0.4f, -1.0f, -0.3f},
                               float h = 1.0f) {
    StudyScene s;
    s.name = "square";
    s.description = fmt::format("a 1x1 square at height {} over the ground, directional light along ({:.2f}, {:.2f}, {:.2f})",
                                h, dir.x, dir.y, dir.z);
    s.width = width;
    s.height = height;
    s.meshes.push_back(mesh_of(make_plane(4.0f, 1)));
    s.meshes.back().name = "ground";
    s.meshes.push_back(mesh_of(make_plane(0.5f, 1), glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, h, 0.0f))));
    s.meshes.back().name = "square";
    s.camera = {{0.0, 5.0, 5.0}, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, 50.0, 0.1, 100.0};
    s.light.type = Light::Type::directional;
    s.light.direction = glm::normalize(dir);
    s.light.intensity = 1.0f;
    return s;
}

// ----------------------------------------------------------------------------
// Timing (CPU time: rasterlab::process_cpu_ms)
// ----------------------------------------------------------------------------

struct StudyRow {
    std::string scene;
    int resolution = 0, pcf = 1;
    Errors err;
    double median_ms = 0.0, min_ms = 0.0;
    bool front = false;
};

// Marks the rows of each scene that no other row of that scene dominates
// (time ≤ and RMSE ≤, one of them <).
inline void mark_front(std::vector<StudyRow>& rows) {
    for (StudyRow& a : rows) {
        a.front = true;
        for (const StudyRow& b : rows) {
            if (&a == &b || a.scene != b.scene) continue;
            const bool no_worse = b.median_ms <= a.median_ms && b.err.rmse <= a.err.rmse;
            const bool better = b.median_ms < a.median_ms || b.err.rmse < a.err.rmse;
            if (no_worse && better) {
                a.front = false;
                break;
            }
        }
    }
}

// The sweep on one scene; runs = timed repetitions (median), 0 = errors only.
inline std::vector<StudyRow> run_study(const StudyScene& s, ShadowMethod& m, const std::vector<int>& resolutions,
                                       const std::vector<int>& pcfs, int runs) {
    const Bvh bvh(world_triangles(s));
    const EyePoints e = eye_points(s, bvh);
    const std::vector<float> ref = reference_visibility(s, bvh, e);
    std::vector<StudyRow> rows;
    for (int res : resolutions)
        for (int k : pcfs) {
            StudyRow row;
            row.scene = s.name;
            row.resolution = res;
            row.pcf = k;
            m.build(s, res);
            row.err = compare(e, ref, method_visibility(m, e, k));
            if (runs > 0) {
                std::vector<double> t;
                for (int r = 0; r <= runs; ++r) {  // one warm-up
                    const double t0 = process_cpu_ms();
                    m.build(s, res);
                    const std::vector<float> v = method_visibility(m, e, k);
                    const double dt = process_cpu_ms() - t0;
                    if (r > 0) t.push_back(dt);
                    if (v.size() != e.p.size()) throw Error("lab 8 study: visibility image of the wrong size");
                }
                const TimingStats ts = summarize_ms(t);
                row.median_ms = ts.median_ms;
                row.min_ms = ts.min_ms;
            }
            rows.push_back(row);
        }
    mark_front(rows);
    return rows;
}

inline std::string study_table(const std::vector<StudyRow>& rows) {
    std::string t =
        "| scene | map | PCF | shaded px | wrong (binary) | false shadow | false light | RMSE | median CPU ms | front |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|:---:|\n";
    for (const StudyRow& r : rows)
        t += fmt::format("| {} | {}² | {}×{} | {} | {:.3f} % | {} | {} | {:.4f} | {:.2f} | {} |\n", r.scene,
                         r.resolution, r.pcf, r.pcf, r.err.shaded, 100.0 * r.err.wrong_fraction, r.err.false_shadow,
                         r.err.false_light, r.err.rmse, r.median_ms, r.front ? "yes" : "");
    return t;
}

}  // namespace rasterlab::lab8::study
