#include "rasterlab/progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace rasterlab {

bool Progress::should_draw() {
    const char* ci = std::getenv("CI");
    if (ci && (std::strcmp(ci, "true") == 0 || std::strcmp(ci, "1") == 0)) return false;
    return isatty(STDERR_FILENO) == 1;
}

Progress::Progress(std::string label, std::size_t total)
    : label_(std::move(label)), total_(total), enabled_(should_draw()) {}

Progress::~Progress() {
    if (enabled_ && last_permille_ >= 0) std::fputc('\n', stderr);
}

void Progress::advance(std::size_t n) { set(done_ + n); }

void Progress::set(std::size_t done) {
    done_ = done > total_ ? total_ : done;
    if (enabled_) draw();
}

void Progress::draw() {
    int permille = total_ ? static_cast<int>(1000 * done_ / total_) : 1000;
    if (permille == last_permille_) return;  // redraw only when the bar moves
    last_permille_ = permille;
    constexpr int width = 30;
    int filled = permille * width / 1000;
    char bar[width + 1];
    for (int i = 0; i < width; ++i) bar[i] = i < filled ? '#' : '.';
    bar[width] = '\0';
    std::fprintf(stderr, "\r%s [%s] %zu/%zu", label_.c_str(), bar, done_, total_);
    std::fflush(stderr);
}

}  // namespace rasterlab
