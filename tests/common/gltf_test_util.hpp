#pragma once
// Helpers for the glTF tests: fixture paths, files written to scratch, and a
// tiny builder of one-mesh glTF files whose every field a test can spoil.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/catch.hpp"

#include "rasterlab/error.hpp"
#include "rasterlab/gltf.hpp"
#include "support/support.hpp"

namespace gltf_test {

inline std::filesystem::path fixture(const std::string& name) {
    return std::filesystem::path(RASTERLAB_TESTS_DIR) / "common" / "fixtures" / name;
}

inline std::filesystem::path scratch(const std::string& name) { return rasterlab::scratch_dir("gltf") / name; }

inline std::filesystem::path write_file(const std::string& name, const std::string& bytes) {
    const std::filesystem::path p = scratch(name);
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
}

inline std::string read_bytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

inline std::string base64(const std::string& in) {
    static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        const unsigned v = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8 | (unsigned char)in[i + 2];
        out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], t[v & 63]};
    }
    if (i + 1 == in.size()) {
        const unsigned v = (unsigned char)in[i] << 16;
        out += {t[v >> 18], t[(v >> 12) & 63], '=', '='};
    } else if (i + 2 == in.size()) {
        const unsigned v = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8;
        out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], '='};
    }
    return out;
}

template <class T>
void append(std::string& bytes, T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    bytes.append(b, sizeof(T));
}

// One mesh "M" with one primitive; 8 vertices of a unit cube by default and
// 12 triangles' worth of indices. Fields are spliced into the JSON verbatim.
struct MiniGltf {
    std::vector<float> positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
    std::vector<std::uint32_t> indices = {0, 2, 1, 0, 3, 2};
    bool indexed = true;
    int index_ctype = 5125;          // UNSIGNED_INT; 5121/5123 pack narrower, 5126 writes float bits
    std::string mesh_name = "M";
    int mode = 4;
    std::string position_type = "VEC3";
    int position_ctype = 5126;
    long long position_count = -1;   // -1: the real count
    long long position_offset = 0;   // accessor byteOffset
    std::string attributes;          // "" = {"POSITION":0}
    std::string primitive_extra;     // e.g. ,"material":3
    std::string accessor0_extra;     // e.g. ,"sparse":{...}
    std::string extra_accessors;     // appended to the accessors array: ,{...}
    std::string top_extra;           // top-level members: ,"extensionsRequired":[...]
    std::string nodes = R"([{"mesh":0}])";
    std::string scenes = R"([{"nodes":[0]}])";

    std::string json() const {
        std::string pos_bytes, idx_bytes;
        for (float f : positions) append(pos_bytes, f);
        for (std::uint32_t k : indices) {
            if (index_ctype == 5121) append(idx_bytes, static_cast<std::uint8_t>(k));
            else if (index_ctype == 5123) append(idx_bytes, static_cast<std::uint16_t>(k));
            else if (index_ctype == 5126) append(idx_bytes, static_cast<float>(k));
            else append(idx_bytes, k);
        }
        while (idx_bytes.size() % 4) idx_bytes += '\0';
        const std::string buf = pos_bytes + idx_bytes;
        const long long count = position_count >= 0 ? position_count : static_cast<long long>(positions.size() / 3);
        std::string j = R"({"asset":{"version":"2.0"})";
        j += top_extra;
        j += R"(,"buffers":[{"byteLength":)" + std::to_string(buf.size()) +
             R"(,"uri":"data:application/octet-stream;base64,)" + base64(buf) + R"("}])";
        j += R"(,"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":)" + std::to_string(pos_bytes.size()) + "}";
        j += R"(,{"buffer":0,"byteOffset":)" + std::to_string(pos_bytes.size()) +
             R"(,"byteLength":)" + std::to_string(idx_bytes.size()) + "}]";
        j += R"(,"accessors":[{"bufferView":0,"byteOffset":)" + std::to_string(position_offset) +
             R"(,"componentType":)" + std::to_string(position_ctype) + R"(,"count":)" + std::to_string(count) +
             R"(,"type":")" + position_type + R"(")" + accessor0_extra + "}";
        j += R"(,{"bufferView":1,"componentType":)" + std::to_string(index_ctype) + R"(,"count":)" +
             std::to_string(indices.size()) + R"(,"type":"SCALAR"})" + extra_accessors + "]";
        j += R"(,"meshes":[{"name":")" + mesh_name + R"(","primitives":[{"attributes":)" +
             (attributes.empty() ? std::string(R"({"POSITION":0})") : attributes) +
             (indexed ? R"(,"indices":1)" : "") + R"(,"mode":)" + std::to_string(mode) + primitive_extra + "}]}]";
        j += R"(,"nodes":)" + nodes + R"(,"scenes":)" + scenes + R"(,"scene":0})";
        return j;
    }

    std::filesystem::path write(const std::string& name) const { return write_file(name, json()); }
};

// The reason of the InputError that loading `path` throws ("" when none is thrown).
// Also checks the error names the file.
inline std::string load_error(const std::filesystem::path& path) {
    try {
        (void)rasterlab::load_gltf(path);
    } catch (const rasterlab::InputError& e) {
        CHECK(e.where() == path.string());
        CHECK(std::string(e.what()) == path.string() + ": " + e.reason());
        CHECK_FALSE(e.reason().empty());
        CHECK(e.reason().find('\n') == std::string::npos);
        return e.reason();
    }
    return "";
}

}  // namespace gltf_test
