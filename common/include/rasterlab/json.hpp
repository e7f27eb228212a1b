#pragma once
// JSON text for the programs that write it (rasterlab_render --plan-json,
// rasterlab_view's wire and answers). Writing only: nothing here parses JSON.
#include <string>
#include <string_view>

namespace rasterlab {

// A JSON string literal of `s`, quotes included, with the escapes JSON needs
// (", \, and every control character; other bytes, UTF-8 included, as they are).
std::string json_string(std::string_view s);

}  // namespace rasterlab
