// The render plan's rules, checked by COUNTING the work rasterlab_render does
// (scene_render.hpp's counters, incremented where the work happens), not by
// reading the plan's text. Each rule is run on a scene without the need (the
// work must not happen) and on one with it (it must, so the check can fail).
// The fixture scenes are written with common's write_glb and read back with
// load_gltf into a scratch directory, so the loader's path is the program's.
// Not a lab: tag [apps], no points.
#include "support/catch.hpp"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "07_textures/bump.hpp"
#include "apps/scene_render.hpp"
#include "rasterlab/color.hpp"
#include "rasterlab/gltf.hpp"
#include "rasterlab/image_io.hpp"
#include "rasterlab/metrics.hpp"
#include "rasterlab/procedural.hpp"
#include "support/support.hpp"
#include "rasterlab/engine/counters.hpp"

using namespace rasterlab;

namespace {

// A camera at (0, 0, 6) looking down −Z (glTF cameras look down their local −Z).
Scene base_scene() {
    Scene s;
    Camera c;
    c.name = "cam";
    c.yfov = 0.8f;
    c.znear = 0.1f;
    c.zfar = 100.0f;
    s.cameras.push_back(c);
    Node cam;
    cam.name = "camera";
    cam.camera = 0;
    cam.translation = {0.0f, 0.0f, 6.0f};
    s.nodes.push_back(cam);
    s.roots.push_back(0);
    return s;
}

int add_material(Scene& s, glm::vec4 colour, int texture = -1, bool unlit = false) {
    Material m;
    m.base_color_factor = colour;
    m.base_color_texture = texture;
    m.metallic = 0.0f;
    m.unlit = unlit;
    s.materials.push_back(m);
    return static_cast<int>(s.materials.size()) - 1;
}

int add_texture(Scene& s, Filter min = Filter::linear_mipmap_linear) {
    TextureImage img;
    img.name = "checker";
    img.pixels = make_checker_image(64, 8);
    s.images.push_back(img);
    Texture t;
    t.image = static_cast<int>(s.images.size()) - 1;
    t.sampler.min = min;
    t.sampler.mag = Filter::linear;
    s.textures.push_back(t);
    return static_cast<int>(s.textures.size()) - 1;
}

// A unit cube (24 vertices, 12 triangles, with uvs) at `at`, turned so three faces show.
void add_cube(Scene& s, glm::vec3 at, int material) {
    s.meshes.push_back(make_cube(1.0f, material));
    Node n;
    n.name = "cube" + std::to_string(s.meshes.size());
    n.mesh = static_cast<int>(s.meshes.size()) - 1;
    n.translation = at;
    n.rotation = glm::angleAxis(0.6f, glm::normalize(glm::vec3(1.0f, 1.0f, 0.0f)));
    s.nodes.push_back(n);
    s.roots.push_back(static_cast<int>(s.nodes.size()) - 1);
}

// Written with write_glb and read back (the program's path).
Scene round_trip(const Scene& s, const std::string& name) {
    const std::filesystem::path p = test::scratch_dir("render_plan") / (name + ".glb");
    write_glb(p, s);
    return load_gltf(p);
}

struct Run {
    apps::RenderResult r;
    long long operator[](const Counter& counter) const { return r.report.count(counter); }
};

Run render(const Scene& s, const char* aa = "none", int threads = 2, const char* filter = nullptr) {
    apps::RenderRequest rq;
    rq.options.width = 96;
    rq.options.height = 72;
    rq.options.threads = threads;
    apps::set_method(rq, lab4::find_method(aa));
    if (filter) rq.shading.filter = &lab7::find_filter(filter);
    rq.scene_name = "fixture";
    Run run{apps::render_scene(s, rq)};
    REQUIRE(run[counters::non_finite_values] == 0);
    return run;
}

bool same_pixels(const ImageF& a, const ImageF& b) {
    return a.width() == b.width() && a.height() == b.height() && a.channels() == b.channels() &&
           std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

bool left_out_has(const RenderPlan& p, const std::string& what_prefix) {
    for (const auto& [what, why] : p.left_out)
        if (what.rfind(what_prefix, 0) == 0) return true;
    return false;
}

}  // namespace

TEST_CASE("apps.plan.frustum_culling_before_setup", "[apps]") {
    Scene s = base_scene();
    const int m = add_material(s, {0.8f, 0.3f, 0.2f, 1.0f});
    add_cube(s, {0.0f, 0.0f, 0.0f}, m);
    Scene behind = s, beside = s;
    add_cube(behind, {0.0f, 0.0f, 20.0f}, m);   // behind the camera (z = 6): outside the near plane
    add_cube(beside, {1.6f, 0.0f, 0.0f}, m);    // in view
    const Run one = render(round_trip(s, "cull_one"));
    const Run out = render(round_trip(behind, "cull_behind"));
    const Run in = render(round_trip(beside, "cull_beside"));
    // Without the need: the cube behind the camera never reaches the front end
    // nor Vertex Processing, and the picture is that of the scene without it.
    CHECK(out[counters::triangles_submitted] == 24);
    CHECK(out[counters::draws_culled] == 1);
    CHECK(out[counters::triangles_in] == 12);
    CHECK(out[counters::triangles_reaching_setup] == 12);
    CHECK(out[counters::vertices_lit] == 24);
    CHECK(left_out_has(out.r.plan, "1 draw"));
    CHECK(same_pixels(out.r.image, one.r.image));
    // With it: both cubes are drawn.
    CHECK(in[counters::draws_culled] == 0);
    CHECK(in[counters::triangles_in] == 24);
    CHECK(in[counters::vertices_lit] == 48);
    CHECK(in[counters::fragments] > one[counters::fragments]);
    CHECK_FALSE(same_pixels(in.r.image, one.r.image));
}

TEST_CASE("apps.plan.frustum_box_test_is_conservative", "[apps]") {
    // Analytic cases for the box test with the identity MVP (the view volume is [−1, 1]³).
    const glm::dmat4 I(1.0);
    CHECK(apps::box_may_be_visible({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}, I));
    CHECK(apps::box_may_be_visible({0.9, 0.9, 0.9}, {3.0, 3.0, 3.0}, I));     // overlaps a corner
    CHECK(apps::box_may_be_visible({1.0, -0.5, 0.0}, {2.0, 0.5, 0.5}, I));    // touches x = 1: kept
    CHECK_FALSE(apps::box_may_be_visible({1.01, -0.5, 0.0}, {2.0, 0.5, 0.5}, I));
    CHECK_FALSE(apps::box_may_be_visible({-0.5, -3.0, 0.0}, {0.5, -1.5, 0.5}, I));
    CHECK_FALSE(apps::box_may_be_visible({-0.5, -0.5, 1.5}, {0.5, 0.5, 2.0}, I));
    // Through a perspective MVP: a box behind the eye is culled, one in front kept.
    const glm::dmat4 P = glm::perspective(0.8, 1.0, 0.1, 100.0);
    CHECK(apps::box_may_be_visible({-0.5, -0.5, -5.5}, {0.5, 0.5, -4.5}, P));
    CHECK_FALSE(apps::box_may_be_visible({-0.5, -0.5, 4.5}, {0.5, 0.5, 5.5}, P));
    CHECK_FALSE(apps::box_may_be_visible({-0.5, -0.5, -300.0}, {0.5, 0.5, -200.0}, P));  // beyond far
}

TEST_CASE("apps.plan.no_sample_buffer_at_one_sample", "[apps]") {
    Scene s = base_scene();
    add_cube(s, {0.0f, 0.0f, 0.0f}, add_material(s, {0.8f, 0.3f, 0.2f, 1.0f}));
    const Scene f = round_trip(s, "samples");
    const Run none = render(f, "none"), fx = render(f, "fxaa"), msaa = render(f, "msaa4");
    CHECK(none[counters::sample_buffer_bytes] == 0);
    CHECK(fx[counters::sample_buffer_bytes] == 0);
    CHECK(left_out_has(none.r.plan, "sample buffer"));
    // With 4 samples: one tile's samples per worker, 64 x 64 x 4 RGBA32F.
    CHECK(msaa[counters::sample_buffer_bytes] == 64LL * 64 * 4 * 16);
    CHECK_FALSE(left_out_has(msaa.r.plan, "sample buffer"));
}

TEST_CASE("apps.plan.uv_only_where_a_texture_is_sampled", "[apps]") {
    Scene s = base_scene();
    const int tex = add_texture(s);
    add_cube(s, {-1.3f, 0.0f, 0.0f}, add_material(s, glm::vec4(1.0f), tex));
    Scene both = s, plain = base_scene();
    add_cube(both, {1.3f, 0.0f, 0.0f}, add_material(both, {0.2f, 0.6f, 0.3f, 1.0f}));
    add_texture(plain);  // in the file, sampled by no material
    add_cube(plain, {1.3f, 0.0f, 0.0f}, add_material(plain, {0.2f, 0.6f, 0.3f, 1.0f}));
    const Run textured = render(round_trip(s, "uv_textured"));
    const Run mixed = render(round_trip(both, "uv_mixed"));
    const Run untextured = render(round_trip(plain, "uv_none"));
    // With the need: every shaded fragment of the textured cube interpolates uv.
    CHECK(textured[counters::uv_interpolations] == textured[counters::shader_invocations]);
    CHECK(textured[counters::uv_interpolations] > 0);
    // The untextured cube beside it (not overlapping on screen) adds fragments but no uv.
    CHECK(mixed[counters::shader_invocations] > textured[counters::shader_invocations]);
    CHECK(mixed[counters::uv_interpolations] == textured[counters::uv_interpolations]);
    // Without it: no uv, and the unsampled texture is not even decoded.
    CHECK(untextured[counters::uv_interpolations] == 0);
    CHECK(untextured[counters::textures_decoded] == 0);
    CHECK(untextured[counters::mipmaps_built] == 0);
    CHECK(untextured[counters::shader_invocations] > 0);
    CHECK(left_out_has(untextured.r.plan, "texture 0"));
}

TEST_CASE("apps.plan.lighting_only_for_lit_materials", "[apps]") {
    // Untextured (Lab 6's BlinnPhongShader): Vertex Processing and normals only for lit draws.
    Scene lit = base_scene(), unlit = base_scene(), mixed = base_scene();
    add_cube(lit, {0.0f, 0.0f, 0.0f}, add_material(lit, {0.8f, 0.3f, 0.2f, 1.0f}));
    add_cube(unlit, {0.0f, 0.0f, 0.0f}, add_material(unlit, {0.8f, 0.3f, 0.2f, 1.0f}, -1, true));
    add_cube(mixed, {-1.3f, 0.0f, 0.0f}, add_material(mixed, {0.8f, 0.3f, 0.2f, 1.0f}));
    add_cube(mixed, {1.3f, 0.0f, 0.0f}, add_material(mixed, {0.2f, 0.6f, 0.3f, 1.0f}, -1, true));
    const Run a = render(round_trip(lit, "lit"));
    const Run b = render(round_trip(unlit, "unlit"));
    const Run c = render(round_trip(mixed, "lit_unlit"));
    CHECK(a[counters::vertices_lit] == 24);
    CHECK(a[counters::normals_computed] == 24);
    CHECK(b[counters::vertices_lit] == 0);
    CHECK(b[counters::normals_computed] == 0);
    CHECK(c[counters::vertices_lit] == 24);
    CHECK(c[counters::normals_computed] == 24);
    CHECK(left_out_has(b.r.plan, "lights"));

    // Textured (SceneShader): Blinn-Phong is evaluated only for the lit cube's fragments.
    Scene t = base_scene(), t_lit = base_scene();
    const int tex = add_texture(t);
    add_texture(t_lit);
    add_cube(t, {-1.3f, 0.0f, 0.0f}, add_material(t, glm::vec4(1.0f), tex));
    add_cube(t, {1.3f, 0.0f, 0.0f}, add_material(t, glm::vec4(1.0f), tex, true));
    add_cube(t_lit, {-1.3f, 0.0f, 0.0f}, add_material(t_lit, glm::vec4(1.0f), 0));
    const Run both = render(round_trip(t, "tex_lit_unlit"));
    const Run only = render(round_trip(t_lit, "tex_lit"));
    CHECK(both[counters::fragments_lit] == only[counters::fragments_lit]);
    CHECK(only[counters::fragments_lit] == only[counters::shader_invocations]);
    CHECK(only[counters::fragments_unlit] == 0);
    CHECK(both[counters::fragments_unlit] > 0);
    CHECK(both[counters::fragments_lit] + both[counters::fragments_unlit] ==
          both[counters::shader_invocations]);
}

TEST_CASE("apps.plan.texture_structures_only_for_their_filter", "[apps]") {
    Scene s = base_scene();
    add_cube(s, {0.0f, 0.0f, 0.0f}, add_material(s, glm::vec4(1.0f), add_texture(s)));
    const Scene f = round_trip(s, "filters");
    struct Expect {
        const char* filter;
        long long mip, rip, sat;
    };
    // From the filters' definitions (the notes): level-0 filters read no pyramid; mip-nearest,
    // trilinear and EWA read the mip chain; ripmap its ripmap; sat its table.
    const Expect table[] = {{"nearest", 0, 0, 0}, {"bilinear", 0, 0, 0}, {"bicubic", 0, 0, 0},
                            {"mip-nearest", 1, 0, 0}, {"trilinear", 1, 0, 0}, {"ewa", 1, 0, 0},
                            {"ripmap", 0, 1, 0}, {"sat", 0, 0, 1}};
    for (const Expect& e : table) {
        INFO(e.filter);
        const Run r = render(f, "none", 2, e.filter);
        CHECK(r[counters::textures_decoded] == 1);
        CHECK(r[counters::mipmaps_built] == e.mip);
        CHECK(r[counters::ripmaps_built] == e.rip);
        CHECK(r[counters::summed_area_tables_built] == e.sat);
        CHECK(r[counters::uv_interpolations] > 0);
    }
    // Without --filter: the sampler's min filter decides (LINEAR: bilinear, no mip chain).
    Scene lin = base_scene();
    add_cube(lin, {0.0f, 0.0f, 0.0f}, add_material(lin, glm::vec4(1.0f), add_texture(lin, Filter::linear)));
    const Run a = render(round_trip(lin, "sampler_linear"));
    const Run b = render(f);  // LINEAR_MIPMAP_LINEAR: trilinear
    CHECK(a[counters::mipmaps_built] == 0);
    CHECK(b[counters::mipmaps_built] == 1);
}

TEST_CASE("apps.render.threads_bit_identical", "[apps]") {
    Scene s = base_scene();
    const int tex = add_texture(s);
    add_cube(s, {-1.0f, 0.0f, 0.0f}, add_material(s, glm::vec4(1.0f), tex));
    add_cube(s, {0.8f, 0.3f, -1.0f}, add_material(s, {0.2f, 0.6f, 0.3f, 1.0f}));
    const Scene f = round_trip(s, "threads");
    for (const char* aa : {"none", "msaa4"}) {
        INFO(aa);
        const Run one = render(f, aa, 1), two = render(f, aa, 2);
        CHECK(one[counters::fragments] > 0);
        CHECK(same_pixels(one.r.image, two.r.image));
    }
}

// ---------------------------------------------------------------- shadows (Lab 8)
namespace {

// A lit plane (y = −0.5, 6 x 6) with a lit cube above it, and optionally one light at
// (0, 4, 0) shining `down` (its node turned so its −Z points along −Y) or up.
Scene shadow_scene(bool with_light, Light::Type type = Light::Type::spot, bool down = true, bool unlit = false) {
    Scene s = base_scene();
    s.nodes[0].translation = {0.0f, 2.0f, 6.0f};
    s.nodes[0].rotation = glm::angleAxis(-0.35f, glm::vec3(1.0f, 0.0f, 0.0f));
    const int m = add_material(s, {0.8f, 0.8f, 0.8f, 1.0f}, -1, unlit);
    s.meshes.push_back(make_plane(3.0f, 4, 1.0f, m));
    Node plane;
    plane.name = "plane";
    plane.mesh = static_cast<int>(s.meshes.size()) - 1;
    plane.translation = {0.0f, -0.5f, 0.0f};
    s.nodes.push_back(plane);
    s.roots.push_back(static_cast<int>(s.nodes.size()) - 1);
    add_cube(s, {0.0f, 0.6f, 0.0f}, m);
    if (with_light) {
        Light l;
        l.name = "lamp";
        l.type = type;
        l.intensity = type == Light::Type::directional ? 2.0f : 40.0f;
        l.outer_cone = 0.9f;
        s.lights.push_back(l);
        Node n;
        n.name = "lamp";
        n.light = 0;
        n.translation = {0.3f, 4.0f, 0.2f};
        n.rotation = glm::angleAxis(down ? -1.5707963f : 1.5707963f, glm::vec3(1.0f, 0.0f, 0.0f));
        s.nodes.push_back(n);
        s.roots.push_back(static_cast<int>(s.nodes.size()) - 1);
    }
    return s;
}

Run render_shadows(const Scene& s, const char* mode, int threads = 2, apps::Lighting lighting = apps::Lighting::phong,
                   const char* aa = "none") {
    apps::RenderRequest rq;
    rq.options.width = 96;
    rq.options.height = 72;
    rq.options.threads = threads;
    apps::set_method(rq, lab4::find_method(aa));
    rq.shading.lighting = lighting;
    apps::parse_shadows(mode, rq.shadows);
    rq.shadows.resolution = 256;
    rq.scene_name = "fixture";
    Run run{apps::render_scene(s, rq)};
    REQUIRE(run[counters::non_finite_values] == 0);
    return run;
}

}  // namespace

TEST_CASE("apps.plan.shadow_pass_only_when_a_light_needs_it", "[apps]") {
    const Scene lit = round_trip(shadow_scene(true), "shadow_spot");
    // With the need: one depth-only pass for the spot light, no colour buffer:
    // the frame allocates colour storage for the 96x72 picture only, the same
    // as without the pass (a pass drawn with a colour renderer would add 256²).
    const long long fb_before_on = Framebuffer::pixels_allocated();
    const Run on = render_shadows(lit, "hard");
    const long long fb_on = Framebuffer::pixels_allocated() - fb_before_on;
    CHECK(on[counters::shadow_passes] == 1);
    CHECK(on[counters::shadow_depth_buffer_allocations] == 1);
    CHECK(on[counters::shadow_colour_pixels_allocated] == 0);
    CHECK(on[counters::shadow_fragments_stored] > 0);
    // Without it, each case: no pass at all.
    const long long fb_before_none = Framebuffer::pixels_allocated();
    const Run none = render_shadows(lit, "none");
    const long long fb_none = Framebuffer::pixels_allocated() - fb_before_none;
    CHECK(none[counters::shadow_passes] == 0);
    CHECK(fb_none >= 96 * 72);  // the counter sees the picture's buffer
    CHECK(fb_on == fb_none);
    CHECK(left_out_has(none.r.plan, "shadow pass"));
    const Run away = render_shadows(round_trip(shadow_scene(true, Light::Type::spot, false), "shadow_up"), "hard");
    CHECK(away[counters::shadow_passes] == 0);  // its frustum holds no visible receiver
    CHECK(away[counters::lights_skipped_by_shadow_rule] == 1);
    CHECK(left_out_has(away.r.plan, "shadow pass for light 0"));
    const Run head = render_shadows(round_trip(shadow_scene(false), "shadow_headlight"), "hard");
    CHECK(head[counters::shadow_passes] == 0);  // the headlight casts none
    const Run unlit = render_shadows(round_trip(shadow_scene(true, Light::Type::spot, true, true), "shadow_unlit"), "hard");
    CHECK(unlit[counters::shadow_passes] == 0);  // nothing is lit, nothing receives
    const Run gouraud = render_shadows(lit, "hard", 2, apps::Lighting::gouraud);
    CHECK(gouraud[counters::shadow_passes] == 0);
    Scene plane_only = shadow_scene(true);
    plane_only.roots.erase(plane_only.roots.begin() + 2);  // no cube: a flat scene cannot shadow itself
    const Run flat = render_shadows(round_trip(plane_only, "shadow_flat"), "hard");
    CHECK(flat[counters::shadow_passes] == 0);
    CHECK(flat[counters::fragments] > 0);
    // A point light above the plane: the faces that see no visible receiver get no pass.
    const Run point = render_shadows(round_trip(shadow_scene(true, Light::Type::point), "shadow_point"), "hard");
    CHECK(point[counters::shadow_passes] + point[counters::shadow_faces_skipped] == 6);
    CHECK(point[counters::shadow_faces_skipped] >= 1);  // +Y looks away from everything
    CHECK(point[counters::shadow_passes] >= 1);
}

TEST_CASE("apps.render.shadows_only_darken", "[apps]") {
    // Visibility multiplies only the direct terms, and visibility 1 gives Lab 6's
    // blinn_phong bit for bit: every pixel with shadows is <= the pixel without, and
    // the cube's shadow on the plane makes some strictly darker.
    const Scene s = round_trip(shadow_scene(true, Light::Type::directional), "shadow_sun");
    for (const char* mode : {"hard", "pcf3"}) {
        INFO(mode);
        const Run on = render_shadows(s, mode), off = render_shadows(s, "none");
        REQUIRE(on[counters::shadow_passes] == 1);
        long long darker = 0, brighter = 0;
        for (std::size_t i = 0; i < on.r.image.size(); ++i) {
            darker += on.r.image.data()[i] < off.r.image.data()[i];
            brighter += on.r.image.data()[i] > off.r.image.data()[i];
        }
        CHECK(brighter == 0);
        CHECK(darker > 30);
    }
}

TEST_CASE("apps.render.shadows_threads_bit_identical", "[apps]") {
    const Scene s = round_trip(shadow_scene(true), "shadow_threads");
    for (const char* mode : {"hard", "pcf5"}) {
        INFO(mode);
        const Run one = render_shadows(s, mode, 1), two = render_shadows(s, mode, 2);
        CHECK(one[counters::shadow_passes] == 1);
        CHECK(same_pixels(one.r.image, two.r.image));
    }
    const Run one = render_shadows(s, "pcf3", 1, apps::Lighting::phong, "msaa4");
    const Run two = render_shadows(s, "pcf3", 2, apps::Lighting::phong, "msaa4");
    CHECK(same_pixels(one.r.image, two.r.image));
}

// ---------------------------------------------------------------- Lab 7 part 2: normal maps, --env
namespace {

// A constant normal map: every texel (r, g, b), the tangent-space normal (2·r/255 − 1, …).
int add_normal_map(Scene& s, const char* name, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    TextureImage img;
    img.name = name;
    img.pixels = Image8(8, 8, 4);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            img.pixels.at(x, y, 0) = r;
            img.pixels.at(x, y, 1) = g;
            img.pixels.at(x, y, 2) = b;
            img.pixels.at(x, y, 3) = 255;
        }
    s.images.push_back(img);
    Texture t;
    t.image = static_cast<int>(s.images.size()) - 1;
    s.textures.push_back(t);
    return static_cast<int>(s.textures.size()) - 1;
}

// A flat normal map: every texel (128, 128, 255), i.e. the tangent-space normal
// (2·128/255 − 1, same, 1) = (0.0039, 0.0039, 1): the vertex normal tilted by 0.0055 rad.
int add_flat_normal_map(Scene& s) { return add_normal_map(s, "flat_normal", 128, 128, 255); }

Run render_with(const Scene& s, apps::Lighting lighting, const std::string& env = "") {
    apps::RenderRequest rq;
    rq.options.width = 96;
    rq.options.height = 72;
    rq.options.threads = 2;
    rq.shading.lighting = lighting;
    rq.env = env;
    rq.scene_name = "fixture";
    Run run{apps::render_scene(s, rq)};
    REQUIRE(run[counters::non_finite_values] == 0);
    return run;
}

}  // namespace

