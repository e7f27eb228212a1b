// rasterlab_view_worker: rasterlab_view's renderer process (the wire:
// view/protocol.hpp; a frame: view/view_frame.hpp). Not run by hand:
//
//   rasterlab_view_worker SCENE.gltf|SCENE.glb|--scene benchmark
//
// with file descriptor 3 a socket to the server. It loads the scene once, says
// "ready", then answers requests until the socket closes:
//   init ARGS   check the view's command-line options and return the camera the
//               page starts from (the options' --eye/--target, else the file's
//               camera --camera N or its first placed one, else a framing of the
//               scene's bounds as ./lab render's default; without --eye/--target,
//               --fov and --near/--far change only that camera's fov and depth range)
//   frame ARGS  draw one frame (the page's options); a quick PNG (not deflated)
//   screenshot ARGS  the picture of ARGS as the PNG bytes ./lab render writes
// It dies with the server (PR_SET_PDEATHSIG) and ignores Ctrl-C (the server
// stops it). Student code runs here, never in the server.
#include <sys/prctl.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <cstdio>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <glm/glm.hpp>

#include "apps/view/protocol.hpp"
#include "apps/view/view_frame.hpp"
#include "rasterlab/error.hpp"
#include "rasterlab/gltf.hpp"
#include "rasterlab/procedural.hpp"

