#pragma once
// The choices of the view's menus that rasterlab_render's options accept, in ONE
// list each: the server's --help prints them, GET /info sends them, and the page
// builds its menus from /info (view/page.html), so the three cannot disagree.
// They are the values rasterlab_render's parser takes (apps/scene_shadows.hpp's
// parse_shadows; rasterlab_render --help lists the same); view.cli and
// view.browser check them against rasterlab_render --help. Not a lab file; no lab
// code (the server links none).
#include <string>
#include <string_view>

namespace rasterlab::view {

// --shadows: Lab 8's shadow maps. The first is the renderer's default (hard = pcf1,
// the single-tap compare; pcfN: PCF N x N).
inline constexpr std::string_view kShadowModes[] = {"hard", "none", "pcf1", "pcf3", "pcf5", "pcf7"};

// "hard|none|pcf1|..." (the --help's spelling) or a JSON array.
inline std::string shadow_modes_bar() {
    std::string s;
    for (const std::string_view m : kShadowModes) (s += s.empty() ? "" : "|") += m;
    return s;
}
inline std::string shadow_modes_json() {
    std::string s = "[";
    for (const std::string_view m : kShadowModes) ((s += s.size() > 1 ? ",\"" : "\"") += m) += "\"";
    return s + "]";
}

}  // namespace rasterlab::view
