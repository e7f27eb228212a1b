// Lab 4 sampling theory, hidden tests: more sizes, random kernels, the zone
// plate, errors and extreme sizes. Same independent references as the public
// tests (../sampling_util.hpp).
#include "support/catch.hpp"

#include <limits>

#include "../sampling_util.hpp"
#include "rasterlab/error.hpp"

using namespace lab4test;

namespace {

std::vector<cd> dft_cv(const ImageF& img) {
    cv::Mat m(img.height(), img.width(), CV_64F), f;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) m.at<double>(y, x) = img.at(x, y);
    cv::dft(m, f, cv::DFT_COMPLEX_OUTPUT);
    std::vector<cd> out(static_cast<std::size_t>(img.width()) * img.height());
    for (int v = 0; v < f.rows; ++v)
        for (int u = 0; u < f.cols; ++u) {
            const cv::Vec2d z = f.at<cv::Vec2d>(v, u);
            out[static_cast<std::size_t>(v) * img.width() + u] = cd(z[0], z[1]);
        }
    return out;
}

ImageF lowpass_ref(const ImageF& img, double cutoff) {
    cv::Mat m(img.height(), img.width(), CV_64F), f, back;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) m.at<double>(y, x) = img.at(x, y);
    cv::dft(m, f, cv::DFT_COMPLEX_OUTPUT);
    for (int v = 0; v < f.rows; ++v)
        for (int u = 0; u < f.cols; ++u) {
            const int su = u <= f.cols / 2 ? u : u - f.cols, sv = v <= f.rows / 2 ? v : v - f.rows;
            if (std::max(std::abs(su) / double(f.cols), std::abs(sv) / double(f.rows)) > cutoff)
                f.at<cv::Vec2d>(v, u) = cv::Vec2d(0, 0);
        }
    cv::dft(f, back, cv::DFT_INVERSE | cv::DFT_SCALE | cv::DFT_REAL_OUTPUT);
    ImageF out(img.width(), img.height(), 1);
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) out.at(x, y) = static_cast<float>(back.at<double>(y, x));
    return out;
}

double ac_energy(const ImageF& img) {
    double mean = 0, e = 0;
    for (float v : img.storage()) mean += v;
    mean /= static_cast<double>(img.size());
    for (float v : img.storage()) e += (v - mean) * (v - mean);
    return e;
}

}  // namespace

TEST_CASE("lab4.hidden.spectrum.random_sizes", "[lab04][task:S1][points:3][hidden]") {
    const std::pair<int, int> sizes[] = {{1, 1}, {2, 3}, {5, 7}, {11, 4}, {13, 1}, {1, 13}, {8, 9}, {17, 6}};
    for (auto [w, h] : sizes)
        for (DftPadding pad : {DftPadding::none, DftPadding::optimal}) {
            INFO(w << "x" << h << (pad == DftPadding::optimal ? " padded" : ""));
            const ImageF img = random_image(w, h, static_cast<std::uint64_t>(w * 31 + h));
            const ImageF f = dft2d(img, pad);
            const int pw = pad == DftPadding::optimal ? cv::getOptimalDFTSize(w) : w;
            const int ph = pad == DftPadding::optimal ? cv::getOptimalDFTSize(h) : h;
            REQUIRE(f.width() == pw);
            REQUIRE(f.height() == ph);
            double mean = 0;
            for (float v : img.storage()) mean += v;
            mean /= static_cast<double>(img.size());
            ImageF padded(pw, ph, 1, static_cast<float>(mean));
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) padded.at(x, y) = img.at(x, y);
            const std::vector<cd> ref = dft_brute(padded);
            double worst = 0;
            for (int v = 0; v < ph; ++v)
                for (int u = 0; u < pw; ++u)
                    worst = std::max(worst, std::abs(cd(f.at(u, v, 0), f.at(u, v, 1)) - ref[static_cast<std::size_t>(v) * pw + u]));
            CHECK(worst < 1e-4);
            // Centring: DC to (W/2, H/2).
            const ImageF lm = log_magnitude_centred(f);
            CHECK(lm.at(pw / 2, ph / 2) == Approx(std::log1p(std::abs(ref[0]))).epsilon(1e-5));
        }
}

TEST_CASE("lab4.hidden.sampling.zone_plate_replicas", "[lab04][task:S3][points:2][hidden]") {
    // The zone plate sampled every 2 and every 4 pixels (offset 1, 2): the sampled
    // spectrum is the phased sum of the shifted copies, checked against cv::dft.
    const int n = 48;
    const ImageF zp = zone_plate_ref(n, n, 0.4);
    const std::vector<cd> f = dft_cv(zp);
    for (int s : {2, 4}) {
        INFO("step " << s);
        const int m = n / s, o = s / 2;
        const std::vector<cd> fs = dft_cv(sample_image(zp, s, SampleMode::impulse_train));
        double worst = 0;
        for (int v = 0; v < n; ++v)
            for (int u = 0; u < n; ++u) {
                cd expect = 0;
                for (int a = 0; a < s; ++a)
                    for (int b = 0; b < s; ++b)
                        expect += std::polar(1.0, -2 * kPi * (a + b) * o / s) *
                                  f[static_cast<std::size_t>(wrapi(v - b * m, n)) * n + wrapi(u - a * m, n)];
                worst = std::max(worst, std::abs(fs[static_cast<std::size_t>(v) * n + u] - expect));
            }
        CHECK(worst < 1e-2);  // |F| reaches ~600 here; float samples
    }
}

