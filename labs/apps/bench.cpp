// rasterlab_bench: times Lab 3's renderer on the standard benchmark scene.
//
//   rasterlab_bench [--threads N] [--frames N] [--warmup N]
//
// The scene is shared/bench/llvmpipe/README.md's (make_benchmark_scene), drawn
// at 1920x1080 with one flat colour, back faces culled and no depth test (the
// scope of Lab 3). The renderer and the framebuffer are made once; --warmup
// frames are drawn untimed first (the first frame pays the page faults and
// grows the renderer's storage), then every one of --frames frames is timed.
//
// "frame" = Framebuffer::clear (stage "clear") + FlatRenderer::render (vertex
// transform, clipping, snapping, setup, binning, coverage + colour writes), so
// it INCLUDES the clear, as llvmpipe's frames do. Printed: median [min-max] ms per frame, Mtriangles/s (input
// triangles / median frame time), the process CPU time per frame, the median
// of each stage, the fragment count, and one line starting with "json " for
// scripts (the figures above plus every timed frame's ms).
//
// Exit status: 0; 1 when the lab throws; 2 for a bad option; 3 when the
// fragment count is not llvmpipe's 1,742,576 (the coverage is wrong, so the
// time means nothing).
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include <time.h>

#include <fmt/format.h>

#include "03_rasterization/scene_draws.hpp"
#include "rasterlab/error.hpp"
#include "rasterlab/options.hpp"
#include "rasterlab/procedural.hpp"
#include "rasterlab/report.hpp"
#include "rasterlab/thread_pool.hpp"
#include "rasterlab/timer.hpp"

namespace {

using namespace rasterlab;

constexpr int kWidth = 1920, kHeight = 1080;
constexpr long long kExpectedFragments = 1742576;  // llvmpipe --stats, culled, no depth test
struct Args {
    int threads = 0, frames = 20, warmup = 3;
};


Args parse(int argc, char** argv) {
    Args a;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        auto value = [&]() -> std::string_view {
            if (i + 1 >= argc) throw OptionError{fmt::format("{}: needs a value", arg)};
            return argv[++i];
        };
        if (arg == "--threads") a.threads = parse_int_option(arg, value(), 1, 256);
        else if (arg == "--frames") a.frames = parse_int_option(arg, value(), 1, 100000);
        else if (arg == "--warmup") a.warmup = parse_int_option(arg, value(), 0, 100000);
        else if (arg == "-h" || arg == "--help") throw OptionError{""};
        else throw OptionError{fmt::format("{}: unknown option", arg)};
    }
    return a;
}

constexpr const char* kUsage = "usage: rasterlab_bench [--threads N] [--frames N] [--warmup N]\n";

// CPU time of the whole process (all threads), ms: less disturbed than wall
// time by other processes on a busy machine.
double process_cpu_ms() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

std::string stats_text(const TimingStats& s) {
    return fmt::format("{:.2f} [{:.2f}-{:.2f}]", s.median_ms, s.min_ms, s.max_ms);
}

}  // namespace

