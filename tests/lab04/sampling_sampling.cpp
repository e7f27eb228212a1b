// Lab4.S3 sample_image and Lab4.S6 alias_frequency, and the figures built on
// them: sampling repeats the spectrum, the wagon wheel, moiré, jaggies.
// References: the sampling identity F_s(u) = Σ_a e^{−2πi·a·o/s} F(u − a·W/s)
// (derived in the handout) evaluated with a brute-force DFT; aliases by hand.
#include "support/catch.hpp"

#include "rasterlab/error.hpp"
#include "sampling_util.hpp"

using namespace lab4test;

TEST_CASE("lab4.sampling.positions", "[lab04][task:S3][points:1]") {
    ImageF img(7, 5, 2);
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 7; ++x) {
            img.at(x, y, 0) = static_cast<float>(x + 10 * y);
            img.at(x, y, 1) = -1.0f;
        }
    // step 2: sample points x = 1, 3, 5 and y = 1, 3.
    const ImageF d2 = sample_image(img, 2, SampleMode::decimate);
    REQUIRE(d2.width() == 3);
    REQUIRE(d2.height() == 2);
    REQUIRE(d2.channels() == 2);
    CHECK(d2.at(0, 0, 0) == 11.0f);
    CHECK(d2.at(2, 1, 0) == 35.0f);
    CHECK(d2.at(1, 1, 1) == -1.0f);
    // step 3: x = 1, 4 and y = 1, 4.
    const ImageF d3 = sample_image(img, 3, SampleMode::decimate);
    REQUIRE(d3.width() == 2);
    REQUIRE(d3.height() == 2);
    CHECK(d3.at(1, 1, 0) == 44.0f);
    // The impulse train: step² times the sample, 0 between.
    const ImageF t2 = sample_image(img, 2, SampleMode::impulse_train);
    REQUIRE(t2.width() == 7);
    REQUIRE(t2.height() == 5);
    CHECK(t2.at(1, 1, 0) == 44.0f);
    CHECK(t2.at(3, 3, 0) == 4.0f * 33.0f);
    CHECK(t2.at(0, 0, 0) == 0.0f);
    CHECK(t2.at(2, 1, 0) == 0.0f);
    CHECK(t2.at(1, 2, 1) == 0.0f);
    // step 1 changes nothing.
    CHECK(sample_image(img, 1, SampleMode::decimate) == img);
    CHECK(sample_image(img, 1, SampleMode::impulse_train) == img);
}

TEST_CASE("lab4.sampling.repeats_the_spectrum", "[lab04][task:S3][points:3]") {
    // The identity on a random 12x12 image sampled every 3 pixels (offset o = 1).
    const int n = 12, s = 3, m = n / s, o = s / 2;
    const ImageF img = random_image(n, n, 11);
    const std::vector<cd> f = dft_brute(img);
    const std::vector<cd> fs = dft_brute(sample_image(img, s, SampleMode::impulse_train));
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
    INFO("max deviation from the sum of shifted copies: " << worst);
    CHECK(worst < 1e-3);

    // A band-limited signal (bins |u| ≤ 6 of 96). Dense sampling (s = 4): copies every
    // 24 bins, apart — the band is the original spectrum, bins 7..17 are empty.
    // Sparse sampling (s = 12): copies every 8 bins overlap the band — frequencies mix.
    ImageF sig(96, 1, 1, 0.0f);
    for (int x = 0; x < 96; ++x)
        for (int k = 1; k <= 6; ++k)
            sig.at(x, 0) += static_cast<float>(std::cos(2 * kPi * k * x / 96.0 + 0.3 * k) / k);
    const ImageF dense = sample_image(sig, 4, SampleMode::impulse_train);
    const ImageF sparse = sample_image(sig, 12, SampleMode::impulse_train);
    double band_dense = 0, gap_dense = 0, band_sparse = 0;
    for (int u = 0; u <= 17; ++u) {
        const cd orig = dft_bin(sig, u, 0);
        if (u <= 6) {
            band_dense = std::max(band_dense, std::abs(dft_bin(dense, u, 0) - orig));
            band_sparse = std::max(band_sparse, std::abs(dft_bin(sparse, u, 0) - orig));
        } else {
            gap_dense = std::max(gap_dense, std::abs(dft_bin(dense, u, 0)));
        }
    }
    INFO("dense: band error " << band_dense << ", gap " << gap_dense << "; sparse: band error " << band_sparse);
    CHECK(band_dense < 1e-3);
    CHECK(gap_dense < 1e-3);
    CHECK(band_sparse > 5.0);  // the copies land inside the band (|F| there is ~8..48)
}

