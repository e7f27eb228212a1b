// Lab4.S1 dft2d and Lab4.S2 log_magnitude_centred. References: a brute-force
// DFT from the definition (sampling_util.hpp), spectra known by analysis
// (sinusoids, constants), and cv::getOptimalDFTSize for the padded sizes.
#include "support/catch.hpp"

#include <opencv2/core.hpp>

#include "rasterlab/image_io.hpp"
#include "sampling_util.hpp"

using namespace lab4test;

namespace {

// Compares a 2-channel spectrum with a brute-force one, bin by bin.
void check_spectrum(const ImageF& got, const ImageF& img, double tol) {
    REQUIRE(got.channels() == 2);
    REQUIRE(got.width() == img.width());
    REQUIRE(got.height() == img.height());
    const std::vector<cd> ref = dft_brute(img);
    double worst = 0;
    for (int v = 0; v < img.height(); ++v)
        for (int u = 0; u < img.width(); ++u) {
            const cd r = ref[static_cast<std::size_t>(v) * img.width() + u];
            worst = std::max(worst, std::abs(cd(got.at(u, v, 0), got.at(u, v, 1)) - r));
        }
    INFO("max |F - F_brute| = " << worst);
    CHECK(worst < tol);
}

// The contract's padding, written independently: mean fill up to (w, h).
ImageF pad_with_mean(const ImageF& img, int w, int h) {
    double mean = 0;
    for (float v : img.storage()) mean += v;
    mean /= static_cast<double>(img.size());
    ImageF out(w, h, 1, static_cast<float>(mean));
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) out.at(x, y) = img.at(x, y);
    return out;
}

}  // namespace

TEST_CASE("lab4.spectrum.dft_vs_bruteforce", "[lab04][task:S1][points:2]") {
    for (auto [w, h] : {std::pair{6, 5}, std::pair{7, 3}, std::pair{8, 8}}) {
        INFO(w << "x" << h);
        const ImageF img = random_image(w, h, static_cast<std::uint64_t>(w * 100 + h));
        const ImageF f = dft2d(img, DftPadding::none);
        check_spectrum(f, img, 1e-4);
        double sum = 0;
        for (float v : img.storage()) sum += v;
        CHECK(f.at(0, 0, 0) == Approx(sum).epsilon(1e-6));  // DC = Σ f
        CHECK(std::abs(f.at(0, 0, 1)) < 1e-5);
    }
}

TEST_CASE("lab4.spectrum.padding_to_optimal_size", "[lab04][task:S1][points:2]") {
    // 7 → 8 and 13 → 15 (products of 2, 3, 5), per OpenCV.
    const ImageF img = random_image(7, 13, 5);
    const ImageF f = dft2d(img, DftPadding::optimal);
    REQUIRE(f.width() == cv::getOptimalDFTSize(7));
    REQUIRE(f.height() == cv::getOptimalDFTSize(13));
    CHECK(f.width() == 8);
    CHECK(f.height() == 15);
    check_spectrum(f, pad_with_mean(img, 8, 15), 1e-4);
    // A size that is already optimal is not padded: the same as no padding.
    const ImageF img2 = random_image(12, 10, 6);
    const ImageF g = dft2d(img2, DftPadding::optimal);
    REQUIRE(g.width() == 12);
    REQUIRE(g.height() == 10);
    check_spectrum(g, img2, 1e-4);
}

TEST_CASE("lab4.spectrum.log_centred", "[lab04][task:S2][points:2]") {
    // By hand on a 5x3 spectrum (odd sizes): bin (u, v) goes to ((u + 2) mod 5, (v + 1) mod 3).
    ImageF s(5, 3, 2, 0.0f);
    s.at(0, 0, 0) = 3;  // |F| = 5 at DC
    s.at(0, 0, 1) = 4;
    s.at(4, 0, 0) = 1;  // bin (−1, 0)
    s.at(1, 2, 1) = 2;  // bin (1, −1), purely imaginary
    const ImageF c = log_magnitude_centred(s);
    REQUIRE(c.channels() == 1);
    REQUIRE(c.width() == 5);
    REQUIRE(c.height() == 3);
    CHECK(c.at(2, 1) == Approx(std::log(6.0)).epsilon(1e-6));
    CHECK(c.at(1, 1) == Approx(std::log(2.0)).epsilon(1e-6));
    CHECK(c.at(3, 0) == Approx(std::log(3.0)).epsilon(1e-6));
    CHECK(c.at(0, 0) == 0.0f);

    // A sinusoid 0.5 + cos(2π(3x/16 + 2y/12)): DC = 0.5·192 = 96, the two peaks F(±3, ±2) = 192/2 = 96.
    const ImageF img = sinusoid(16, 12, 3, 2, 1.0, 0.5);
    const ImageF lm = log_magnitude_centred(dft2d(img));
    const float peak = static_cast<float>(std::log1p(96.0));
    CHECK(lm.at(8, 6) == Approx(peak).epsilon(1e-5));
    CHECK(lm.at(11, 8) == Approx(peak).epsilon(1e-5));
    CHECK(lm.at(5, 4) == Approx(peak).epsilon(1e-5));
    int others = 0;
    for (int y = 0; y < 12; ++y)
        for (int x = 0; x < 16; ++x)
            if (lm.at(x, y) > 1e-3f) ++others;
    CHECK(others == 3);
}

