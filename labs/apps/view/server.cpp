// rasterlab_view: the student's own renderer, live, in a browser (issue 20).
//
//   rasterlab_view SCENE.gltf|SCENE.glb|--scene benchmark [--host H --port P
//                  --out DIR --frame-timeout S] [rasterlab_render's options]
//   rasterlab_view SCENE --record OUT.gif|OUT.mp4|DIR [--frames N --fps N --orbit DEG] [options]
//
// A local web server (cpp-httplib, bound to 127.0.0.1 unless --host says
// otherwise) serves one plain page (view/page.html, no framework) that shows
// the scene drawn by the labs of the current build: orbit, pan and zoom with
// the mouse and the keys; a panel with rasterlab_render's options (only those
// the render plan says matter for this scene); the plan (--explain) and the
// counters (--stats) of the last frame; debug views (view/debug_views.hpp); a
// screenshot button that writes the PNG `./lab render` writes for the same
// camera and options (the page reports that command).
//
// This process links no lab. Frames are drawn by a worker process,
// rasterlab_view_worker (view/worker.cpp), over a socketpair (view/protocol.hpp):
// student code never runs here. A worker that crashes is reported on the page
// (the signal, and what it means) and a new one is started for the next frame;
// one that takes longer than --frame-timeout seconds (default 30) is killed and
// reported the same way. Options are checked by the worker with
// rasterlab_render's own parser: a bad one is answered 400 with its one-line
// reason.
//
// HTTP: GET / (the page), GET /info (the scene, the starting camera and
// options, the menus' choices: view/choices.hpp), GET /frame?OPTIONS (JSON: the plan, the counters, messages, and
// png_url), GET /frames/N.png (that frame's PNG; the last 16 are kept), POST
// /screenshot?OPTIONS (writes DIR/NAME.png, default out/view), GET
// /outputs/NAME (a file this server wrote). Anything else: 404
// with a one-line reason; a malformed request: 400 with one; on the loopback, a
// request whose Host is not a loopback name: 403 (DNS rebinding). Frames are never
// queued: a frame request that is still waiting when a newer one arrives is
// answered 409 (superseded) and dropped. Ctrl-C stops the server and its worker.
//
// --record renders --frames N (default 36) frames of an orbit of --orbit DEG
// (default 360) degrees about the starting camera's target, headlessly: a
// directory of PNGs (with cameras.txt: the `./lab render` command of each
// frame), an animated GIF (OpenImageIO), or an MP4 (through the program
// ffmpeg, when it is installed).
//
// Exit status: 0 (stopped with Ctrl-C, or recorded), 1 (a bad file, the worker
// could not start, the port is taken), 2 (a bad option).
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <httplib.h>

#include "apps/view/choices.hpp"
#include "apps/view/protocol.hpp"
#include "rasterlab/error.hpp"
#include "rasterlab/image_io.hpp"
#include "rasterlab/options.hpp"

