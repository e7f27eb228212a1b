#pragma once
// Lab 7's method table: every texture filter, once (read it; you do not edit it).
// The figures, the study, the tests and (later) rasterlab_render --filter walk
// this list, so a filter added here is measured everywhere.
//
//   name         task      prepared structure        per lookup
//   nearest      T3        —                         1 texel, level 0
//   bilinear     T4        —                         4 texels, level 0
//   bicubic      T5        —                         16 texels, level 0 (Catmull-Rom)
//   mip-nearest  T8        mip chain (T6), +1/3      4 texels of the nearest level, λ from T7b
//   trilinear    T9        mip chain (T6), +1/3      8 texels of two levels
//   ripmap       T11       ripmap (T10), +3×         16 texels of four levels
//   sat          T13       summed-area table (T12)   16 table values, 8 bytes/channel/texel
//   ewa          T14       mip chain (T6), +1/3      ≤ kEwaMaxTaps texels of one level
//
// FilteredTexture builds only what its filter uses (no mip chain for bilinear,
// no table for trilinear), so a render plan can say what it left out.
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include "07_textures/anisotropic.hpp"
#include "rasterlab/error.hpp"

namespace rasterlab::lab7 {

enum class FilterKind { nearest, bilinear, bicubic, mip_nearest, trilinear, ripmap, sat, ewa };
enum class Prepared { none, mipmap, ripmap, sat };

struct FilterMethod {
    std::string_view name;
    FilterKind kind = FilterKind::bilinear;
    Prepared prepared = Prepared::none;
    bool uses_derivatives = false;  // needs d(uv)/dx, d(uv)/dy per pixel
    std::string_view summary;
};

inline constexpr FilterMethod kFilters[] = {
    {"nearest", FilterKind::nearest, Prepared::none, false, "nearest texel of level 0"},
    {"bilinear", FilterKind::bilinear, Prepared::none, false, "bilinear (4 texels) at level 0"},
    {"bicubic", FilterKind::bicubic, Prepared::none, false, "Catmull-Rom bicubic (16 texels) at level 0"},
    {"mip-nearest", FilterKind::mip_nearest, Prepared::mipmap, true, "bilinear in the nearest mip level"},
    {"trilinear", FilterKind::trilinear, Prepared::mipmap, true, "bilinear in two mip levels, blended"},
    {"ripmap", FilterKind::ripmap, Prepared::ripmap, true, "ripmap: per-axis level, 4 levels blended"},
    {"sat", FilterKind::sat, Prepared::sat, true, "summed-area table: exact axis-aligned box average"},
    {"ewa", FilterKind::ewa, Prepared::mipmap, true, "Heckbert's EWA (Gaussian over the footprint ellipse)"},
};

inline std::span<const FilterMethod> filters() { return kFilters; }

// The filter called `name`, or an InputError naming `where` that lists the known names.
inline const FilterMethod& find_filter(std::string_view name, const std::string& where = "--filter") {
    std::string known;
    for (const FilterMethod& f : kFilters) {
        if (f.name == name) return f;
        known += (known.empty() ? "" : "|") + std::string(f.name);
    }
    throw InputError(where, fmt::format("'{}' is not a texture filter (known: {})", name, known));
}

// A texture prepared for one filter. Holds level 0 and only the structure the
// filter needs (Prepared). sample() never returns NaN (the T2 rules).
class FilteredTexture {
public:
    FilteredTexture() = default;
    FilteredTexture(ImageF level0, const FilterMethod& method, WrapMode wrap = {})
        : method_(&method), wrap_(wrap) {
        switch (method.prepared) {
            case Prepared::mipmap: chain_ = build_mipmap(level0); break;
            case Prepared::ripmap: rip_ = build_ripmap(level0); break;
            case Prepared::sat: sat_ = build_sat(level0); break;
            case Prepared::none: break;
        }
        // A mip chain and a ripmap hold level 0 themselves.
        if (method.prepared == Prepared::none || method.prepared == Prepared::sat) level0_ = std::move(level0);
    }

    const FilterMethod& method() const { return *method_; }
    WrapMode wrap() const noexcept { return wrap_; }
    const ImageF& level0() const {
        if (method_->prepared == Prepared::mipmap) return chain_.levels[0];
        if (method_->prepared == Prepared::ripmap) return rip_.levels[0];
        return level0_;
    }
    const MipChain& chain() const noexcept { return chain_; }
    const Ripmap& ripmap() const noexcept { return rip_; }
    const SummedAreaTable& sat() const noexcept { return sat_; }

    // Bytes held: texels (float RGBA) of every level, or the table.
    std::size_t bytes() const noexcept {
        const std::size_t texel = 4 * sizeof(float);
        switch (method_ ? method_->prepared : Prepared::none) {
            case Prepared::mipmap: return chain_.texels() * texel;
            case Prepared::ripmap: return rip_.texels() * texel;
            case Prepared::sat: return level0_.size() * sizeof(float) + sat_.sum.size() * sizeof(double);
            default: return level0_.size() * sizeof(float);
        }
    }

    Texel sample(glm::dvec2 uv, const UvDerivatives& d) const {
        switch (method_->kind) {
            case FilterKind::nearest: return sample_nearest(level0_, uv, wrap_);
            case FilterKind::bilinear: return sample_bilinear(level0_, uv, wrap_);
            case FilterKind::bicubic: return sample_bicubic(level0_, uv, wrap_);
            case FilterKind::mip_nearest:
                return sample_mip_nearest(chain_, uv, mip_level(d, chain_.levels[0].width(), chain_.levels[0].height()),
                                          wrap_);
            case FilterKind::trilinear:
                return sample_trilinear(chain_, uv, mip_level(d, chain_.levels[0].width(), chain_.levels[0].height()),
                                        wrap_);
            case FilterKind::ripmap: return sample_ripmap(rip_, uv, d, wrap_);
            case FilterKind::sat: return sample_sat(sat_, uv, d, wrap_);
            case FilterKind::ewa: return sample_ewa(chain_, uv, d, wrap_);
        }
        return Texel(0.0f);
    }

private:
    const FilterMethod* method_ = &kFilters[1];
    WrapMode wrap_{};
    ImageF level0_;
    MipChain chain_;
    Ripmap rip_;
    SummedAreaTable sat_;
};

}  // namespace rasterlab::lab7
