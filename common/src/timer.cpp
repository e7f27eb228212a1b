#include "rasterlab/timer.hpp"

#include <ctime>

namespace rasterlab {

double process_cpu_ms() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

TimingStats summarize_ms(std::vector<double> samples) {
    TimingStats s;
    if (samples.empty()) return s;
    std::sort(samples.begin(), samples.end());
    std::size_t n = samples.size();
    s.runs = static_cast<int>(n);
    s.min_ms = samples.front();
    s.max_ms = samples.back();
    s.median_ms = n % 2 ? samples[n / 2] : 0.5 * (samples[n / 2 - 1] + samples[n / 2]);
    return s;
}

TimingStats time_runs(const std::function<void()>& fn, int runs, int warmup) {
    for (int i = 0; i < warmup; ++i) fn();
    std::vector<double> t;
    t.reserve(static_cast<std::size_t>(std::max(runs, 0)));
    for (int i = 0; i < runs; ++i) {
        Timer timer;
        fn();
        t.push_back(timer.ms());
    }
    return summarize_ms(std::move(t));
}

}  // namespace rasterlab