namespace {

namespace fs = std::filesystem;
using namespace rasterlab;
using namespace rasterlab::view;

extern "C" char** environ;

const char kPage[] =
#include "view_page.inc"
    ;

// ------------------------------------------------------------------ options
struct ViewArgs {
    std::vector<std::string> scene;  // the worker's arguments: {path} or {"--scene", "benchmark"}
    std::string scene_name;          // for messages and the render command
    std::string host = "127.0.0.1";
    int port = 8420;
    fs::path out = "out/view";
    int frame_timeout = 30;
    std::string record;
    int frames = 36, fps = 12;
    double orbit = 360.0;
    std::string worker;
    std::vector<std::pair<std::string, std::string>> options;  // rasterlab_render's, checked by the worker
};

// The usage text (the menus' choices from view/choices.hpp, as the page's).
std::string usage() {
    return fmt::format(
        "usage: rasterlab_view SCENE.gltf|SCENE.glb|--scene benchmark [--host H --port P --out DIR\n"
        "                      --frame-timeout S] [rasterlab_render's options: --width W --height H\n"
        "                      --threads N --aa METHOD --shading MODE --filter NAME\n"
        "                      --shadows {} --shadow-res N\n"
        "                      --cull back|none --tone-map clamp|reinhard\n"
        "                      --background R,G,B --env FILE|DIR --camera N --eye X,Y,Z --target X,Y,Z\n"
        "                      --up X,Y,Z --fov DEG --near N --far F] [--debug VIEW --light N --pixel X,Y]\n"
        "       rasterlab_view SCENE --record OUT.gif|OUT.mp4|DIR [--frames N --fps N --orbit DEG] [options]\n"
        "  serves the scene, drawn by the labs of this build, at http://127.0.0.1:8420/ (--port 0: any\n"
        "  free port); default size 960x540. Ctrl-C stops it. The page starts from these options.\n"
        "  The camera: --eye and --target (with --up, --fov, --near, --far) as rasterlab_render's; without\n"
        "  them, the file's camera (--camera N, else its first) or a framing of the scene's bounds, and\n"
        "  --fov DEG and --near N --far F then change only that camera's field of view and depth range.\n"
        "  --debug VIEW: the debug view to start with; --light N: the shadow-map view's light;\n"
        "  --pixel X,Y: the coverage view's pixel (from the bottom-left).\n",
        shadow_modes_bar());
}

// The page's parameters: rasterlab_render's options of a frame, the view's own,
// and seq (the page's frame number, echoed back).
const std::vector<std::string> kParams = {"width",  "height", "threads", "aa",     "shading", "filter",
                                          "shadows", "shadow-res", "cull", "tone-map", "background", "env",
                                          "camera", "eye",    "target",  "up",     "fov",     "near",
                                          "far",    "debug",  "pixel",   "light"};

ViewArgs parse_args(int argc, char** argv) {
    ViewArgs a;
    bool width = false, height = false;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw OptionError{fmt::format("{}: needs a value", arg)};
            return argv[++i];
        };
        if (arg == "-h" || arg == "--help") throw OptionError{""};
        else if (arg == "--scene") {
            const std::string v = value();
            if (v != "benchmark") throw OptionError{fmt::format("--scene: '{}' is not a procedural scene (known: benchmark)", v)};
            if (!a.scene.empty()) throw OptionError{"--scene: a scene was given already"};
            a.scene = {"--scene", "benchmark"};
            a.scene_name = "--scene benchmark";
        } else if (arg == "--host") {
            a.host = value();
            if (a.host.empty() || a.host.size() > 255 || a.host.find_first_of(" /\\") != std::string::npos)
                throw OptionError{fmt::format("--host: '{}' is not a host name or address", a.host)};
        } else if (arg == "--port") a.port = parse_int_option(arg, value(), 0, 65535);
        else if (arg == "--out") a.out = value();
        else if (arg == "--frame-timeout") a.frame_timeout = parse_int_option(arg, value(), 1, 3600);
        else if (arg == "--record") a.record = value();
        else if (arg == "--frames") a.frames = parse_int_option(arg, value(), 2, 3600);
        else if (arg == "--fps") a.fps = parse_int_option(arg, value(), 1, 100);
        else if (arg == "--orbit") {
            const std::string v = value();
            char* end = nullptr;
            a.orbit = std::strtod(v.c_str(), &end);
            if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(a.orbit) || std::abs(a.orbit) > 3600.0)
                throw OptionError{fmt::format("--orbit: '{}' is not an angle in degrees (-3600 to 3600)", v)};
        } else if (arg == "--worker") a.worker = value();
        else if (arg.rfind("--", 0) == 0) {  // rasterlab_render's: every option of a frame takes one value
            const std::string key = arg.substr(2);
            if (std::find(kParams.begin(), kParams.end(), key) == kParams.end())
                throw OptionError{fmt::format("{}: not an option of rasterlab_view", arg)};
            width = width || key == "width";
            height = height || key == "height";
            a.options.emplace_back(key, value());
        } else if (!arg.empty() && arg[0] == '-') {
            throw OptionError{fmt::format("{}: unknown option", arg)};
        } else {
            if (!a.scene.empty()) throw OptionError{fmt::format("{}: only one scene may be given (already: {})", arg, a.scene_name)};
            a.scene = {arg};
            a.scene_name = arg;
        }
    }
    if (a.scene.empty()) throw OptionError{"SCENE: no scene given (a .gltf/.glb file or --scene benchmark)"};
    if (!width) a.options.emplace_back("width", "960");
    if (!height) a.options.emplace_back("height", "540");
    if (a.worker.empty()) {
        std::error_code ec;
        const fs::path self = fs::read_symlink("/proc/self/exe", ec);
        a.worker = (ec ? fs::path(argv[0]).parent_path() : self.parent_path()) / "rasterlab_view_worker";
    }
    return a;
}

std::string shell_quote(const std::string& s) {
    if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=.,/:@%") ==
                          std::string::npos)
        return s;
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// ------------------------------------------------------------------ the worker
const char* signal_name(int sig) {
    switch (sig) {
        case SIGSEGV: return "SIGSEGV";
        case SIGBUS: return "SIGBUS";
        case SIGFPE: return "SIGFPE";
        case SIGILL: return "SIGILL";
        case SIGABRT: return "SIGABRT";
        case SIGKILL: return "SIGKILL";
        case SIGTERM: return "SIGTERM";
        case SIGTRAP: return "SIGTRAP";
        default: return "a signal";
    }
}
const char* signal_meaning(int sig) {
    switch (sig) {
        case SIGSEGV: return "a lab function read or wrote memory it does not own (an index out of range? a dangling pointer?)";
        case SIGBUS: return "a lab function touched memory that does not exist";
        case SIGFPE: return "an integer division by zero (or overflow) in a lab function";
        case SIGILL: return "an illegal instruction (often: a function that returns no value)";
        case SIGABRT: return "aborted: a failed assert, std::terminate (an uncaught exception in a thread), or the heap "
                             "checker found a corrupt heap";
        case SIGKILL: return "killed from outside (out of memory?)";
        default: return "";
    }
}