namespace {

using namespace rasterlab;
using namespace rasterlab::view;

struct Placed {
    int camera;
    glm::mat4 world;
};

// The file's placed cameras, through common's node matrices (no lab code: the
// initial camera must not depend on an unfinished Lab 2).
void walk_cameras(const Scene& s, int node, const glm::mat4& parent, std::vector<Placed>& out) {
    const Node& n = s.nodes[static_cast<std::size_t>(node)];
    const glm::mat4 world = parent * node_local_matrix_glm(n);
    if (n.camera >= 0) out.push_back({n.camera, world});
    for (int c : n.children) walk_cameras(s, c, world, out);
}

std::string vec_json(const glm::vec3& v) { return fmt::format("[{:.9g},{:.9g},{:.9g}]", v.x, v.y, v.z); }

// The default camera's own --fov and --near/--far (the command line's, without --eye and
// --target: rasterlab_render takes them only with an explicit camera, so the view takes
// them out, applies them to the camera it starts from, and the page sends them with it).
struct CameraOverrides {
    std::string fov, znear, zfar;  // "" = not given
};

// Takes --fov, --near and --far out of `args` when there is no --eye/--target; checks
// them by rasterlab_render's own rules (OptionError with its one-line reasons).
CameraOverrides take_camera_overrides(std::vector<std::string>& args) {
    CameraOverrides o;
    bool look_at = false;
    for (std::size_t i = 0; i < args.size(); i += 2) look_at = look_at || args[i] == "--eye" || args[i] == "--target";
    if (look_at) return o;
    std::vector<std::string> rest, check{"--eye", "0,0,1", "--target", "0,0,0"};
    for (std::size_t i = 0; i < args.size(); i += 2) {
        const bool ours = args[i] == "--fov" || args[i] == "--near" || args[i] == "--far";
        if (ours && i + 1 < args.size()) {
            std::string& slot = args[i] == "--fov" ? o.fov : args[i] == "--near" ? o.znear : o.zfar;
            if (!slot.empty()) throw OptionError{fmt::format("{}: given twice", args[i])};
            slot = args[i + 1];
            check.push_back(args[i]);
            check.push_back(args[i + 1]);
            continue;
        }
        rest.push_back(args[i]);
        if (i + 1 < args.size()) rest.push_back(args[i + 1]);
    }
    apps::parse_render_args(check, apps::ArgsMode::view);  // the values, by rasterlab_render's rules
    args = std::move(rest);
    return o;
}

// The camera the page starts from, as JSON; InputError("--camera", …) for a bad --camera.
std::string initial_camera(const Scene& scene, const SceneFacts& facts, const FrameArgs& fa, const CameraOverrides& over) {
    glm::vec3 eye, target, up(0.0f, 1.0f, 0.0f);
    float fov_deg = 45.0f;
    std::string source;
    if (fa.render.look_at) {
        const lab3::LookAt& c = *fa.render.look_at;
        eye = c.eye, target = c.target, up = c.up;
        fov_deg = glm::degrees(c.fovy);
        source = "the command line's --eye and --target";
    } else {
        std::vector<Placed> cams;
        for (int r : scene.roots) walk_cameras(scene, r, glm::mat4(1.0f), cams);
        const int want = fa.render.options.camera;
        const Placed* chosen = nullptr;
        if (want >= 0) {
            if (want >= static_cast<int>(scene.cameras.size()))
                throw InputError("--camera", fmt::format("camera {} does not exist (the file has {})", want, scene.cameras.size()));
            for (const Placed& p : cams)
                if (p.camera == want) {
                    chosen = &p;
                    break;
                }
            if (!chosen) throw InputError("--camera", fmt::format("camera {} is not placed by any node of the scene", want));
        } else if (!cams.empty()) {
            chosen = &cams.front();
        }
        const glm::vec3 gaze0 = chosen ? -glm::vec3(chosen->world[2]) : glm::vec3(0.0f);
        if (chosen && glm::length(gaze0) > 0.0f) {
            const Camera& cam = scene.cameras[static_cast<std::size_t>(chosen->camera)];
            eye = glm::vec3(chosen->world[3]);
            const glm::vec3 gaze = glm::normalize(gaze0);
            const glm::vec3 u(chosen->world[1]);
            if (glm::length(glm::cross(gaze, u)) > 1e-6f * glm::length(u)) up = glm::normalize(u);
            const float ahead = glm::dot(facts.centre - eye, gaze);
            target = eye + gaze * (ahead > 0.1f * facts.radius ? ahead : facts.radius);
            if (cam.type == Camera::Type::perspective && cam.yfov > 0.0f) fov_deg = glm::degrees(cam.yfov);
            source = fmt::format("camera {} '{}' of the file{}", chosen->camera, cam.name,
                                 cam.type == Camera::Type::perspective ? "" : " (orthographic: seen in perspective, 45 deg)");
        } else {  // lab3::flatten_scene's default framing
            const float fovy = glm::radians(45.0f);
            const float dist = facts.radius / std::sin(0.5f * fovy) * 1.05f;
            const glm::vec3 dir = glm::normalize(glm::vec3(0.0f, 0.35f, 1.0f));
            eye = facts.centre + dist * dir;
            target = facts.centre;
            source = "a framing of the scene's bounds (the file has no camera)";
        }
    }
    std::string fov_json = fmt::format("{:.9g}", fov_deg), range;
    if (!over.fov.empty()) {
        fov_json = fmt::format("{:.9g}", std::strtod(over.fov.c_str(), nullptr));  // checked: a number in (0, 180)
        source += ", with the command line's --fov " + over.fov;
    }
    if (!over.znear.empty()) {
        range = fmt::format(",\"near\":{:.9g},\"far\":{:.9g}", std::strtod(over.znear.c_str(), nullptr),
                            std::strtod(over.zfar.c_str(), nullptr));
        source += fmt::format(", --near {} --far {}", over.znear, over.zfar);
    } else if (fa.render.look_at && fa.render.look_at->znear > 0.0f) {
        range = fmt::format(",\"near\":{:.9g},\"far\":{:.9g}", fa.render.look_at->znear, fa.render.look_at->zfar);
    }
    return fmt::format("{{\"eye\":{},\"target\":{},\"up\":{},\"fov\":{}{},\"source\":{}}}", vec_json(eye),
                       vec_json(target), vec_json(up), fov_json, range, json_string(source));
}

bool reply(const std::string& status, const std::string& json, const std::vector<unsigned char>& png = {}) {
    return send_message(kWorkerFd, status + "\n" + json) &&
           send_message(kWorkerFd, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace

int main(int argc, char** argv) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // the server gone (even killed): so is this
    if (::getppid() == 1) return 1;
    std::signal(SIGINT, SIG_IGN);  // Ctrl-C in the terminal: the server stops the worker
    std::signal(SIGPIPE, SIG_IGN);
    const std::vector<std::string> args(argv + 1, argv + argc);
    const bool procedural = args.size() == 2 && args[0] == "--scene" && args[1] == "benchmark";
    if (!procedural && args.size() != 1) {
        std::fputs("usage: rasterlab_view_worker SCENE.gltf|--scene benchmark (started by rasterlab_view)\n", stderr);
        return 2;
    }
    const std::string name = procedural ? "--scene benchmark" : args[0];
    Scene scene;
    try {
        scene = procedural ? make_benchmark_scene() : load_gltf(args[0]);
    } catch (const std::exception& e) {
        reply("failed", error_json(e.what()));
        return 1;
    }
    const SceneFacts facts = scene_facts(scene);
    {
        std::string unsupported;
        for (const std::string& u : scene.unsupported) unsupported += (unsupported.empty() ? "" : ",") + json_string(u);
        std::string views;
        for (const DebugView& v : kDebugViews)
            views += fmt::format("{}{{\"name\":{},\"title\":{},\"helps\":{}}}", views.empty() ? "" : ",", json_string(v.name),
                                 json_string(v.title), json_string(v.helps));
        const std::string ready = fmt::format(
            "{{\"scene\":{},\"triangles\":{},\"centre\":{},\"radius\":{:.9g},\"lit_materials\":{},\"base_textures\":{},"
            "\"placed_lights\":{},\"unsupported\":[{}],\"views\":[{}],\"pid\":{}}}",
            json_string(name), facts.triangles, vec_json(facts.centre), facts.radius, facts.lit_materials ? "true" : "false",
            facts.base_textures ? "true" : "false", facts.placed_lights ? "true" : "false", unsupported, views, ::getpid());
        if (!send_message(kWorkerFd, "ready\n" + ready)) return 1;
    }
    FrameCache cache;  // textures and shadow maps between frames (the same bits)
    std::string msg, kind;
    std::vector<std::string> rargs;
    for (;;) {
        if (recv_message(kWorkerFd, msg) != ReadStatus::ok) return 0;  // the server is gone or done
        if (!unpack_request(msg, kind, rargs)) {
            if (!reply("failed", error_json("a malformed request from the server"))) return 1;
            continue;
        }
        if (kind == "quit") return 0;
        if (kind == "init") {
            try {
                std::vector<std::string> init = rargs;
                const CameraOverrides over = take_camera_overrides(init);
                const FrameArgs fa = parse_frame_args(init);
                if (!reply("ok", initial_camera(scene, facts, fa, over))) return 1;
            } catch (const OptionError& e) {
                if (!reply("option", error_json(e.message.empty() ? "--help: see rasterlab_view --help" : e.message))) return 1;
            } catch (const InputError& e) {
                if (!reply("option", error_json(e.what()))) return 1;
            }
            continue;
        }
        if (kind == "frame" || kind == "screenshot") {
            const FrameOutput f = draw_frame(scene, facts, name, rargs, &cache, kind == "screenshot");
            if (!reply(f.status, f.json, f.png)) return 1;
            continue;
        }
        if (!reply("failed", error_json(fmt::format("unknown request '{}'", kind)))) return 1;
    }
}
