#pragma once
// A run report: what ran (stages with their times and counters) and what was
// left out, and why. Programs print it with --stats / --explain.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rasterlab {

// A work counter: its id (the C++ name it is declared under) and the text a report
// prints. Declare each once with RASTERLAB_COUNTER in a registry header (the
// renderers': engine/include/rasterlab/engine/counters.hpp) and name the constant:
// RunReport takes no string for a counter, so a misspelt one does not build.
struct Counter {
    std::string_view id;
    std::string_view text;
};

#define RASTERLAB_COUNTER(name, text) inline constexpr ::rasterlab::Counter name{#name, text}

class RunReport {
public:
    // Adds `ms` to the stage `name` (stages keep their first-seen order).
    void add_time(const std::string& stage, double ms);
    // Adds `n` to `counter` (counters keep their first-seen order).
    void add_count(const Counter& counter, long long n);
    // Records that something was not done, and why ("shadow pass: no light casts shadows").
    void left_out(const std::string& what, const std::string& why);

    double time_ms(const std::string& stage) const;   // 0 when the stage never ran
    // The total of `counter`. A counter the run never reported is not 0: count()
    // throws std::logic_error naming it, so "must be 0" cannot pass by omission.
    long long count(const Counter& counter) const;
    bool reported(const Counter& counter) const;
    // Every reported counter, in first-seen order.
    const std::vector<std::pair<Counter, long long>>& counters() const { return counters_; }
    const std::vector<std::pair<std::string, std::string>>& omissions() const { return omitted_; }

    // Human-readable table: stages with ms and share, counters, omissions.
    std::string format() const;
    // The report as one JSON object, for tests that check counters, not prose
    // (rasterlab_render --plan-json; labs/apps/check_plan.py):
    //   {"stages":[{"name","ms"}],"counters":{"<Counter id>":n,...},"left_out":[{"what","why"}]}
    // Counters are keyed by their C++ id (shadow_passes), in first-seen order;
    // a counter the run never reported is absent (not 0).
    std::string to_json() const;

private:
    std::vector<std::pair<std::string, double>> stages_;
    std::vector<std::pair<Counter, long long>> counters_;
    std::vector<std::pair<std::string, std::string>> omitted_;
};

// Times a scope and adds it to a report's stage when the scope ends.
class ScopedStage {
public:
    ScopedStage(RunReport& report, std::string stage);
    ~ScopedStage();
    ScopedStage(const ScopedStage&) = delete;
    ScopedStage& operator=(const ScopedStage&) = delete;

private:
    RunReport& report_;
    std::string stage_;
    double start_ms_;
};

}  // namespace rasterlab