TEST_CASE("apps.plan.tangents_only_for_normal_mapped_materials", "[apps]") {
    Scene mapped = base_scene(), plain = base_scene();
    const int nt = add_flat_normal_map(mapped);
    const int m = add_material(mapped, {0.8f, 0.3f, 0.2f, 1.0f});
    mapped.materials[static_cast<std::size_t>(m)].normal_texture = nt;
    add_cube(mapped, {-1.3f, 0.0f, 0.0f}, m);
    add_cube(mapped, {1.3f, 0.0f, 0.0f}, add_material(mapped, {0.2f, 0.6f, 0.3f, 1.0f}));
    add_flat_normal_map(plain);  // in the file, used by no material
    add_cube(plain, {-1.3f, 0.0f, 0.0f}, add_material(plain, {0.8f, 0.3f, 0.2f, 1.0f}));
    add_cube(plain, {1.3f, 0.0f, 0.0f}, add_material(plain, {0.2f, 0.6f, 0.3f, 1.0f}));
    const Scene a = round_trip(mapped, "normal_mapped"), b = round_trip(plain, "normal_plain");
    // With the need: tangents for the normal-mapped cube only (24 vertices, no TANGENT in the file).
    const Run with = render_with(a, apps::Lighting::phong);
    CHECK(with[counters::tangents_computed] == 24);
    CHECK(with[counters::tangents_from_file] == 0);
    CHECK(with[counters::normal_maps_decoded] == 1);
    CHECK(with[counters::normal_map_lookups] > 0);
    CHECK(with[counters::normal_map_lookups] < with[counters::shader_invocations]);  // not the plain cube's
    // Without it: none.
    const Run without = render_with(b, apps::Lighting::phong);
    CHECK(without[counters::tangents_computed] == 0);
    CHECK(without[counters::normal_maps_decoded] == 0);
    CHECK(without[counters::normal_map_lookups] == 0);
    // Gouraud and unlit have no per-fragment normal: no tangents either.
    CHECK(render_with(a, apps::Lighting::gouraud)[counters::tangents_computed] == 0);
    CHECK(render_with(a, apps::Lighting::unlit)[counters::tangents_computed] == 0);
    // The flat map tilts the normal by 0.0055 rad only (n·l and n·h change by at most that;
    // glTF's default roughness 1 gives a broad specular lobe): the picture stays within 0.01.
    float worst = 0.0f;
    for (std::size_t i = 0; i < with.r.image.size(); ++i)
        worst = std::max(worst, std::abs(with.r.image.data()[i] - without.r.image.data()[i]));
    CHECK(worst < 0.01f);
}

