#pragma once
// A run report: what ran (stages with their times and counters) and what was
// left out, and why. Programs print it with --stats / --explain.
#include <string>
#include <utility>
#include <vector>

namespace rasterlab {

class RunReport {
public:
    // Adds `ms` to the stage `name` (stages keep their first-seen order).
    void add_time(const std::string& stage, double ms);
    // Adds `n` to the counter `name`.
    void add_count(const std::string& counter, long long n);
    // Records that something was not done, and why ("shadow pass: no light casts shadows").
    void left_out(const std::string& what, const std::string& why);

    double time_ms(const std::string& stage) const;   // 0 when the stage never ran
    long long count(const std::string& counter) const;  // 0 when never counted
    const std::vector<std::pair<std::string, std::string>>& omissions() const { return omitted_; }

    // Human-readable table: stages with ms and share, counters, omissions.
    std::string format() const;

private:
    std::vector<std::pair<std::string, double>> stages_;
    std::vector<std::pair<std::string, long long>> counters_;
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
