#pragma once
// Command-line option helpers shared by the programs in labs/apps.
// A bad option is an OptionError whose message names the option and the reason;
// the programs print it as one line and exit 2.
#include <charconv>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace rasterlab {

struct OptionError {
    std::string message;  // empty: print the usage text (e.g. for --help)
};

// The integer value `text` of option `opt`, which must lie in [lo, hi].
inline int parse_int_option(std::string_view opt, std::string_view text, int lo, int hi) {
    int v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size())
        throw OptionError{fmt::format("{}: '{}' is not an integer", opt, text)};
    if (v < lo || v > hi) throw OptionError{fmt::format("{}: {} is outside {}..{}", opt, v, lo, hi)};
    return v;
}

}  // namespace rasterlab