TEST_CASE("lab4.alias.frequency", "[lab04][task:S6][points:1]") {
    CHECK(alias_frequency(0.3, 1.0) == Approx(0.3));
    CHECK(alias_frequency(0.7, 1.0) == Approx(-0.3));
    CHECK(alias_frequency(1.0, 1.0) == Approx(0.0).margin(1e-12));   // a sample per period: looks still
    CHECK(alias_frequency(0.5, 1.0) == Approx(-0.5));                 // [−fs/2, fs/2)
    CHECK(alias_frequency(-0.5, 1.0) == Approx(-0.5));
    CHECK(alias_frequency(-2.3, 1.0) == Approx(-0.3));
    CHECK(alias_frequency(23.2, 24.0) == Approx(-0.8));
    CHECK(alias_frequency(48.0, 24.0) == Approx(0.0).margin(1e-12));
    CHECK(alias_frequency(1e-3, 1e3) == Approx(1e-3));
}

TEST_CASE("lab4.alias.wagon_wheel", "[lab04][task:S6][points:2]") {
    // 8 spokes at 24 frames per second. The spoke pattern repeats 8 times a turn,
    // so the frames sample a signal of 8·rate Hz at 24 Hz; its alias, divided by
    // 8, is the rotation we see. 2.9 turns/s → 23.2 Hz → alias −0.8 Hz → −0.1 turn/s
    // (倒着转的轮子); 3 turns/s → 24 Hz → looks still; 1 turn/s → 8 Hz < 12 Hz: true.
    const int spokes = 8;
    const double fps = 24;
    for (auto [rate, seen] : {std::pair{2.9, -0.1}, std::pair{3.0, 0.0}, std::pair{1.0, 1.0}, std::pair{3.25, 0.25}}) {
        INFO("true rate " << rate << " turns/s");
        const double predicted = alias_frequency(rate * spokes, fps) / spokes;
        CHECK(predicted == Approx(seen).margin(1e-9));
        std::vector<ImageF> frames;
        for (int i = 0; i < 6; ++i) frames.push_back(wheel_ref(64, spokes, 2 * kPi * rate * i / fps));
        const double measured = rotation_rate_ref(frames, spokes, fps);
        INFO("measured from the frames: " << measured);
        CHECK(measured == Approx(predicted).margin(2e-3));
    }
}

TEST_CASE("lab4.alias.moire", "[lab04][task:S6][points:2]") {
    // A fine grating of 0.45 cycles/pixel (bin 108 of 240), kept every 2nd pixel:
    // 0.9 cycles per sample, whose alias is −0.1: a coarse moiré of period 10 samples
    // (bin 12 of 120). Every 3rd pixel: 1.35 → 0.35 cycles per sample (bin 28 of 80).
    const ImageF grating = sinusoid(240, 4, 108, 0);
    for (auto [step, bin] : {std::pair{2, 12}, std::pair{3, 28}}) {
        INFO("step " << step);
        const ImageF d = sample_image(grating, step, SampleMode::decimate);
        REQUIRE(d.height() == (step == 2 ? 2 : 1));  // ceil((4 − step/2) / step)
        const double predicted = std::abs(alias_frequency(0.45 * step, 1.0));
        CHECK(predicted * d.width() == Approx(bin));
        int best = 0;
        double best_mag = -1;
        for (int u = 1; u <= d.width() / 2; ++u) {
            const double mag = std::abs(dft_bin(d, u, 0));
            if (mag > best_mag) best_mag = mag, best = u;
        }
        CHECK(best == bin);
    }
}