TEST_CASE("apps.plan.tangents_from_the_file", "[apps]") {
    // A normal map tilted 45° toward +tangent: (217, 128, 217) is (0.70, 0.004, 0.70),
    // so the picture depends on which way the tangent points.
    const auto scene = [](int variant) {  // 0: no TANGENT; 1: TANGENT = Lab 7's own; 2: negated
        Scene s = base_scene();
        const int nt = add_normal_map(s, "tilted_normal", 217, 128, 217);
        const int m = add_material(s, {0.8f, 0.8f, 0.8f, 1.0f});
        s.materials[static_cast<std::size_t>(m)].normal_texture = nt;
        add_cube(s, {0.0f, 0.0f, 0.0f}, m);
        Primitive& p = s.meshes.back().primitives[0];
        if (variant > 0) {
            // In the cube's own space; the renderer takes them to world space by the node's
            // rotation, as it does the computed ones' positions and normals.
            p.tangents = lab7::vertex_tangents(p.positions, p.normals, p.uvs, p.indices);
            if (variant == 2)
                for (glm::vec4& t : p.tangents) t = glm::vec4(-glm::vec3(t), t.w);
        }
        return round_trip(s, "tangents" + std::to_string(variant));
    };
    const Scene computed = scene(0), from_file = scene(1), negated = scene(2);
    REQUIRE(from_file.meshes[0].primitives[0].tangents.size() == 24);  // written and read back
    const Run c = render_with(computed, apps::Lighting::phong);
    const Run f = render_with(from_file, apps::Lighting::phong);
    const Run n = render_with(negated, apps::Lighting::phong);
    CHECK(c[counters::tangents_computed] == 24);
    CHECK(c[counters::tangents_from_file] == 0);
    CHECK(f[counters::tangents_from_file] == 24);
    CHECK(f[counters::tangents_computed] == 0);
    // The file's tangents are Lab 7's rotated by the node: the same picture but for the
    // rounding of the two paths; negated, the normal tilts the other way on every face.
    const double same = max_abs_error(f.r.image, c.r.image), flipped = max_abs_error(n.r.image, c.r.image);
    INFO("largest difference: from the file " << same << ", negated " << flipped);
    CHECK(same < 1e-5f);
    CHECK(flipped > 0.1f);
}

