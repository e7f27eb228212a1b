// This file is yours to edit: fill in the function bodies marked TODO.
// It was generated from the reference by `./lab sync` (tools/skelgen.py);
// instructors: edit solutions/02_viewing/viewing.cpp instead, never this file.
// Lab 2 — viewing: the reference bodies.
//
// This file is the ONE source of both the solution and the student skeleton:
// tools/skelgen.py replaces each reference block (between the solution markers)
// with the student lines that follow it and writes labs/02_viewing/viewing.cpp.
// The contract of every function is in labs/02_viewing/viewing.hpp.
#include "02_viewing/viewing.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "01_transforms/transforms.hpp"
#include "rasterlab/error.hpp"

namespace rasterlab::lab2 {

namespace {

// Input checks shared by the functions below; `where` names the caller.
// (Helpers outside function bodies are copied into the skeleton unchanged:
// students may use them.)
[[maybe_unused]] bool finite(double v) { return std::isfinite(v); }
[[maybe_unused]] bool finite(const glm::vec3& v) { return finite(v.x) && finite(v.y) && finite(v.z); }

[[maybe_unused]] void require(bool ok, const char* where, const std::string& reason) {
    if (!ok) throw InputError(where, reason);
}

// n and f are the z of the near and far planes: f < n < 0 (the camera looks down −z).
[[maybe_unused]] void require_near_far(const char* where, double n, double f) {
    require(finite(n) && finite(f), where, "n and f must be finite");
    require(n < 0, where, "n must be negative (the z of the near plane; the camera looks down -z)");
    require(f < n, where, "need f < n (the far plane is further down -z than the near plane)");
}

}  // namespace

// ---------------------------------------------------------------- Part A: model and view

glm::mat4 model_matrix(const glm::vec3& translation, const glm::quat& rotation, const glm::vec3& scale) {
    // TODO(Lab2.T1): 「Viewing（观测）变换 › Model（模型）变形」 T·R·S; use lab1::quat_to_matrix.
    throw rasterlab::NotImplemented("lab 2: model_matrix");
}

glm::mat4 model_matrix(const Node& node) {
    // TODO(Lab2.T1): the node's own matrix if it has one, else T·R·S.
    throw rasterlab::NotImplemented("lab 2: model_matrix(Node)");
}

glm::mat4 view_matrix(const glm::vec3& eye, const glm::vec3& gaze, const glm::vec3& up) {
    // TODO(Lab2.T2): 「Viewing（观测）变换 › view（视图）变换」 M_view = R_view · T_view.
    // Write R_view⁻¹ (columns ĝ×t̂, t̂, −ĝ; t made ⟂ g), transpose it. Errors: see the header.
    throw rasterlab::NotImplemented("lab 2: view_matrix");
}

// ---------------------------------------------------------------- Part B: projection

glm::mat4 m_ortho(float l, float r, float b, float t, float n, float f) {
    // TODO(Lab2.T3): 「Projection (投影) 变换 › 正交投影」 Scale · Translate (centre, then scale).
    throw rasterlab::NotImplemented("lab 2: m_ortho");
}

glm::mat4 m_persp_to_ortho(float n, float f) {
    // TODO(Lab2.T4): 「Projection (投影) 变换 › 透视投影」 the squish; see the handout.
    throw rasterlab::NotImplemented("lab 2: m_persp_to_ortho");
}

double squished_z(double z, double n, double f) {
    // TODO(Lab2.T4): the third row of M_persp→ortho, divided by w = z.
    throw rasterlab::NotImplemented("lab 2: squished_z");
}

glm::mat4 m_persp(float l, float r, float b, float t, float n, float f) {
    // TODO(Lab2.T5): 「Projection (投影) 变换 › 透视投影」 M_persp = M_ortho · M_persp→ortho.
    throw rasterlab::NotImplemented("lab 2: m_persp");
}

Frustum frustum_from_fovy(float fovy, float aspect, float n) {
    // TODO(Lab2.T6): 「光栅化 › 透视投影补充」 t = |n| tan(fovY/2), r = aspect · t.
    throw rasterlab::NotImplemented("lab 2: frustum_from_fovy");
}

glm::mat4 m_persp(float fovy, float aspect, float n, float f) {
    // TODO(Lab2.T6): m_persp of frustum_from_fovy(fovy, aspect, n).
    throw rasterlab::NotImplemented("lab 2: m_persp(fovy)");
}

glm::mat4 m_clip(float fovy, float aspect, float n, float f) {
    // TODO(Lab2.T7): −1 · m_persp, so that w > 0 in front of the camera.
    throw rasterlab::NotImplemented("lab 2: m_clip");
}

// ---------------------------------------------------------------- Part C: viewport

glm::mat4 m_viewport(int width, int height) {
    // TODO(Lab2.T8): 「光栅化 › viewport transform」 [−1,1]² → [0,w]×[0,h], z unchanged.
    throw rasterlab::NotImplemented("lab 2: m_viewport");
}

}  // namespace rasterlab::lab2
