#pragma once
// Image<T>: a 2D array of pixels with `channels` interleaved channels,
// stored row-major. Row 0 is the BOTTOM row (screen y grows upward, as in the
// notes' viewport); image files store the top row first, so the one flip
// happens in image_io, never elsewhere.
//
// at() is bounds-checked when RASTERLAB_CHECKED is defined (debug and asan
// builds); the checked version throws std::out_of_range.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef NDEBUG
#ifndef RASTERLAB_CHECKED
#define RASTERLAB_CHECKED 1
#endif
#endif

namespace rasterlab {

template <class T>
class Image {
public:
    Image() = default;
    Image(int width, int height, int channels, T fill = T{})
        : width_(width), height_(height), channels_(channels) {
        if (width < 0 || height < 0 || channels < 1)
            throw std::invalid_argument("Image: bad size " + std::to_string(width) + "x" +
                                        std::to_string(height) + "x" + std::to_string(channels));
        data_.assign(static_cast<std::size_t>(width) * height * channels, fill);
    }

    int width() const noexcept { return width_; }
    int height() const noexcept { return height_; }
    int channels() const noexcept { return channels_; }
    bool empty() const noexcept { return data_.empty(); }
    std::size_t size() const noexcept { return data_.size(); }

    // Index of channel c of pixel (x, y) in data().
    std::size_t index(int x, int y, int c = 0) const {
#if RASTERLAB_CHECKED
        if (x < 0 || x >= width_ || y < 0 || y >= height_ || c < 0 || c >= channels_)
            throw std::out_of_range("Image::at(" + std::to_string(x) + ", " + std::to_string(y) +
                                    ", " + std::to_string(c) + ") outside " +
                                    std::to_string(width_) + "x" + std::to_string(height_) + "x" +
                                    std::to_string(channels_));
#endif
        return (static_cast<std::size_t>(y) * width_ + x) * channels_ + c;
    }

    T& at(int x, int y, int c = 0) { return data_[index(x, y, c)]; }
    const T& at(int x, int y, int c = 0) const { return data_[index(x, y, c)]; }

    // Pointer to the first channel of pixel (x, y); unchecked, for hot loops.
    T* pixel(int x, int y) noexcept {
        return data_.data() + (static_cast<std::size_t>(y) * width_ + x) * channels_;
    }
    const T* pixel(int x, int y) const noexcept {
        return data_.data() + (static_cast<std::size_t>(y) * width_ + x) * channels_;
    }

    T* data() noexcept { return data_.data(); }
    const T* data() const noexcept { return data_.data(); }
    std::vector<T>& storage() noexcept { return data_; }
    const std::vector<T>& storage() const noexcept { return data_; }

    void fill(T v) { data_.assign(data_.size(), v); }

    bool operator==(const Image& o) const = default;

private:
    int width_ = 0, height_ = 0, channels_ = 0;
    std::vector<T> data_;
};

using ImageF = Image<float>;
using Image8 = Image<std::uint8_t>;
using Image16 = Image<std::uint16_t>;

}  // namespace rasterlab