TEST_CASE("lab4.errata.moire_is_undersampling", "[lab04][task:S3][points:0]") {
    // The notes (Sampling Artifacts): "Moire Patterns(摩尔纹) - understanding images";
    // meant: UNDERSAMPLING images. A moiré is the alias of a pattern sampled below
    // twice its frequency; the same pattern sampled densely enough shows none.
    // Expected values by analysis (the strongest DFT bin of each sampled row):
    //  * 0.45 cycles/px (bin 108 of 240) kept at every pixel: 0.45 < ½, the true
    //    frequency, bin 108 — no moiré;
    //  * the same kept every 2nd pixel: 0.9 cycles per sample > ½, alias −0.1:
    //    bin 12 of 120 — a coarse moiré of period 10 samples;
    //  * a 0.2 cycles/px grating (bin 48 of 240) kept every 2nd pixel: 0.4 < ½,
    //    bin 48 of 120 — sparse, but not too sparse for it: no moiré.
    struct Case {
        const char* name;
        int bin_in, step, bin_out;
    };
    const Case cases[] = {{"0.45 cycles/px, every pixel", 108, 1, 108},
                          {"0.45 cycles/px, every 2nd pixel (undersampled)", 108, 2, 12},
                          {"0.2 cycles/px, every 2nd pixel", 48, 2, 48}};
    for (const Case& c : cases) {
        INFO(c.name);
        const ImageF d = sample_image(sinusoid(240, 4, c.bin_in, 0), c.step, SampleMode::decimate);
        int best = 0;
        double best_mag = -1;
        for (int u = 1; u <= d.width() / 2; ++u) {
            const double mag = std::abs(dft_bin(d, u, 0));
            if (mag > best_mag) best_mag = mag, best = u;
        }
        CHECK(best == c.bin_out);
        // Below ½ cycle per sample the peak is the grating's own frequency.
        const double per_sample = c.bin_in / 240.0 * c.step;
        CHECK((best == c.bin_in) == (per_sample < 0.5));  // the output row has 240/step samples: bin = cycles/px · 240
    }
}

TEST_CASE("lab4.sampling.jaggies", "[lab04][task:S3][points:1]") {
    // An edge y < 0.37x + 3.1 (in output pixels), drawn on an 8x finer grid, then
    // brought to 24x16 pixels. Point sampling keeps one fine sample per pixel: only
    // 0 or 1, a staircase (锯齿). Box-filtering first gives each pixel the share
    // of its 64 fine samples that is inside: the edge pixels get grey.
    const int f = 8, w = 24, h = 16;
    ImageF fine(w * f, h * f, 1);
    auto inside = [](double x, double y) { return y < 0.37 * x + 3.1; };
    for (int y = 0; y < h * f; ++y)
        for (int x = 0; x < w * f; ++x) fine.at(x, y) = inside((x + 0.5) / f, (y + 0.5) / f) ? 1.0f : 0.0f;
    const ImageF point = sample_image(fine, f, SampleMode::decimate);
    const ImageF smooth = sample_image(box_filter(fine, f), f, SampleMode::decimate);
    REQUIRE(point.width() == w);
    REQUIRE(point.height() == h);
    REQUIRE(smooth.width() == w);
    int grey = 0, wrong_point = 0;
    double worst = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float want_point = inside((x * f + f / 2 + 0.5) / f, (y * f + f / 2 + 0.5) / f) ? 1.0f : 0.0f;
            wrong_point += point.at(x, y) != want_point;
            int in = 0;
            for (int j = 0; j < f; ++j)
                for (int i = 0; i < f; ++i) in += fine.at(x * f + i, y * f + j) > 0.5f;
            worst = std::max(worst, std::abs(smooth.at(x, y) - in / 64.0));
            grey += in > 0 && in < 64;
        }
    CHECK(wrong_point == 0);
    CHECK(worst < 1e-5);
    CHECK(grey >= w);  // the edge crosses every column
}