TEST_CASE("apps.render.env_background", "[apps]") {
    Scene s = base_scene();
    add_cube(s, {0.0f, 0.0f, 0.0f}, add_material(s, {0.8f, 0.3f, 0.2f, 1.0f}));
    const Scene f = round_trip(s, "env");
    // A constant lat-long map (linear EXR): every background pixel is its colour (clamp tone map).
    ImageF sky(16, 8, 4);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 16; ++x) {
            sky.at(x, y, 0) = 0.25f;
            sky.at(x, y, 1) = 0.5f;
            sky.at(x, y, 2) = 0.75f;
            sky.at(x, y, 3) = 1.0f;
        }
    const std::filesystem::path path = test::scratch_dir("render_plan") / "sky.exr";
    write_exr(path, sky);
    const Run env = render_with(f, apps::Lighting::phong, path.string());
    const Run none = render_with(f, apps::Lighting::phong);
    CHECK(env[counters::environment_lookups] > 0);
    CHECK(none[counters::environment_lookups] == 0);
    // The corner pixel (0, 0) is not covered by the cube.
    CHECK(env.r.image.at(0, 0, 0) == Approx(0.25f).margin(1e-6));
    CHECK(env.r.image.at(0, 0, 1) == Approx(0.5f).margin(1e-6));
    CHECK(env.r.image.at(0, 0, 2) == Approx(0.75f).margin(1e-6));
    CHECK(env.r.image.at(0, 0, 3) == 1.0f);
    CHECK(none.r.image.at(0, 0, 0) == Approx(0.05f).margin(1e-6));
    // Covered pixels are the same with and without the environment (it is only the background).
    long long same_covered = 0;
    const int cx = 48, cy = 36;  // the cube's centre on screen
    for (int c = 0; c < 4; ++c) same_covered += env.r.image.at(cx, cy, c) == none.r.image.at(cx, cy, c);
    CHECK(same_covered == 4);
    // A mirror (metallic 1, roughness 0, base colour 1) reflects the constant environment:
    // every pixel of it is the sky's colour, whatever the reflected direction.
    Scene ms = base_scene();
    const int mm = add_material(ms, glm::vec4(1.0f));
    ms.materials[static_cast<std::size_t>(mm)].metallic = 1.0f;
    ms.materials[static_cast<std::size_t>(mm)].roughness = 0.0f;
    add_cube(ms, {0.0f, 0.0f, 0.0f}, mm);
    const Scene mf = round_trip(ms, "mirror");
    const Run mirror = render_with(mf, apps::Lighting::phong, path.string());
    CHECK(mirror[counters::reflection_lookups] == mirror[counters::shader_invocations]);
    CHECK(mirror[counters::shader_invocations] > 0);
    CHECK(mirror.r.image.at(cx, cy, 0) == Approx(0.25f).margin(1e-6));
    CHECK(mirror.r.image.at(cx, cy, 2) == Approx(0.75f).margin(1e-6));
    const Run no_env = render_with(mf, apps::Lighting::phong);  // no --env: Blinn-Phong, no lookups
    CHECK(no_env[counters::reflection_lookups] == 0);
    CHECK(left_out_has(no_env.r.plan, "reflections of 1 mirror draw"));
    // A missing file: an InputError naming it.
    CHECK_THROWS_WITH(render_with(f, apps::Lighting::phong, "/nonexistent/sky.exr"), Catch::Matchers::ContainsSubstring("/nonexistent/sky.exr"));
}

