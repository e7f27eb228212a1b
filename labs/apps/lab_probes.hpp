#pragma once
// A student build part-way through the course: probes that run each lab
// function the renderer would need on a tiny input and report the first that
// still throws NotImplemented, so rasterlab_render draws without that lab and
// says so in the plan instead of failing mid-frame. Not a lab file.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "06_shading/shade_draw.hpp"
#include "07_textures/bump.hpp"
#include "07_textures/filters.hpp"
#include "07_textures/texture_shader.hpp"
#include "rasterlab/error.hpp"
#include "rasterlab/image.hpp"
#include "rasterlab/scene.hpp"

namespace rasterlab::apps {

namespace detail {
// "lab 6: repair_normals is not implemented" from a NotImplemented.
inline std::string unfinished(const NotImplemented& e) {
    std::string w = e.what();
    const std::string prefix = "rasterlab::NotImplemented: ";
    if (w.rfind(prefix, 0) == 0) w = w.substr(prefix.size());
    return w + " is not implemented";
}
}  // namespace detail

// A student build part-way through the course: which lab function the
// lighting (Lab 6) or the texturing (Lab 7, with filter m) would need that still
// throws NotImplemented ("" when all are there). The renderer then draws
// without that lab and says so in the plan, instead of failing mid-frame.
inline std::string missing_lab6(lab6::ShadingFrequency f, lab6::ToneMap tone) {
    try {
        const std::vector<glm::vec3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
        const std::vector<std::uint32_t> idx{0, 1, 2};
        lab6::Uniforms u;
        u.frequency = f;
        u.normal = lab6::normal_matrix(glm::mat4(1.0f));
        u.lights = {lab6::make_light(Light{}, glm::mat4(1.0f))};
        const lab6::LitDraw d = lab6::vertex_stage(p, lab6::repair_normals(p, idx, {}), idx, u);
        lab6::FragmentIn in;
        for (int k = 0; k < 3; ++k) in.v[k] = &d.vertices[static_cast<std::size_t>(k)];
        (void)lab6::to_display(lab6::fragment_shader(in, u), tone);
        lab6::Surface s{glm::vec3(0.2f), glm::vec3(0, 0, 1)};
        s.normal = lab6::shading_normal(lab6::interpolate_normal(s.normal, s.normal, s.normal, glm::vec3(1.0f / 3)), true, false);
        (void)lab6::face_normal(p[0], p[1], p[2]);
        (void)lab6::blinn_phong(s, glm::vec3(0, 0, 1), u.material, u.lights, glm::vec3(0.1f));
    } catch (const NotImplemented& e) {
        return detail::unfinished(e);
    }
    return "";
}

inline std::string missing_lab7(const lab7::FilterMethod& m) {
    try {
        (void)lab7::perspective_weights(glm::dvec3(1.0 / 3), glm::dvec3(1.0));
        ImageF img(2, 2, 4);
        img.fill(0.5f);
        const lab7::FilteredTexture t(img, m);
        (void)t.sample({0.3, 0.6}, lab7::UvDerivatives{{0.7, 0.1}, {0.05, 0.6}});
    } catch (const NotImplemented& e) {
        return detail::unfinished(e);
    }
    return "";
}

inline std::string missing_bump() {
    try {
        const std::vector<glm::vec3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, n(3, glm::vec3(0, 0, 1));
        const std::vector<glm::vec2> uv{{0, 0}, {1, 0}, {0, 1}};
        const std::vector<std::uint32_t> idx{0, 1, 2};
        const std::vector<glm::vec4> t = lab7::vertex_tangents(p, n, uv, idx);
        ImageF img(2, 2, 4);
        img.fill(0.5f);
        (void)lab7::normal_from_map(lab7::tbn_frame(n[0], t[0]), glm::vec3(lab7::sample_bilinear(img, {0.3, 0.6})), 1.0f);
    } catch (const NotImplemented& e) {
        return detail::unfinished(e);
    }
    return "";
}

}  // namespace rasterlab::apps
