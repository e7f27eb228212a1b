#include "support/support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "rasterlab/color.hpp"
#include "rasterlab/error.hpp"
#include "rasterlab/image_io.hpp"
#include "rasterlab/json.hpp"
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
        const std::string test = current_test_name();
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

fs::path image_report_dir() {
    const char* env = std::getenv("RASTERLAB_IMAGE_REPORT_DIR");
    if (env && *env) return fs::path(env);
    // ./lab test runs many test cases at once: one folder per test case under the root.
    const char* root = std::getenv("RASTERLAB_IMAGE_REPORT_ROOT");
    if (!root || !*root) return fs::path();
    std::string test;
    try {
        test = Catch::getResultCapture().getCurrentTestName();
    } catch (...) {
    }
    return fs::path(root) / file_safe(test);
}

namespace {

std::string json_number(double v) {
    if (!std::isfinite(v)) return "null";
    std::ostringstream o;
    o.precision(10);
    o << v;
    return o.str();
}

// The next free report number in `dir` (reports of one process are numbered in order).
int next_report_number(const fs::path& dir) {
    static int counter = 0;
    while (counter < 1000) {
        char name[32];
        std::snprintf(name, sizeof name, "%03d.json", counter);
        if (!fs::exists(dir / name)) return counter;
        ++counter;
    }
    return -1;
}

// A heat map of the largest channel difference in sRGB codes: black (equal) through
// red to yellow (a difference of 64 codes or more).
Image8 heat_map(const Image8& a, const Image8& b) {
    Image8 out(a.width(), a.height(), 3);
    const int ch = std::min(a.channels(), b.channels());
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            int m = 0;
            for (int c = 0; c < std::min(ch, 3); ++c) m = std::max(m, std::abs(int(a.at(x, y, c)) - int(b.at(x, y, c))));
            const double t = std::min(1.0, m / 64.0);
            out.at(x, y, 0) = static_cast<std::uint8_t>(m == 0 ? 0 : std::lround(96 + 159 * std::min(1.0, 2 * t)));
            out.at(x, y, 1) = static_cast<std::uint8_t>(std::lround(255 * std::max(0.0, 2 * t - 1)));
            out.at(x, y, 2) = 0;
        }
    return out;
}

int pending_variants = 0;  // variants offered for the next report

}  // namespace

void write_image_report(const ImageReport& r, const Image8& student, const Image8& reference) {
    try {
        const fs::path dir = image_report_dir();
        if (dir.empty()) return;
        fs::create_directories(dir);
        const int n = next_report_number(dir);
        if (n < 0) return;
        char base[16];
        std::snprintf(base, sizeof base, "%03d", n);
        const std::string b = base;
        const bool same_size = student.width() == reference.width() && student.height() == reference.height() &&
                               student.channels() == reference.channels();
        if (!student.empty()) write_png8(dir / (b + "_student.png"), student);
        if (!reference.empty()) write_png8(dir / (b + "_reference.png"), reference);
        if (same_size && !student.empty()) write_png8(dir / (b + "_diff.png"), heat_map(student, reference));
        std::string test;
        try {
            test = current_test_name();
        } catch (...) {
        }
        std::ofstream f(dir / (b + ".json.tmp"));
        f << "{\"test\": " << json_string(test) << ", \"label\": " << json_string(r.label)
          << ", \"metric\": " << json_string(r.metric) << ", \"value\": " << json_number(r.value)
          << ", \"threshold\": " << json_number(r.threshold) << ", \"limit\": " << json_number(r.limit)
          << ", \"summary\": " << json_string(r.summary) << ", \"student\": "
          << json_string(student.empty() ? "" : b + "_student.png") << ", \"reference\": "
          << json_string(reference.empty() ? "" : b + "_reference.png") << ", \"diff\": "
          << json_string(same_size && !student.empty() ? b + "_diff.png" : "") << "}\n";
        f.close();
        fs::rename(dir / (b + ".json.tmp"), dir / (b + ".json"));  // complete, or not there
        pending_variants = 0;
    } catch (...) {
        // A report is a courtesy: it must never change the test's result.
    }
}

void write_image_report(const ImageReport& r, const ImageF& student, const ImageF& reference) {
    try {
        write_image_report(r, student.empty() ? Image8() : to_srgb8(student),
                           reference.empty() ? Image8() : to_srgb8(reference));
    } catch (...) {
    }
}

void offer_mistake_variant(const std::string& mistake, const ImageF& image) {
    try {
        const fs::path dir = image_report_dir();
        if (dir.empty() || image.empty()) return;
        fs::create_directories(dir);
        const int n = next_report_number(dir);
        if (n < 0 || pending_variants >= 16) return;
        char base[16];
        std::snprintf(base, sizeof base, "%03d", n);
        write_png8(dir / (std::string(base) + "_variant_" + file_safe(mistake) + ".png"), to_srgb8(image));
        ++pending_variants;
    } catch (...) {
    }
}

ImageF label_image(const std::vector<int>& labels, int w, int h) {
    ImageF out(w, h, 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int id = labels[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)];
            float* p = out.pixel(x, y);
            if (id == -1) {
                p[0] = p[1] = p[2] = 0.0f;
            } else if (id < 0) {
                p[0] = p[1] = p[2] = 0.2f;
            } else {  // golden-angle hues, bright: neighbouring labels look different
                const double hue = std::fmod(0.618033988749895 * id, 1.0) * 6.0;
                const int k = static_cast<int>(hue);
                const float f = static_cast<float>(hue - k);
                const float v[6][3] = {{1, f, 0}, {1 - f, 1, 0}, {0, 1, f}, {0, 1 - f, 1}, {f, 0, 1}, {1, 0, 1 - f}};
                for (int c = 0; c < 3; ++c) p[c] = 0.1f + 0.8f * v[k % 6][c];
            }
        }
    return out;
}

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
        ImageReport rep;  // sizes differ: no diff, but the grader can still show both
        rep.label = label;
        rep.metric = "size";
        rep.summary = r.message;
        write_image_report(rep, actual, expected);
        return r;
    }
    if (!r.ok && !actual.empty()) {
        r.message += save_pictures(actual, expected, threshold, label);
        ImageReport rep;
        rep.label = label;
        rep.metric = "fraction of pixels over threshold";
        rep.threshold = threshold;
        rep.limit = max_fraction;
        rep.summary = r.message;
        try {
            const ImageDiff d = compare_images(actual, expected, threshold, max_fraction);
            rep.value = d.fraction_over;
        } catch (...) {
        }
        write_image_report(rep, actual, expected);
    }
    return r;
}

}  // namespace rasterlab::test