namespace {

// A sphere of radius 1.5 at the origin (seen by base_scene's camera) with one
// material, no light in the file: the renderer's headlight lights it.
Scene lit_sphere(float metallic, float roughness) {
    Scene s = base_scene();
    Material m;
    m.base_color_factor = {0.8f, 0.8f, 0.8f, 1.0f};
    m.metallic = metallic;
    m.roughness = roughness;
    s.materials.push_back(m);
    s.meshes.push_back(make_uv_sphere(48, 24, 1.5f, glm::vec3(0.0f), 0));
    Node n;
    n.name = "sphere";
    n.mesh = 0;
    s.nodes.push_back(n);
    s.roots.push_back(static_cast<int>(s.nodes.size()) - 1);
    return s;
}

struct Spread {
    long long covered = 0;
    int shades = 0;      // distinct 8-bit sRGB codes (as displayed) of the red channel over the covered pixels
    float range = 0.0f;  // max - min of the red channel (linear)
};

Spread shade_spread(const ImageF& img) {
    Spread sp;
    std::vector<char> seen(256, 0);
    float lo = 1e30f, hi = -1e30f;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
            const float r = img.at(x, y, 0), g = img.at(x, y, 1), b = img.at(x, y, 2);
            if (r == 0.05f && g == 0.06f && b == 0.08f) continue;  // the background (clear colour)
            ++sp.covered;
            lo = std::min(lo, r), hi = std::max(hi, r);
            seen[linear_to_srgb8(r)] = 1;
        }
    for (char c : seen) sp.shades += c;
    sp.range = sp.covered ? hi - lo : 0.0f;
    return sp;
}

}  // namespace

