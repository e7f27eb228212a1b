#pragma once
// The methods study: every method of the table on every scene, its RMSE and
// maximum error against the exact-coverage reference (reference.hpp) beside
// its median run time, and which methods form the front of best trade-offs
// (no other method is both at least as fast and at least as accurate).
// Used by the figures (labs/04_antialiasing/figures_aa.cpp), the demo and the
// diagnostic test that prints the table of docs/labs/appendix/04-antialiasing-studies.md.
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "04_antialiasing/aa_scenes.hpp"
#include "04_antialiasing/methods.hpp"
#include "04_antialiasing/reference.hpp"
#include "rasterlab/timer.hpp"
#include "rasterlab/engine/counters.hpp"

namespace rasterlab::lab4 {

struct StudyRow {
    std::string scene, method;
    int samples = 1, frames = 1;
    double rmse = 0, max_abs = 0;
    double median_ms = 0, min_ms = 0;  // process CPU time per picture
    long long shader_invocations = 0;  // per picture (TAA: all its frames)
    bool front = false;                // on the scene's best-trade-off front
};

// The reference of a scene (the triangles of Lab 3's FrontEnd, one thread).
inline Reference scene_reference(const AaScene& s) {
    ThreadPool pool(1);
    lab3::FrontEnd fe;
    lab3::FrontEndOptions o;
    o.cull = s.cull;
    o.box_margin = kMaxSampleOffset;  // keep triangles that cover no pixel centre
    RunReport report;
    const std::vector<DrawCall> draws = s.draws();
    fe.run(pool, draws, s.width, s.height, o, report);
    return exact_coverage_reference(fe, s.background);
}

// Marks the rows of each scene that no other row of that scene dominates
// (time ≤ and RMSE ≤, one of them <).
inline void mark_front(std::vector<StudyRow>& rows) {
    for (StudyRow& a : rows) {
        a.front = true;
        for (const StudyRow& b : rows) {
            if (&a == &b || a.scene != b.scene) continue;
            const bool no_worse = b.median_ms <= a.median_ms && b.rmse <= a.rmse;
            const bool better = b.median_ms < a.median_ms || b.rmse < a.rmse;
            if (no_worse && better) {
                a.front = false;
                break;
            }
        }
    }
}

// runs = timed renders per method (median CPU time); 0 = no timing (errors only).
inline std::vector<StudyRow> run_study(const std::vector<AaScene>& scenes, std::span<const Method> ms, int threads,
                                       int runs) {
    std::vector<StudyRow> rows;
    MethodRenderer<> r(threads);
    for (const AaScene& s : scenes) {
        const Reference ref = scene_reference(s);
        const std::vector<DrawCall> draws = s.draws();
        for (const Method& m : ms) {
            StudyRow row;
            row.scene = s.name;
            row.method = std::string(m.name);
            row.samples = samples_of(m);
            row.frames = m.frames;
            RunReport report;
            const ErrorStats e = error_against(r.render(m, draws, s.width, s.height, s.background, s.cull, report), ref.image);
            row.rmse = e.rmse;
            row.max_abs = e.max_abs;
            row.shader_invocations = report.count(counters::shader_invocations);
            if (runs > 0) {
                // Process CPU time per render, median of `runs` after one warm-up:
                // on a shared machine far steadier than wall time (with one
                // thread the two agree on an idle machine).
                std::vector<double> ms_cpu;
                for (int k = 0; k <= runs; ++k) {
                    const double t0 = process_cpu_ms();
                    RunReport rr;
                    r.render(m, draws, s.width, s.height, s.background, s.cull, rr);
                    if (k > 0) ms_cpu.push_back(process_cpu_ms() - t0);
                }
                const TimingStats t = summarize_ms(ms_cpu);
                row.median_ms = t.median_ms;
                row.min_ms = t.min_ms;
            }
            rows.push_back(row);
        }
    }
    mark_front(rows);
    return rows;
}

// A Markdown table of the rows (docs/labs/appendix/04-antialiasing-studies.md).
inline std::string study_table(const std::vector<StudyRow>& rows) {
    std::string t = "| scene | method | samples/px | shader calls | RMSE | max error | median CPU ms | front |\n";
    t += "|---|---|---:|---:|---:|---:|---:|:---:|\n";
    for (const StudyRow& r : rows)
        t += fmt::format("| {} | {} | {} | {} | {:.4f} | {:.3f} | {:.3f} | {} |\n", r.scene, r.method,
                         r.frames > 1 ? fmt::format("1 x {} frames", r.frames) : std::to_string(r.samples),
                         r.shader_invocations, r.rmse, r.max_abs, r.median_ms, r.front ? "yes" : "");
    return t;
}

// The study's scene set at a given scale (1 = the tests' sizes).
inline std::vector<AaScene> study_scenes(int scale = 1) {
    return {starburst_scene(192 * scale, 192 * scale, 48), text_scene(192 * scale, 96 * scale),
            objects_scene(256 * scale, 144 * scale)};
}

}  // namespace rasterlab::lab4