class Worker {
public:
    struct Result {
        std::string status;  // ok, option, input, failed (the worker's) or crashed, timeout, unavailable
        std::string json;    // the worker's JSON, or {"error": ...}
        std::string png;
    };

    Worker(std::string exe, std::vector<std::string> scene) : exe_(std::move(exe)), scene_(std::move(scene)) {}
    ~Worker() { stop(); }

    // Starts the worker and waits for it to say ready (the scene loaded). "" or why not.
    std::string start() {
        int sv[2];
        if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
            return fmt::format("socketpair: {}", std::strerror(errno));
        posix_spawn_file_actions_t fa;
        posix_spawn_file_actions_init(&fa);
        posix_spawn_file_actions_adddup2(&fa, sv[1], kWorkerFd);  // dup2 clears close-on-exec
        if (sv[1] == kWorkerFd) {  // dup2(3, 3) would not: move it away first
            const int moved = ::fcntl(sv[1], F_DUPFD_CLOEXEC, 10);
            ::close(sv[1]);
            sv[1] = moved;
            posix_spawn_file_actions_destroy(&fa);
            posix_spawn_file_actions_init(&fa);
            posix_spawn_file_actions_adddup2(&fa, sv[1], kWorkerFd);
        }
        posix_spawn_file_actions_addclosefrom_np(&fa, kWorkerFd + 1);  // no listening or client socket leaks in
        posix_spawnattr_t at;
        posix_spawnattr_init(&at);
        sigset_t none, all;
        sigemptyset(&none);
        sigfillset(&all);
        posix_spawnattr_setsigmask(&at, &none);
        posix_spawnattr_setsigdefault(&at, &all);
        posix_spawnattr_setpgroup(&at, 0);  // its own group: Ctrl-C is the server's; a timeout kills the group
        posix_spawnattr_setflags(&at, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETPGROUP);
        std::vector<std::string> argv_s{exe_};
        argv_s.insert(argv_s.end(), scene_.begin(), scene_.end());
        std::vector<char*> argv;
        for (std::string& s : argv_s) argv.push_back(s.data());
        argv.push_back(nullptr);
        pid_t pid = -1;
        const int rc = ::posix_spawn(&pid, exe_.c_str(), &fa, &at, argv.data(), environ);
        posix_spawn_file_actions_destroy(&fa);
        posix_spawnattr_destroy(&at);
        ::close(sv[1]);
        if (rc != 0) {
            ::close(sv[0]);
            return fmt::format("{}: cannot start the renderer: {}", exe_, std::strerror(rc));
        }
        pid_ = pid;
        fd_ = sv[0];
        std::string msg, status, json;
        const ReadStatus st = recv_message(fd_, msg, Clock::now() + std::chrono::seconds(600));
        if (st != ReadStatus::ok) {
            const std::string why = st == ReadStatus::timeout ? "did not load the scene in 600 s" : reap(false);
            kill_now();
            return fmt::format("the renderer {}", why);
        }
        split_reply(msg, status, json);
        if (status != "ready") {
            kill_now();
            return error_of(json);
        }
        {
            std::lock_guard lk(ready_mutex_);
            ready_ = json;
        }
        ++starts_;
        return "";
    }

    // One request, answered within `timeout` or the worker is killed. Starts a
    // new worker first when the last one is gone.
    Result call(const std::string& kind, const std::vector<std::string>& args, std::chrono::seconds timeout) {
        if (stopping_) return {"unavailable", err("the server is stopping"), ""};
        if (fd_ < 0) {
            if (const std::string e = start(); !e.empty()) return {"unavailable", err(e), ""};
        }
        Result r;
        const auto deadline = Clock::now() + timeout;
        std::string head;
        ReadStatus st = ReadStatus::error;
        if (send_message(fd_, pack_request(kind, args))) {
            st = recv_message(fd_, head, deadline);
            if (st == ReadStatus::ok) st = recv_message(fd_, r.png, deadline);
        }
        if (st == ReadStatus::ok) {
            split_reply(head, r.status, r.json);
            return r;
        }
        if (st == ReadStatus::timeout) {
            kill_now();
            r.status = "timeout";
            r.json = err(fmt::format("the frame took longer than {} s, so the renderer was stopped: a lab function that "
                                     "never returns (an endless loop?) or a very slow option (--frame-timeout S raises the "
                                     "limit). The next frame starts a new renderer.",
                                     timeout.count()));
            return r;
        }
        const std::string why = reap(true);
        r.status = "crashed";
        r.json = err(fmt::format("the renderer {} while drawing this frame. The server is fine: the next frame starts a "
                                 "new renderer.",
                                 why));
        return r;
    }

