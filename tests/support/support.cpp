#include "support/support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "rasterlab/error.hpp"
#include "rasterlab/image_io.hpp"
#include "rasterlab/metrics.hpp"

namespace rasterlab::inline test {

namespace fs = std::filesystem;

fs::path scratch_dir(const std::string& sub) {
    const char* env = std::getenv("RASTERLAB_SCRATCH");
    const fs::path root = env && *env ? fs::path(env) : fs::temp_directory_path() / "rasterlab-scratch";
    const fs::path dir = sub.empty() ? root : root / sub;
    fs::create_directories(dir);
    return dir;
}

namespace {

// A test name as a file name: keep [A-Za-z0-9._-], replace the rest.
std::string file_safe(const std::string& s) {
    std::string out;
    for (char c : s) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                        c == '.' || c == '_' || c == '-';
        out += ok ? c : '_';
    }
    return out.empty() ? std::string("unnamed") : out;
}

// Writes what can be written; a picture that cannot be saved (e.g. 7 channels)
// must not hide the comparison result, so errors become part of the message.
std::string save_pictures(const ImageF& actual, const ImageF& expected, float threshold,
                          const std::string& label) {
    try {
        const std::string test = Catch::getResultCapture().getCurrentTestName();
        const fs::path dir = scratch_dir("images/" + file_safe(test));
        const std::string base = file_safe(label);
        const fs::path a = dir / (base + "_actual.png");
        const fs::path e = dir / (base + "_expected.png");
        const fs::path d = dir / (base + "_diff.png");
        write_png(a, actual);
        write_png(e, expected);
        write_png(d, diff_image(actual, expected, threshold));
        return "; wrote " + a.string() + ", " + e.filename().string() + ", " +
               d.filename().string();
    } catch (const std::exception& ex) {
        return std::string("; could not save pictures: ") + ex.what();
    }
}

}  // namespace

ImageF diff_image(const ImageF& actual, const ImageF& expected, float threshold) {
    ImageF out(actual.width(), actual.height(), 3);
    const int ch = std::min(actual.channels(), expected.channels());
    for (int y = 0; y < out.height(); ++y)
        for (int x = 0; x < out.width(); ++x) {
            float m = 0.0f;
            bool bad = false;
            for (int c = 0; c < ch; ++c) {
                const float a = actual.pixel(x, y)[c], e = expected.pixel(x, y)[c];
                if (a == e) continue;
                const float d = std::fabs(a - e);
                if (!std::isfinite(d)) bad = true;
                else m = std::max(m, d);
            }
            float* p = out.pixel(x, y);
            if (bad || m > threshold) {
                p[0] = 1.0f;
                p[1] = p[2] = 0.0f;
            } else {
                p[0] = p[1] = p[2] = threshold > 0 ? std::min(1.0f, m / (2.0f * threshold)) : 0.0f;
            }
        }
    return out;
}

ImageMatch images_match(const ImageF& actual, const ImageF& expected, float threshold,
                        double max_fraction, const std::string& label) {
    ImageMatch r;
    try {
        const ImageDiff d = compare_images(actual, expected, threshold, max_fraction);
        r.ok = d.pass;
        r.message = label + ": " + d.summary();
    } catch (const Error& ex) {
        r.ok = false;
        r.message = label + ": " + ex.what();
        return r;  // sizes differ: nothing sensible to draw
    }
    if (!r.ok && !actual.empty()) r.message += save_pictures(actual, expected, threshold, label);
    return r;
}

}  // namespace rasterlab::test
