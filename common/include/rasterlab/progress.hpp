#pragma once
// A progress bar on stderr for long work. Silent when stderr is not a terminal or
// when the environment has CI=true, so logs stay clean.
#include <cstddef>
#include <string>

namespace rasterlab {

class Progress {
public:
    Progress(std::string label, std::size_t total);
    ~Progress();  // finishes the line if anything was drawn
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    void advance(std::size_t n = 1);  // thread-compatible, not thread-safe: call from one thread
    void set(std::size_t done);
    bool enabled() const noexcept { return enabled_; }

    // The rule used by the constructor: a TTY on stderr and CI not "true"/"1".
    static bool should_draw();

private:
    void draw();
    std::string label_;
    std::size_t total_, done_ = 0;
    int last_permille_ = -1;
    bool enabled_;
};

}  // namespace rasterlab