// Issue 20, item 8: glTF's default material (metallic 1, roughness 1) through
// Lab 6's mapping has k_d = 0 and p = 0, so every face turned to the light gets
// one value (a cut-out); the renderer's mapping (render_material) shows the
// form at every corner of metallic x roughness, and leaves dielectrics alone.
TEST_CASE("apps.render.material_shows_form", "[apps]") {
    // Lab 6's mapping at the default material: the same colour for two different normals.
    Material def;  // base 1, metallic 1, roughness 1
    const lab6::BlinnPhongMaterial notes = lab6::material_from_gltf(def);
    const std::vector<lab6::PunctualLight> head{[] {
        lab6::PunctualLight l;
        l.type = Light::Type::directional;
        l.direction = glm::vec3(0.0f, 0.0f, -1.0f);
        return l;
    }()};
    const lab6::Color a = lab6::blinn_phong({{0, 0, 1}, {0, 0, 1}}, {0, 0, 6}, notes, head, glm::vec3(0.1f));
    const lab6::Color b = lab6::blinn_phong({{0.8f, 0, 0.6f}, glm::normalize(glm::vec3(0.8f, 0, 0.6f))}, {0, 0, 6}, notes, head,
                                            glm::vec3(0.1f));
    CHECK(a == b);  // the cut-out: n.l = 1 and n.l = 0.6 give the same shade
    const lab6::BlinnPhongMaterial ours = apps::render_material(def);
    const lab6::Color c = lab6::blinn_phong({{0, 0, 1}, {0, 0, 1}}, {0, 0, 6}, ours, head, glm::vec3(0.1f));
    const lab6::Color d = lab6::blinn_phong({{0.8f, 0, 0.6f}, glm::normalize(glm::vec3(0.8f, 0, 0.6f))}, {0, 0, 6}, ours, head,
                                            glm::vec3(0.1f));
    CHECK(c.x > d.x + 0.2f);  // Lambert's n.l: 1 against 0.6 of the base colour 1

    // Dielectrics keep Lab 6's material bit for bit (the benchmark's metallic 0 among them).
    for (const float r : {0.0f, 0.3f, 1.0f}) {
        Material m;
        m.base_color_factor = {0.8f, 0.4f, 0.2f, 1.0f};
        m.metallic = 0.0f;
        m.roughness = r;
        const lab6::BlinnPhongMaterial x = lab6::material_from_gltf(m), y = apps::render_material(m);
        CHECK(std::memcmp(&x, &y, sizeof x) == 0);
    }

    // The spread of shades over a lit sphere at the four corners of metallic x roughness.
    for (const float metallic : {0.0f, 1.0f})
        for (const float roughness : {0.0f, 1.0f}) {
            CAPTURE(metallic, roughness);
            const Run run = render_with(round_trip(lit_sphere(metallic, roughness), "sphere"), apps::Lighting::phong);
            const Spread sp = shade_spread(run.r.image);
            CAPTURE(sp.covered, sp.shades, sp.range);
            CHECK(sp.covered > 1500);   // the sphere covers about a third of the 96x72 frame
            CHECK(sp.shades >= 40);     // a gradient from the centre to the rim, not one shade
            CHECK(sp.range >= 0.15f);
        }
}