TEST_CASE("lab4.spectrum.constant_image", "[lab04][task:S2][points:1][extreme]") {
    // A constant has all its energy at DC, also when padded (the mean fill keeps it
    // constant): 9x7 pads to 9x8, DC = 0.7·72. log(1 + 0) = 0 elsewhere, never −∞ or NaN.
    const ImageF img(9, 7, 1, 0.7f);
    const ImageF f = dft2d(img, DftPadding::optimal);
    REQUIRE(f.width() == 9);
    REQUIRE(f.height() == 8);
    const ImageF lm = log_magnitude_centred(f);
    REQUIRE(all_finite(lm));
    CHECK(lm.at(4, 4) == Approx(std::log1p(0.7 * 72)).epsilon(1e-5));
    float off = 0;
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 9; ++x)
            if (x != 4 || y != 4) off = std::max(off, lm.at(x, y));
    CHECK(off < 1e-6f);
    // All zeros: exactly zero everywhere.
    const ImageF z = log_magnitude_centred(dft2d(ImageF(4, 6, 1, 0.0f), DftPadding::optimal));
    for (float v : z.storage()) {
        INFO("pixel (" << (&v - z.storage().data()) % 4 << ", " << (&v - z.storage().data()) / 4 << ")");
        CHECK(v == 0.0f);
    }
}

TEST_CASE("lab4.spectrum.tiny_sizes", "[lab04][task:S1][points:1][extreme]") {
    // 1x1: the DFT is the pixel itself.
    const ImageF one(1, 1, 1, 0.3f);
    const ImageF f = dft2d(one, DftPadding::optimal);
    REQUIRE(f.width() == 1);
    REQUIRE(f.height() == 1);
    CHECK(f.at(0, 0, 0) == Approx(0.3f));
    CHECK(f.at(0, 0, 1) == 0.0f);
    CHECK(log_magnitude_centred(f).at(0, 0) == Approx(std::log1p(0.3)).epsilon(1e-6));
    // A row and a column of prime length.
    const ImageF row = random_image(17, 1, 7), col = random_image(1, 11, 8);
    check_spectrum(dft2d(row), row, 1e-4);
    check_spectrum(dft2d(col), col, 1e-4);
    const ImageF rp = dft2d(row, DftPadding::optimal);
    REQUIRE(rp.width() == 18);
    REQUIRE(rp.height() == 1);
    check_spectrum(rp, pad_with_mean(row, 18, 1), 1e-4);
}

TEST_CASE("lab4.spectrum.natural_photo", "[lab04][task:S1][points:1][image]") {
    // The CC0 "camera" photograph (common/assets/LICENSES). A natural image has
    // most of its AC energy at low frequencies: measured from YOUR spectrum, the
    // share above 0.25 cycles/pixel must agree with cv::dft's and be small.
    const ImageF photo = load_camera();
    const ImageF crop_ = crop_ref(photo, 100, 150, 199, 151);  // prime width, 151 prime: pads to 200 x 160
    const ImageF f = dft2d(crop_, DftPadding::optimal);
    REQUIRE(photo.width() == 512);
    REQUIRE(f.width() == 200);
    REQUIRE(f.height() == 160);
    double sum = 0;
    for (float v : crop_.storage()) sum += v;
    CHECK(f.at(0, 0, 0) == Approx(sum / crop_.size() * 200 * 160).epsilon(1e-5));  // DC = mean · W'·H'
    // Energy share above 0.25 cycles/pixel, from the student's full-size spectrum.
    const ImageF g = dft2d(photo);
    double total = 0, high = 0;
    for (int v = 0; v < 512; ++v)
        for (int u = 0; u < 512; ++u) {
            if (u == 0 && v == 0) continue;
            const double e = double(g.at(u, v, 0)) * g.at(u, v, 0) + double(g.at(u, v, 1)) * g.at(u, v, 1);
            const int su = u <= 256 ? u : u - 512, sv = v <= 256 ? v : v - 512;
            total += e;
            if (std::max(std::abs(su), std::abs(sv)) > 128) high += e;
        }
    const double share = high / total, ref = energy_above_ref(photo, 0.25);
    INFO("share of AC energy above 0.25 cycles/px: " << share << " (cv::dft: " << ref << ")");
    CHECK(share == Approx(ref).margin(1e-4));
    CHECK(share < 0.05);
}