    // Kills the worker (its whole process group) now. From another thread than
    // the caller's (the Ctrl-C thread), close_fd = false: a call in flight then
    // sees the socket close and returns.
    void kill_now(bool close_fd = true) {
        const pid_t p = pid_.exchange(-1);
        if (p > 0) {
            ::kill(-p, SIGKILL);
            ::kill(p, SIGKILL);
            int st = 0;
            while (::waitpid(p, &st, 0) < 0 && errno == EINTR) {
            }
        }
        if (!close_fd) return;
        const int fd = fd_.exchange(-1);
        if (fd >= 0) ::close(fd);
    }
    void stop() {
        stopping_ = true;
        const int fd = fd_.load();
        if (fd >= 0) send_message(fd, pack_request("quit", {}));
        kill_now();
    }
    void set_stopping() { stopping_ = true; }
    std::string ready() const {
        std::lock_guard lk(ready_mutex_);
        return ready_;
    }
    int starts() const { return starts_; }

private:
    static std::string err(const std::string& m) { return "{\"error\":" + json_string(m) + "}"; }
    static std::string error_of(const std::string& json) {
        const std::size_t k = json.find("\"error\":\"");
        if (k == std::string::npos) return json;
        std::string s;
        for (std::size_t i = k + 9; i < json.size() && json[i] != '"'; ++i) {
            if (json[i] == '\\' && i + 1 < json.size()) ++i;
            s += json[i];
        }
        return s;
    }
    // The worker's end (it died, or closed the socket): how, in words.
    std::string reap(bool wait_for_it) {
        const pid_t p = pid_.exchange(-1);
        const int fd = fd_.exchange(-1);
        if (fd >= 0) ::close(fd);
        if (p <= 0) return "stopped";
        int st = 0;
        pid_t r = ::waitpid(p, &st, wait_for_it ? 0 : WNOHANG);
        if (r == 0) {  // alive but not talking (it closed its socket): stop it
            ::kill(-p, SIGKILL);
            ::kill(p, SIGKILL);
            ::waitpid(p, &st, 0);
            return "closed its connection to the server (a lab function closed file descriptor 3?)";
        }
        if (r < 0) return "stopped";
        if (WIFSIGNALED(st)) {
            const int sig = WTERMSIG(st);
            const char* meaning = signal_meaning(sig);
            return fmt::format("crashed ({}: {}){}{}", signal_name(sig), strsignal(sig), *meaning ? ": " : "", meaning);
        }
        if (WIFEXITED(st))
            return fmt::format("exited with status {} (a lab function called exit()?)", WEXITSTATUS(st));
        return "stopped";
    }

    std::string exe_;
    std::vector<std::string> scene_;
    std::atomic<pid_t> pid_{-1};
    std::atomic<int> fd_{-1};
    std::atomic<bool> stopping_{false};
    mutable std::mutex ready_mutex_;
    std::string ready_;
    std::atomic<int> starts_{0};
};

// One worker, one frame at a time; a frame request still waiting when a newer
// one arrives is dropped (latest frame wins). Screenshots wait their turn.
class Slot {
public:
    // False: superseded (frames only) or stopping.
    bool acquire(bool frame) {
        std::unique_lock lk(m_);
        const std::uint64_t ticket = frame ? ++newest_ : 0;
        if (frame) cv_.notify_all();
        cv_.wait(lk, [&] { return !busy_ || (frame && ticket != newest_) || stopping_; });
        if ((frame && ticket != newest_) || stopping_) return false;
        busy_ = true;
        return true;
    }
    void release() {
        std::lock_guard lk(m_);
        busy_ = false;
        cv_.notify_all();
    }
    void stop() {
        std::lock_guard lk(m_);
        stopping_ = true;
        cv_.notify_all();
    }
    bool stopping() {
        std::lock_guard lk(m_);
        return stopping_;
    }

private:
    std::mutex m_;
    std::condition_variable cv_;
    bool busy_ = false, stopping_ = false;
    std::uint64_t newest_ = 0;
};

// The `./lab render` command that draws what `args` (a frame's options) draws.
std::string render_command(const ViewArgs& va, const std::vector<std::string>& args, const std::string& output) {
    std::string c = "./lab render";
    for (const std::string& s : va.scene) c += " " + shell_quote(s);
    for (std::size_t i = 0; i + 1 < args.size(); i += 2) {
        if (args[i] == "--debug" || args[i] == "--pixel" || args[i] == "--light") continue;
        c += " " + args[i] + " " + shell_quote(args[i + 1]);
    }
    return c + " -o " + shell_quote(output);
}

// ------------------------------------------------------------------ recording
struct Orbit {
    double tx, ty, tz, yaw, pitch, dist;
};

bool parse_vec(const std::string& json, const std::string& key, double v[3]) {
    const std::size_t k = json.find("\"" + key + "\":[");
    if (k == std::string::npos) return false;
    return std::sscanf(json.c_str() + k + key.size() + 4, "%lf,%lf,%lf", &v[0], &v[1], &v[2]) == 3;
}
bool parse_num(const std::string& json, const std::string& key, double& v) {
    const std::size_t k = json.find("\"" + key + "\":");
    return k != std::string::npos && std::sscanf(json.c_str() + k + key.size() + 3, "%lf", &v) == 1;
}

