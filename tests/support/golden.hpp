#pragma once
// Golden images: reference renders committed under tests/golden/labNN/.
//
// A golden file is made by the reference solution, so on its own it proves
// nothing; each one is paired with a check in tests/common/test_golden_files.cpp
// that tests the FILE against an independent computation (ray casting,
// analysis), and the lab's golden test checks the current build against the file.
//
// Regenerate with `./lab golden` (it sets RASTERLAB_UPDATE_GOLDEN=1 and runs the
// tests tagged [golden] of the reference build); then re-run ./lab test so the
// independent checks judge the new files.
#include <cstdlib>
#include <filesystem>
#include <string>

#include "rasterlab/color.hpp"
#include "rasterlab/image.hpp"
#include "rasterlab/image_io.hpp"
#include "support/support.hpp"

namespace rasterlab::test {

inline std::filesystem::path golden_path(const std::string& rel) {
    return std::filesystem::path(RASTERLAB_TESTS_DIR) / "golden" / rel;
}

inline bool updating_golden() {
    const char* v = std::getenv("RASTERLAB_UPDATE_GOLDEN");
    return v && std::string(v) == "1";
}

// The golden 8-bit sRGB image `rel`; in update mode it first writes `actual` there.
inline Image8 golden_image8(const std::string& rel, const ImageF& actual) {
    const std::filesystem::path p = golden_path(rel);
    if (updating_golden()) {
        std::filesystem::create_directories(p.parent_path());
        write_png(p, actual);
    }
    return read_image8(p);
}

// Number of pixels whose bytes differ in any channel (sizes must match); `a` is
// the image under test, `b` the golden one. When some differ and the grader asked
// for image reports ($RASTERLAB_IMAGE_REPORT_DIR), both are written there too.
inline long long count_different_pixels(const Image8& a, const Image8& b) {
    long long n = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            for (int c = 0; c < a.channels(); ++c)
                if (a.at(x, y, c) != b.at(x, y, c)) {
                    ++n;
                    break;
                }
    if (n > 0 && !image_report_dir().empty()) {
        ImageReport r;
        r.label = "golden image";
        r.metric = "pixels different";
        r.value = static_cast<double>(n);
        r.threshold = 0;
        r.limit = 0;
        r.summary = std::to_string(n) + " of " + std::to_string(static_cast<long long>(a.width()) * a.height()) +
                    " pixels differ from the golden image (byte-exact comparison)";
        write_image_report(r, a, b);
    }
    return n;
}

}  // namespace rasterlab::test
