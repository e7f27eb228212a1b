#pragma once
// From a Scene to Lab 3's draw calls: nodes flattened with their model
// matrices, the camera from the file (or a default framing), flat colour per
// material. Uses Lab 2 for every matrix (model_matrix, view_matrix, m_clip,
// m_ortho), so a build with the student's Lab 2 renders with the student's
// matrices.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <glm/glm.hpp>

#include "02_viewing/viewing.hpp"
#include "03_rasterization/draw.hpp"
#include "rasterlab/error.hpp"
#include "rasterlab/scene.hpp"

namespace rasterlab::lab3 {

struct SceneView {
    std::vector<DrawCall> draws;  // spans point into the Scene: keep it alive
    std::string camera;           // where the camera came from, for --explain
};

namespace detail {

struct Instance {
    int mesh;
    glm::mat4 world;
};

inline void walk(const Scene& s, int node, const glm::mat4& parent, std::vector<Instance>& meshes,
                 std::vector<std::pair<int, glm::mat4>>& cameras) {
    const Node& n = s.nodes[static_cast<std::size_t>(node)];
    const glm::mat4 world = parent * lab2::model_matrix(n);
    if (n.mesh >= 0) meshes.push_back({n.mesh, world});
    if (n.camera >= 0) cameras.emplace_back(n.camera, world);
    for (int c : n.children) walk(s, c, world, meshes, cameras);
}

// One DrawCall per primitive of every placed mesh, in the walk's order.
inline void add_draws(const Scene& scene, const std::vector<Instance>& meshes, const glm::mat4& view,
                      const glm::mat4& proj, SceneView& out) {
    for (const auto& m : meshes) {
        const glm::dmat4 mvp = glm::dmat4(proj) * glm::dmat4(view) * glm::dmat4(m.world);
        for (const Primitive& p : scene.meshes[static_cast<std::size_t>(m.mesh)].primitives) {
            DrawCall d;
            d.positions = p.positions;
            d.indices = p.indices;
            d.mvp = mvp;
            d.color = p.material >= 0 ? scene.materials[static_cast<std::size_t>(p.material)].base_color_factor
                                      : glm::vec4(1.0f);
            out.draws.push_back(d);
        }
    }
}

}  // namespace detail

// camera: index into scene.cameras, or -1 for the first camera met in the node
// tree (or, when the scene has none, a default camera framing its bounds).
// A camera index the file does not have, or a camera no node uses, is an
// InputError naming "--camera".
inline SceneView flatten_scene(const Scene& scene, int width, int height, int camera = -1) {
    std::vector<detail::Instance> meshes;
    std::vector<std::pair<int, glm::mat4>> cams;
    for (int r : scene.roots) detail::walk(scene, r, glm::mat4(1.0f), meshes, cams);

    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    SceneView out;
    glm::mat4 view(1.0f), proj(1.0f);
    const std::pair<int, glm::mat4>* chosen = nullptr;
    if (camera >= 0) {
        if (camera >= static_cast<int>(scene.cameras.size()))
            throw InputError("--camera", fmt::format("camera {} does not exist (the file has {})", camera,
                                                     scene.cameras.size()));
        for (const auto& c : cams)
            if (c.first == camera) {
                chosen = &c;
                break;
            }
        if (!chosen) throw InputError("--camera", fmt::format("camera {} is not placed by any node of the scene", camera));
    } else if (!cams.empty()) {
        chosen = &cams.front();
    }
    if (chosen) {
        const Camera& cam = scene.cameras[static_cast<std::size_t>(chosen->first)];
        const glm::mat4& w = chosen->second;
        // A glTF camera looks down its node's −Z with +Y up.
        const glm::vec3 eye(w[3]), gaze = -glm::vec3(w[2]), up(w[1]);
        view = lab2::view_matrix(eye, gaze, up);
        if (cam.type == Camera::Type::perspective) {
            // No far plane in the file (infinite projection): a far one, 1e6·near.
            const float zfar = std::isfinite(cam.zfar) ? cam.zfar : cam.znear * 1e6f;
            proj = lab2::m_clip(cam.yfov, aspect, -cam.znear, -zfar);
        } else {
            proj = lab2::m_ortho(-cam.xmag, cam.xmag, -cam.ymag, cam.ymag, -cam.znear, -cam.zfar);
        }
        out.camera = fmt::format("camera {} '{}' of the file ({}, viewport aspect {:.4f})", chosen->first, cam.name,
                                 cam.type == Camera::Type::perspective ? "perspective" : "orthographic", aspect);
    } else {
        // Default: look at the bounding sphere of every placed vertex, towards −Z.
        glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
        for (const auto& m : meshes)
            for (const Primitive& p : scene.meshes[static_cast<std::size_t>(m.mesh)].primitives)
                for (const glm::vec3& v : p.positions) {
                    const glm::vec3 q(m.world * glm::vec4(v, 1.0f));
                    lo = glm::min(lo, q);
                    hi = glm::max(hi, q);
                }
        glm::vec3 centre(0.0f);
        float radius = 1.0f;
        if (lo.x <= hi.x) {
            centre = 0.5f * (lo + hi);
            radius = std::max(0.5f * glm::length(hi - lo), 1e-6f);
        }
        const float fovy = glm::radians(45.0f);
        const float dist = radius / std::sin(0.5f * fovy) * 1.05f;
        const float znear = std::max(dist - 1.5f * radius, 1e-3f * dist), zfar = dist + 1.5f * radius;
        // From the +Z side and a little above, so flat scenes are not seen edge-on.
        const glm::vec3 dir = glm::normalize(glm::vec3(0.0f, 0.35f, 1.0f));
        view = lab2::view_matrix(centre + dist * dir, -dir, glm::vec3(0, 1, 0));
        proj = lab2::m_clip(fovy, aspect, -znear, -zfar);
        out.camera = fmt::format("default: the file has no camera; looking towards -Z (from 19 deg above) at the scene's bounds "
                                 "(centre {:.3g} {:.3g} {:.3g}, radius {:.3g}), fovY 45 deg",
                                 centre.x, centre.y, centre.z, radius);
    }
    detail::add_draws(scene, meshes, view, proj, out);
    return out;
}

// An explicit camera (rasterlab_render --eye/--target/...; rasterlab_view's
// orbit): a perspective camera at `eye` looking at `target`, `up` the up
// direction, vertical field of view fovy (radians), near and far plane
// distances 0 < znear < zfar. The matrices are Lab 2's (view_matrix, m_clip).
struct LookAt {
    glm::vec3 eye{0.0f, 0.0f, 1.0f}, target{0.0f}, up{0.0f, 1.0f, 0.0f};
    float fovy = 0.7853981634f;
    float znear = 0.1f, zfar = 100.0f;
};

// The scene's draws seen by an explicit camera; `camera` describes it (for --explain).
inline SceneView flatten_scene(const Scene& scene, int width, int height, const LookAt& cam, std::string camera) {
    std::vector<detail::Instance> meshes;
    std::vector<std::pair<int, glm::mat4>> cams;
    for (int r : scene.roots) detail::walk(scene, r, glm::mat4(1.0f), meshes, cams);
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    const glm::mat4 view = lab2::view_matrix(cam.eye, cam.target - cam.eye, cam.up);
    const glm::mat4 proj = lab2::m_clip(cam.fovy, aspect, -cam.znear, -cam.zfar);
    SceneView out;
    out.camera = std::move(camera);
    detail::add_draws(scene, meshes, view, proj, out);
    return out;
}

}  // namespace rasterlab::lab3