int record(const ViewArgs& va, Worker& worker, const std::string& camera_json) {
    double eye[3], target[3], centre[3], radius = 1.0, fov = 45.0;
    const std::string ready = worker.ready();
    if (!parse_vec(camera_json, "eye", eye) || !parse_vec(camera_json, "target", target) ||
        !parse_vec(ready, "centre", centre) || !parse_num(ready, "radius", radius) ||
        !parse_num(camera_json, "fov", fov)) {
        std::fprintf(stderr, "rasterlab_view: --record: the renderer sent no starting camera\n");
        return 1;
    }
    double fixed_near = 0.0, fixed_far = 0.0;  // the command line's depth range, kept for every frame
    const bool fixed_range = parse_num(camera_json, "near", fixed_near) && parse_num(camera_json, "far", fixed_far);
    const double dx = eye[0] - target[0], dy = eye[1] - target[1], dz = eye[2] - target[2];
    const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double pitch = std::clamp(std::asin(std::clamp(dy / dist, -1.0, 1.0)), -1.55, 1.55), yaw = std::atan2(dx, dz);
    const std::string ext = fs::path(va.record).extension().string();
    const bool gif = ext == ".gif", mp4 = ext == ".mp4";
    if (!gif && !mp4 && !ext.empty()) {
        std::fprintf(stderr, "rasterlab_view: --record: '%s' must end in .gif or .mp4, or name a directory (PNGs)\n",
                     va.record.c_str());
        return 2;
    }
    std::string ffmpeg;
    if (mp4) {
        for (const char* dir : {"/usr/bin", "/usr/local/bin", "/bin"})
            if (::access((fs::path(dir) / "ffmpeg").c_str(), X_OK) == 0) ffmpeg = (fs::path(dir) / "ffmpeg").string();
        if (ffmpeg.empty()) {
            std::fprintf(stderr, "rasterlab_view: --record: %s: writing MP4 needs the program ffmpeg (Debian package ffmpeg), "
                                 "which is not installed; record a .gif or a directory of PNGs instead\n",
                         va.record.c_str());
            return 1;
        }
    }
    const fs::path dir = gif || mp4 ? fs::path(va.record).parent_path() / (".record-" + std::to_string(::getpid()))
                                    : fs::path(va.record);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) {
        std::fprintf(stderr, "rasterlab_view: --record: %s: %s\n", dir.c_str(), ec.message().c_str());
        return 1;
    }
    std::vector<std::string> base;
    for (const auto& [k, v] : va.options)
        if (k != "eye" && k != "target" && k != "up" && k != "near" && k != "far" && k != "fov" && k != "camera")
            base.push_back("--" + k), base.push_back(v);
    std::set<std::string> said;
    std::vector<fs::path> files;
    std::ofstream cameras;  // DIR: the `./lab render` command of every frame (for figures)
    if (!gif && !mp4) cameras.open(dir / "cameras.txt");
    for (int i = 0; i < va.frames; ++i) {
        const double a = yaw + va.orbit * 3.14159265358979323846 / 180.0 * i / va.frames;
        const double e[3] = {target[0] + dist * std::cos(pitch) * std::sin(a), target[1] + dist * std::sin(pitch),
                             target[2] + dist * std::cos(pitch) * std::cos(a)};
        const double d = std::sqrt((e[0] - centre[0]) * (e[0] - centre[0]) + (e[1] - centre[1]) * (e[1] - centre[1]) +
                                   (e[2] - centre[2]) * (e[2] - centre[2]));
        const double r = std::max(radius, 1e-6);
        const double znear = fixed_range ? fixed_near : std::max(d - 1.5 * r, 1e-3 * std::max(d, r));
        const double zfar = fixed_range ? fixed_far : d + 1.5 * r;
        std::vector<std::string> args = base;
        for (const std::string& s :
             {std::string("--eye"), fmt::format("{:.9g},{:.9g},{:.9g}", e[0], e[1], e[2]), std::string("--target"),
              fmt::format("{:.9g},{:.9g},{:.9g}", target[0], target[1], target[2]), std::string("--up"), std::string("0,1,0"),
              std::string("--fov"), fmt::format("{:.9g}", fov), std::string("--near"), fmt::format("{:.9g}", znear),
              std::string("--far"), fmt::format("{:.9g}", zfar)})
            args.push_back(s);
        const Worker::Result res = worker.call("frame", args, std::chrono::seconds(va.frame_timeout));
        if (res.status != "ok") {
            std::fprintf(stderr, "rasterlab_view: --record: frame %d: %s\n", i, res.json.c_str());
            return 1;
        }
        for (std::size_t k = res.json.find("\"text\":\""); k != std::string::npos; k = res.json.find("\"text\":\"", k + 1)) {
            const std::string t = res.json.substr(k + 8, res.json.find('"', k + 8) - k - 8);
            if (said.insert(t).second) std::fprintf(stderr, "rasterlab_view: %s\n", t.c_str());
        }
        const fs::path p = dir / fmt::format("frame_{:03d}.png", i);
        std::ofstream f(p, std::ios::binary);
        f.write(res.png.data(), static_cast<std::streamsize>(res.png.size()));
        if (!f) {
            std::fprintf(stderr, "rasterlab_view: --record: %s: cannot write\n", p.c_str());
            return 1;
        }
        files.push_back(p);
        if (cameras.is_open()) cameras << render_command(va, args, fs::absolute(p, ec).string()) << "\n";
        std::fprintf(stderr, "\rrasterlab_view: frame %d of %d", i + 1, va.frames);
    }
    std::fputc('\n', stderr);
    int status = 0;
    try {
        if (gif) {
            std::vector<Image8> frames;
            for (const fs::path& p : files) frames.push_back(read_image8(p));
            write_gif(va.record, frames, va.fps);
        } else if (mp4) {
            std::vector<std::string> cmd{ffmpeg, "-y", "-loglevel", "error", "-framerate", std::to_string(va.fps), "-i",
                                         (dir / "frame_%03d.png").string(), "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                         "-c:v", "libx264", "-pix_fmt", "yuv420p", va.record};
            std::vector<char*> argv;
            for (std::string& s : cmd) argv.push_back(s.data());
            argv.push_back(nullptr);
            pid_t pid;
            int st = 0;
            if (::posix_spawn(&pid, ffmpeg.c_str(), nullptr, nullptr, argv.data(), environ) != 0 || ::waitpid(pid, &st, 0) < 0 ||
                !WIFEXITED(st) || WEXITSTATUS(st) != 0) {
                std::fprintf(stderr, "rasterlab_view: --record: %s: ffmpeg failed\n", va.record.c_str());
                status = 1;
            }
        }
    } catch (const InputError& e) {
        std::fprintf(stderr, "rasterlab_view: --record: %s\n", e.what());
        status = 1;
    }
    if (gif || mp4) fs::remove_all(dir, ec);
    if (status == 0) std::printf("rasterlab view: recorded %d frames of a %g-degree orbit: %s\n", va.frames, va.orbit, va.record.c_str());
    return status;
}

