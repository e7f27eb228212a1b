// Lab 6 — the given functions of shading.hpp (not tasks): a glTF light placed in
// the world, and the normal matrix. Trusted code: always compiled from this file,
// never from a submission; the tasks are in solutions/06_shading/shading.cpp
// (labs/06_shading/shading.cpp for students).
#include "06_shading/shading.hpp"

#include <cmath>
#include <string>

#include "rasterlab/error.hpp"

namespace rasterlab::lab6 {

PunctualLight make_light(const Light& light, const glm::mat4& world) {
    const std::string where = "light '" + light.name + "'";
    if (!std::isfinite(light.intensity) || light.intensity < 0.0f)
        throw InputError(where, "intensity must be finite and >= 0");
    for (int c = 0; c < 3; ++c)
        if (!std::isfinite(light.color[c]) || light.color[c] < 0.0f)
            throw InputError(where, "color must be finite and >= 0");
    if (!(light.range > 0.0f)) throw InputError(where, "range must be > 0");
    PunctualLight p;
    p.type = light.type;
    p.position = Vec3(world * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    p.direction = safe_normalize(Vec3(world * glm::vec4(0.0f, 0.0f, -1.0f, 0.0f)));
    if (p.type != Light::Type::point && p.direction == Vec3(0.0f))
        throw InputError(where, "the node's matrix maps the light's -Z axis to zero");
    p.color = light.color;
    p.intensity = light.intensity;
    p.range = light.range;
    p.inner_cone = light.inner_cone;
    p.outer_cone = light.outer_cone;
    return p;
}

glm::mat3 normal_matrix(const glm::mat4& model) {
    const glm::mat3 m(model);
    const float det = glm::determinant(m);
    if (!(std::abs(det) > 0.0f) || !std::isfinite(det)) return glm::mat3(0.0f);
    return glm::transpose(glm::inverse(m));
}

}  // namespace rasterlab::lab6
