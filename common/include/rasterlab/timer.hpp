#pragma once
// Wall-clock timing: a Timer, and median-of-runs measurement for benchmarks and
// error-versus-run-time tables. Timing is never asserted in unit tests.
#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

namespace rasterlab {

class Timer {
public:
    using clock = std::chrono::steady_clock;
    Timer() : start_(clock::now()) {}
    void restart() { start_ = clock::now(); }
    double ms() const { return std::chrono::duration<double, std::milli>(clock::now() - start_).count(); }
    double seconds() const { return ms() / 1000.0; }

private:
    clock::time_point start_;
};

struct TimingStats {
    double median_ms = 0, min_ms = 0, max_ms = 0;
    int runs = 0;
};

// CPU time of the whole process so far (all its threads), in ms: less disturbed
// than wall time by other processes on a busy machine.
double process_cpu_ms();

// Summary of a set of run times (ms); empty input gives all zeros.
TimingStats summarize_ms(std::vector<double> samples);

// Runs fn `warmup` times untimed, then `runs` times timed; returns the summary.
TimingStats time_runs(const std::function<void()>& fn, int runs, int warmup = 1);

}  // namespace rasterlab