// ------------------------------------------------------------------ HTTP
struct ViewServer {
    ViewServer(ViewArgs& a, Worker& w, std::string camera) : va(a), worker(w), camera_json(std::move(camera)) {}
    ViewArgs& va;
    Worker& worker;
    std::string camera_json;
    Slot slot;
    std::mutex files_mutex;
    std::set<std::string> files;  // outputs/NAME: what this server wrote
    int shots = 0;
    // The last frames' PNGs, /frames/N.png: binary, so the HTTP library never compresses them
    // (it would deflate or brotli a JSON of base64 for seconds) and the page decodes them as files.
    std::mutex frames_mutex;
    std::map<std::uint64_t, std::string> frames;
    std::uint64_t frame_count = 0;

    static void json_reply(httplib::Response& res, int status, const std::string& json) {
        res.status = status;
        res.set_header("Cache-Control", "no-store");
        res.set_content(json, "application/json");
    }
    static void text_reply(httplib::Response& res, int status, const std::string& line) {
        res.status = status;
        res.set_content(line + "\n", "text/plain; charset=utf-8");
    }

    // The request's parameters as a frame's options, or a one-line reason (400).
    bool frame_args(const httplib::Request& req, std::vector<std::string>& args, std::string& why, bool screenshot) {
        std::map<std::string, std::string> given;
        for (const auto& [k, v] : req.params) {
            if (k == "seq") continue;
            if (std::find(kParams.begin(), kParams.end(), k) == kParams.end()) {
                std::string known;
                for (const std::string& p : kParams) known += (known.empty() ? "" : ", ") + p;
                why = fmt::format("unknown parameter '{}' (known: {}, seq)", k.substr(0, 64), known);
                return false;
            }
            if (given.count(k)) {
                why = fmt::format("parameter '{}' given twice", k);
                return false;
            }
            if (v.size() > 4096) {
                why = fmt::format("parameter '{}': longer than 4096 characters", k);
                return false;
            }
            for (const char c : v)
                if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
                    why = fmt::format("parameter '{}': a control character in its value", k);
                    return false;
                }
            given[k] = v;
        }
        for (const std::string& p : kParams) {
            const auto it = given.find(p);
            if (it == given.end()) continue;
            if (screenshot && (p == "debug" || p == "pixel" || p == "light")) continue;
            args.push_back("--" + p);
            args.push_back(it->second);
        }
        return true;
    }

    // Draws one frame; the reply's JSON names its PNG (png_url) or says what went wrong.
    void frame(const httplib::Request& req, httplib::Response& res, bool screenshot) {
        std::vector<std::string> args;
        std::string why;
        if (!frame_args(req, args, why, screenshot)) return json_reply(res, 400, "{\"error\":" + json_string(why) + "}");
        if (!slot.acquire(!screenshot)) {
            if (slot.stopping()) return json_reply(res, 503, "{\"error\":\"the server is stopping\"}");
            return json_reply(res, 409, "{\"error\":\"superseded by a newer frame request (frames are dropped, never queued)\",\"superseded\":true}");
        }
        const auto t0 = Clock::now();
        Worker::Result r = worker.call(screenshot ? "screenshot" : "frame", args, std::chrono::seconds(va.frame_timeout));
        slot.release();
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        const std::string seq = req.has_param("seq") ? req.get_param_value("seq") : "";
        int status = 200;
        if (r.status == "option" || r.status == "input") status = 400;
        else if (r.status == "timeout") status = 504;
        else if (r.status == "unavailable") status = 503;
        else if (r.status != "ok") status = 500;
        std::string tail = r.json.size() >= 2 && r.json.front() == '{' ? r.json.substr(1) : "}";
        std::string head = fmt::format("{{\"status\":{},\"seq\":{},\"server_ms\":{:.3f},\"worker_starts\":{},", json_string(r.status),
                                       json_string(seq), ms, worker.starts());
        if (status != 200) return json_reply(res, status, head + tail);
        head += "\"command\":" + json_string(render_command(va, args, "out.png")) + ",";
        if (screenshot) {
            std::error_code ec;
            fs::create_directories(va.out, ec);
            std::string name;
            {
                std::lock_guard lk(files_mutex);
                name = fmt::format("view-{}-{:03d}.png", ::getpid(), ++shots);
            }
            const fs::path path = fs::absolute(va.out / name, ec);
            std::ofstream f(path, std::ios::binary);
            f.write(r.png.data(), static_cast<std::streamsize>(r.png.size()));
            f.close();
            if (!f) return json_reply(res, 500, "{\"error\":" + json_string(fmt::format("{}: cannot write the screenshot", path.string())) + "}");
            {
                std::lock_guard lk(files_mutex);
                files.insert(name);
            }
            head += fmt::format("\"file\":{},\"url\":{},\"file_command\":{},", json_string(path.string()),
                                json_string("/outputs/" + name), json_string(render_command(va, args, path.string())));
            return json_reply(res, 200, head + tail);
        }
        std::uint64_t id;
        {
            std::lock_guard lk(frames_mutex);
            id = ++frame_count;
            frames[id] = std::move(r.png);
            while (frames.size() > 16) frames.erase(frames.begin());
        }
        json_reply(res, 200, head + fmt::format("\"png_url\":\"/frames/{}.png\",", id) + tail);
    }

    std::string info() const {
        std::string opts;
        for (const auto& [k, v] : va.options) opts += fmt::format("{}{}:{}", opts.empty() ? "" : ",", json_string(k), json_string(v));
        return fmt::format("{{\"ready\":{},\"camera\":{},\"options\":{{{}}},\"choices\":{{\"shadows\":{}}},\"render\":{},"
                           "\"frame_timeout\":{},\"out\":{}}}",
                           worker.ready(), camera_json, opts, shadow_modes_json(), json_string(render_command(va, {}, "out.png")),
                           va.frame_timeout, json_string(va.out.string()));
    }

    // Bound to the loopback, the view answers only requests addressed to it by a loopback
    // name (127.0.0.1, localhost, [::1]): a web page elsewhere cannot reach it through a DNS
    // name that resolves to 127.0.0.1 (DNS rebinding). Empty: any Host. Filled once the port
    // is known, before the server listens.
    std::set<std::string> hosts;

    void routes(httplib::Server& svr) {
        svr.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
            const std::string host = req.get_header_value("Host");
            if (hosts.empty() || hosts.count(host)) return httplib::Server::HandlerResponse::Unhandled;
            text_reply(res, 403, fmt::format("403 forbidden: Host '{}' is not this view's loopback address", host.substr(0, 80)));
            return httplib::Server::HandlerResponse::Handled;
        });
        svr.Get("/", [this](const httplib::Request&, httplib::Response& res) {
            res.set_header("Cache-Control", "no-store");
            res.set_content(kPage, sizeof kPage - 1, "text/html; charset=utf-8");
        });
        svr.Get("/info", [this](const httplib::Request&, httplib::Response& res) { json_reply(res, 200, info()); });
        svr.Get("/frame", [this](const httplib::Request& req, httplib::Response& res) { frame(req, res, false); });
        svr.Post("/screenshot", [this](const httplib::Request& req, httplib::Response& res) { frame(req, res, true); });
        svr.Get(R"(/frames/(\d{1,18})\.png)", [this](const httplib::Request& req, httplib::Response& res) {
            const std::string n = req.matches[1];
            std::string png;
            {
                std::lock_guard lk(frames_mutex);
                const auto it = frames.find(std::stoull(n));
                if (it != frames.end()) png = it->second;
            }
            if (png.empty()) return text_reply(res, 404, fmt::format("404 not found: frame {} is gone (the view keeps the last 16)", n));
            res.set_header("Cache-Control", "no-store");
            res.set_content(png, "image/png");
        });
        svr.Get(R"(/outputs/([^/]*))", [this](const httplib::Request& req, httplib::Response& res) {
            const std::string name = req.matches[1];
            bool known;
            {
                std::lock_guard lk(files_mutex);
                known = files.count(name) > 0;
            }
            if (!known) return text_reply(res, 404, fmt::format("404 not found: /outputs/{} is not a file this view wrote", name.substr(0, 80)));
            std::ifstream f(va.out / name, std::ios::binary);
            const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
            if (!f.good() && !f.eof()) return text_reply(res, 404, fmt::format("404 not found: /outputs/{} is gone", name));
            res.set_content(bytes, "image/png");
        });
        const httplib::Server::HandlerWithResponse on_error = [](const httplib::Request& req, httplib::Response& res) {
            if (res.body.empty()) {
                std::string why;
                switch (res.status) {
                    case 404: why = fmt::format("404 not found: {} {} (the view serves GET /, /info, /frame, /frames/N.png, "
                                                "/outputs/NAME and POST /screenshot)",
                                                req.method.substr(0, 16), req.path.substr(0, 120)); break;
                    case 400: why = "400 bad request: malformed HTTP"; break;
                    case 413: why = "413 payload too large: the view takes no request bodies"; break;
                    case 414: why = "414 URI too long"; break;
                    case 405: why = "405 method not allowed"; break;
                    default: why = fmt::format("{} error", res.status);
                }
                res.set_content(why + "\n", "text/plain; charset=utf-8");
            }
            return httplib::Server::HandlerResponse::Handled;
        };
        svr.set_error_handler(on_error);
    }
};

}  // namespace

