// Lab 7 — the given functions of envmap.hpp (not tasks): the clamped cube lookup,
// building a cube map, loading an environment map from files, the procedural sky.
// Trusted code: always compiled from this file, never from a submission; the
// tasks are in solutions/07_textures/envmap.cpp (labs/07_textures/envmap.cpp for
// students).
#include "07_textures/envmap.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <system_error>

#include "rasterlab/error.hpp"
#include "rasterlab/image_io.hpp"

namespace rasterlab::lab7 {

Texel sample_cube_clamped(const CubeMap& cube, const glm::dvec3& d) {
    if (cube.size() <= 0) return Texel(0.0f);
    const CubeCoord c = cube_coord(d);
    return sample_bilinear(cube.faces[static_cast<std::size_t>(c.face)], c.uv,
                           WrapMode{Wrap::clamp_to_edge, Wrap::clamp_to_edge});
}

Texel EnvironmentMap::sample(const glm::dvec3& d) const {
    if (kind == Kind::cube) return sample_cube(cube, d);
    return sample_bilinear(latlong, latlong_uv(d), WrapMode{Wrap::repeat, Wrap::clamp_to_edge});
}

CubeMap make_cube_map(std::array<ImageF, 6> faces) {
    static const char* names[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
    const int n = faces[0].width();
    for (int k = 0; k < 6; ++k) {
        const ImageF& f = faces[static_cast<std::size_t>(k)];
        if (f.width() <= 0 || f.width() != f.height())
            throw InputError("cube map", std::string("face ") + names[k] + " is not square (" +
                                             std::to_string(f.width()) + "x" + std::to_string(f.height()) + ")");
        if (f.width() != n)
            throw InputError("cube map", std::string("face ") + names[k] + " is " + std::to_string(f.width()) +
                                             " texels, face +X is " + std::to_string(n));
        if (f.channels() != 4)
            throw InputError("cube map", std::string("face ") + names[k] + " must have 4 channels (RGBA)");
    }
    CubeMap c;
    c.faces = std::move(faces);
    return c;
}

namespace {

ImageF to_rgba(const ImageF& img) {
    if (img.channels() == 4) return img;
    ImageF out(img.width(), img.height(), 4, 1.0f);
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
            const float* p = img.pixel(x, y);
            float* q = out.pixel(x, y);
            const int n = img.channels();
            if (n >= 3) {
                for (int c = 0; c < 3; ++c) q[c] = p[c];
            } else {
                q[0] = q[1] = q[2] = p[0];
            }
            if (n == 2) q[3] = p[1];
        }
    return out;
}

}  // namespace

EnvironmentMap load_environment_map(const std::filesystem::path& path) {
    EnvironmentMap env;
    env.source = path.string();
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        static const char* names[6] = {"px", "nx", "py", "ny", "pz", "nz"};
        std::string ext;
        for (const char* e : {"exr", "hdr", "png"})
            if (std::filesystem::exists(path / (std::string("px.") + e), ec)) {
                ext = e;
                break;
            }
        if (ext.empty())
            throw InputError(path.string(), "a cube-map directory needs px.exr, px.hdr or px.png (and nx py ny pz nz)");
        std::array<ImageF, 6> faces;
        for (int k = 0; k < 6; ++k) {
            const std::filesystem::path f = path / (std::string(names[k]) + "." + ext);
            if (!std::filesystem::exists(f, ec))
                throw InputError(f.string(), "cube-map face missing (faces: px nx py ny pz nz, all ." + ext + ")");
            faces[static_cast<std::size_t>(k)] = to_rgba(read_image(f, Encoding::srgb));
            if (faces[static_cast<std::size_t>(k)].width() != faces[static_cast<std::size_t>(k)].height())
                throw InputError(f.string(), "cube-map face is not square");
        }
        try {
            env.cube = make_cube_map(std::move(faces));
        } catch (const InputError& e) {
            throw InputError(path.string(), e.what());
        }
        env.kind = EnvironmentMap::Kind::cube;
        return env;
    }
    if (!std::filesystem::exists(path, ec)) throw InputError(path.string(), "environment map not found");
    env.latlong = to_rgba(read_image(path, Encoding::srgb));
    if (env.latlong.width() <= 0 || env.latlong.height() <= 0)
        throw InputError(path.string(), "environment map is empty");
    env.kind = EnvironmentMap::Kind::latlong;
    return env;
}

Texel procedural_sky(const glm::dvec3& d) {
    const double pi = std::numbers::pi;
    glm::dvec3 c;
    if (d.y >= 0) {
        const double t = std::sqrt(std::clamp(d.y, 0.0, 1.0));
        c = glm::mix(glm::dvec3(0.75, 0.85, 1.0), glm::dvec3(0.15, 0.35, 0.85), t);
    } else {
        c = glm::mix(glm::dvec3(0.35, 0.27, 0.2), glm::dvec3(0.12, 0.09, 0.06), std::sqrt(-d.y));
    }
    const glm::dvec3 sun = glm::normalize(glm::dvec3(0.4, 0.5, -0.75));
    const double cs = glm::dot(d, sun);
    if (cs > 0.995) c = glm::dvec3(6.0, 5.0, 3.5);
    // Grid lines every 30° of longitude and latitude, ~1.2° wide.
    const double lon = std::atan2(d.x, -d.z) * 180.0 / pi, lat = std::asin(std::clamp(d.y, -1.0, 1.0)) * 180.0 / pi;
    const auto near_line = [](double a) {
        const double m = std::fmod(std::abs(a) + 0.6, 30.0);
        return m < 1.2;
    };
    if ((near_line(lon) && std::abs(lat) < 84.0) || near_line(lat)) c *= 0.35;
    return {static_cast<float>(c.x), static_cast<float>(c.y), static_cast<float>(c.z), 1.0f};
}

}  // namespace rasterlab::lab7