TEST_CASE("lab4.hidden.filter.convolution_random", "[lab04][task:S5][points:2][hidden]") {
    struct Case {
        int w, h, kw, kh;
    };
    const Case cases[] = {{19, 1, 3, 1}, {1, 23, 1, 4}, {6, 5, 6, 5}, {16, 12, 2, 7}, {31, 29, 9, 9}};
    std::uint64_t seed = 100;
    for (const Case& c : cases) {
        INFO(c.w << "x" << c.h << " kernel " << c.kw << "x" << c.kh);
        const ImageF img = random_image(c.w, c.h, ++seed);
        ImageF k = random_image(c.kw, c.kh, ++seed);
        for (float& v : k.storage()) v -= 0.3f;  // negative weights too
        CHECK(max_abs_diff(convolve_dft(img, k), convolve_direct(img, k)) < 1e-4);
    }
}

TEST_CASE("lab4.hidden.filter.box_extreme_sizes", "[lab04][task:S4][points:1][hidden][extreme]") {
    const ImageF tiny = random_image(3, 2, 7);
    CHECK(max_abs_diff(box_filter(tiny, 7), box_direct(tiny, 7)) < 1e-6);  // wraps 2+ times
    const ImageF one(1, 1, 3, 0.25f);
    CHECK(box_filter(one, 5) == one);
    const ImageF row = random_image(29, 1, 8);
    CHECK(max_abs_diff(box_filter(row, 6), box_direct(row, 6)) < 1e-6);
    // The decimated size of a 1xN row, and of a prime size.
    const ImageF d = sample_image(row, 1, SampleMode::decimate);
    CHECK(d == row);
    const ImageF p = sample_image(random_image(13, 11, 9), 4, SampleMode::decimate);
    CHECK(p.width() == 3);   // x = 2, 6, 10
    CHECK(p.height() == 3);  // y = 2, 6, 10
}

TEST_CASE("lab4.hidden.errors", "[lab04][task:S3][points:2][hidden][extreme]") {
    const ImageF img = random_image(8, 6, 3), rgb = random_image(8, 6, 4, 3);
    // Each bad input is a rasterlab::InputError naming the function.
    auto names = [](auto&& call, const char* where) {
        try {
            call();
        } catch (const InputError& e) {
            return e.where() == where;
        }
        return false;
    };
    CHECK(names([&] { dft2d(ImageF()); }, "dft2d"));
    CHECK(names([&] { dft2d(rgb); }, "dft2d"));
    CHECK(names([&] { log_magnitude_centred(img); }, "log_magnitude_centred"));
    CHECK(names([&] { sample_image(img, 0, SampleMode::decimate); }, "sample_image"));
    CHECK(names([&] { sample_image(img, 13, SampleMode::impulse_train); }, "sample_image"));  // 13/2 ≥ 6
    CHECK(names([&] { sample_image(ImageF(), 1, SampleMode::decimate); }, "sample_image"));
    CHECK(names([&] { box_filter(img, 0); }, "box_filter"));
    CHECK(names([&] { box_filter(ImageF(), 3); }, "box_filter"));
    CHECK(names([&] { convolve_dft(img, ImageF(9, 1, 1, 1.0f)); }, "convolve_dft"));
    CHECK(names([&] { convolve_dft(img, ImageF(1, 1, 2, 1.0f)); }, "convolve_dft"));
    CHECK(names([&] { convolve_dft(rgb, ImageF(1, 1, 1, 1.0f)); }, "convolve_dft"));
    CHECK(names([&] { alias_frequency(1.0, 0.0); }, "alias_frequency"));
    CHECK(names([&] { alias_frequency(std::numeric_limits<double>::quiet_NaN(), 1.0); }, "alias_frequency"));
    // The largest step that still fits (12/2 = 6 > 5 is the first that does not).
    CHECK(sample_image(img, 11, SampleMode::decimate).width() == 1);
}

TEST_CASE("lab4.hidden.prefilter.zone_plate_aliased_energy", "[lab04][task:S4][points:1][hidden]") {
    // Split a zone plate into the part below the new Nyquist (1/8 for step 4) and
    // the rest; everything of the rest that survives sampling is aliased energy.
    // Box-filtering first must cut it well below plain point sampling.
    const ImageF zp = zone_plate_ref(128, 128, 0.5);
    const ImageF low = lowpass_ref(zp, 0.125);
    ImageF high = zp;
    for (std::size_t i = 0; i < high.size(); ++i) high.data()[i] -= low.data()[i];
    const double point = ac_energy(sample_image(high, 4, SampleMode::decimate)) /
                         ac_energy(sample_image(zp, 4, SampleMode::decimate));
    const double filtered = ac_energy(sample_image(box_filter(high, 4), 4, SampleMode::decimate)) /
                            ac_energy(sample_image(box_filter(zp, 4), 4, SampleMode::decimate));
    INFO("aliased share: point sampling " << point << ", box 4 then sampling " << filtered);
    CHECK(point > 0.5);
    CHECK(filtered < 0.5 * point);
}