int main(int argc, char** argv) {
    ViewArgs va;
    try {
        va = parse_args(argc, argv);
    } catch (const OptionError& e) {
        if (e.message.empty()) {
            std::fputs(usage().c_str(), stdout);
            return 0;
        }
        std::fprintf(stderr, "rasterlab_view: %s (--help for usage)\n", e.message.c_str());
        return 2;
    }
    // Ctrl-C and SIGTERM go to one thread (sigwait), blocked everywhere else,
    // before any thread exists; a dead browser connection must not kill us.
    sigset_t stop_signals;
    sigemptyset(&stop_signals);
    sigaddset(&stop_signals, SIGINT);
    sigaddset(&stop_signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
    std::signal(SIGPIPE, SIG_IGN);

    Worker worker(va.worker, va.scene);
    if (const std::string e = worker.start(); !e.empty()) {
        std::fprintf(stderr, "rasterlab_view: %s\n", e.c_str());
        return 1;
    }
    // The starting options, checked by rasterlab_render's parser in the worker; the starting camera.
    std::vector<std::string> init_args;
    for (const auto& [k, v] : va.options) init_args.push_back("--" + k), init_args.push_back(v);
    const Worker::Result init = worker.call("init", init_args, std::chrono::seconds(60));
    if (init.status != "ok") {
        std::string e = init.json;
        const std::size_t k = e.find("\"error\":\"");
        if (k != std::string::npos) e = e.substr(k + 9, e.rfind('"') - k - 9);
        std::fprintf(stderr, "rasterlab_view: %s\n", e.c_str());
        return init.status == "option" ? 2 : 1;
    }
    if (!va.record.empty()) return record(va, worker, init.json);

    ViewServer server(va, worker, init.json);
    httplib::Server svr;
    svr.new_task_queue = [] { return new httplib::ThreadPool(8); };
    svr.set_payload_max_length(64 * 1024);
    svr.set_read_timeout(10, 0);
    svr.set_write_timeout(30, 0);
    server.routes(svr);
    int port = va.port;
    if (va.port == 0) {
        port = svr.bind_to_any_port(va.host);
        if (port <= 0) {
            std::fprintf(stderr, "rasterlab_view: --host %s: cannot listen there\n", va.host.c_str());
            return 1;
        }
    } else if (!svr.bind_to_port(va.host, va.port)) {
        std::fprintf(stderr, "rasterlab_view: --port %d: cannot listen on %s:%d (in use? --port 0 picks a free one)\n",
                     va.port, va.host.c_str(), va.port);
        return 1;
    }
    const std::string host = va.host.find(':') != std::string::npos ? "[" + va.host + "]" : va.host;
    if (va.host == "127.0.0.1" || va.host == "localhost" || va.host == "::1")
        for (const char* h : {"127.0.0.1", "localhost", "[::1]"}) server.hosts.insert(fmt::format("{}:{}", h, port));
    std::printf("rasterlab view: http://%s:%d/  (%s; Ctrl-C stops it)\n", host.c_str(), port, va.scene_name.c_str());
    if (va.host != "127.0.0.1" && va.host != "localhost" && va.host != "::1")
        std::printf("rasterlab view: listening on %s: other machines may reach this page\n", va.host.c_str());
    std::fflush(stdout);

    std::atomic<bool> stopped{false};
    std::thread waiter([&] {
        int sig = 0;
        sigwait(&stop_signals, &sig);
        stopped = true;
        server.slot.stop();
        worker.set_stopping();
        worker.kill_now(false);  // a frame in flight ends now
        svr.stop();
    });
    const bool ok = svr.listen_after_bind();
    if (!stopped) {  // listen failed: wake the waiter
        kill(getpid(), SIGTERM);
    }
    waiter.join();
    worker.stop();
    std::printf("rasterlab view: stopped\n");
    return ok || stopped ? 0 : 1;
}