int main(int argc, char** argv) {
    Args args;
    try {
        args = parse(argc, argv);
    } catch (const OptionError& e) {
        if (e.message.empty()) {
            std::fputs(kUsage, stdout);
            return 0;
        }
        std::fprintf(stderr, "rasterlab_bench: %s (--help for usage)\n", e.message.c_str());
        return 2;
    }
    try {
        const Scene scene = make_benchmark_scene();
        const lab3::SceneView view = lab3::flatten_scene(scene, kWidth, kHeight);
        std::vector<lab3::DrawCall> draws = view.draws;
        long long triangles = 0;
        for (const lab3::DrawCall& d : draws) triangles += static_cast<long long>(d.indices.size() / 3);

        const int threads = args.threads > 0 ? args.threads : ThreadPool::hardware_threads();
        lab3::FlatRenderer renderer(threads);
        Framebuffer fb(kWidth, kHeight);
        const glm::vec4 background(0.2f, 0.3f, 0.4f, 1.0f);  // llvmpipe's clear colour

        // The stages of a frame, in order (FlatRenderer::render names its own).
        const std::vector<std::string> stages{"clear", "clip + setup", "binning", "raster"};
        std::vector<double> frame_ms, cpu_ms;
        std::vector<std::vector<double>> stage_ms(stages.size());
        frame_ms.reserve(static_cast<std::size_t>(args.frames));
        cpu_ms.reserve(static_cast<std::size_t>(args.frames));
        for (auto& s : stage_ms) s.reserve(static_cast<std::size_t>(args.frames));
        long long fragments = -1;
        bool same_count = true;
        for (int f = 0; f < args.warmup + args.frames; ++f) {
            RunReport report;
            const double cpu0 = process_cpu_ms();
            Timer timer;
            {
                ScopedStage stage(report, "clear");
                fb.clear(background);
            }
            renderer.render(draws, CullMode::back, fb, report);
            const double t = timer.ms();
            const double cpu = process_cpu_ms() - cpu0;
            const long long n = report.count("fragments");
            if (fragments >= 0 && n != fragments) same_count = false;
            fragments = n;
            if (f < args.warmup) continue;
            frame_ms.push_back(t);
            cpu_ms.push_back(cpu);
            for (std::size_t s = 0; s < stages.size(); ++s) stage_ms[s].push_back(report.time_ms(stages[s]));
        }

        const TimingStats frame = summarize_ms(frame_ms), cpu = summarize_ms(cpu_ms);
        const double mtris = frame.median_ms > 0 ? static_cast<double>(triangles) / frame.median_ms / 1000.0 : 0.0;
        std::printf("rasterlab_bench: standard scene (shared/bench/llvmpipe/README.md), %dx%d, flat colour,\n"
                    "  back faces culled, no depth test (Lab 3); %d thread(s), %d timed frame(s) after %d warm-up\n",
                    kWidth, kHeight, threads, args.frames, args.warmup);
        std::printf("frame (clear, clip+setup, binning, coverage+writes): %s ms, %.2f Mtriangles/s "
                    "(%lld input triangles)\n",
                    stats_text(frame).c_str(), mtris, triangles);
        std::printf("  %-14s %s ms (process CPU time of the frame, all threads)\n", "cpu", stats_text(cpu).c_str());
        std::string json = fmt::format(
            "{{\"program\":\"rasterlab_bench\",\"width\":{},\"height\":{},\"threads\":{},\"frames\":{},\"warmup\":{},"
            "\"triangles\":{},\"fragments\":{},"
            "\"frame_ms\":{{\"median\":{:.4f},\"min\":{:.4f},\"max\":{:.4f}}},\"mtris_per_s\":{:.4f},\"cpu_ms\":{:.4f}",
            kWidth, kHeight, threads, args.frames, args.warmup, triangles, fragments, frame.median_ms,
            frame.min_ms, frame.max_ms, mtris, cpu.median_ms);
        json += ",\"stages_ms\":{";
        for (std::size_t s = 0; s < stages.size(); ++s) {
            const TimingStats st = summarize_ms(stage_ms[s]);
            std::printf("  %-14s %s ms\n", stages[s].c_str(), stats_text(st).c_str());
            json += fmt::format("{}\"{}\":{:.4f}", s ? "," : "", stages[s], st.median_ms);
        }
        json += "}";
        // Every timed frame, so a script can pool frames over several processes.
        std::string list;
        for (const double x : frame_ms) list += fmt::format("{}{:.4f}", list.empty() ? "" : ",", x);
        json += fmt::format(",\"frames_ms\":[{}]}}", list);
        const bool ok = fragments == kExpectedFragments && same_count;
        std::printf("fragments %lld (llvmpipe: %lld)%s\n", fragments, kExpectedFragments,
                    ok ? "" : same_count ? "  MISMATCH" : "  MISMATCH (differs between frames)");
        std::printf("json %s\n", json.c_str());
        if (!ok) {
            std::fprintf(stderr, "rasterlab_bench: fragment count %lld is not %lld: coverage is wrong\n", fragments,
                         kExpectedFragments);
            return 3;
        }
        return 0;
    } catch (const NotImplemented& e) {
        std::fprintf(stderr, "rasterlab_bench: %s (finish the lab first)\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rasterlab_bench: %s\n", e.what());
        return 1;
    }
}
