#pragma once
// How values cross between a test program and its lab server (README.md here).
//
// Wire<T>::put writes a T into a Writer; Wire<T>::get reads one back from a Reader.
// Both processes are built from the same headers in the same tree, so numbers go as
// their bytes. What the test program reads comes from the process running student
// code and is checked: a length that runs past the message, a bool that is neither
// 0 nor 1, an image whose size does not match its pixels is a ProtocolError (the
// test fails), never undefined behaviour in the process that decides the verdict.
//
// Shipped: arithmetic types, enums, glm vectors, matrices and quaternions,
// std::array, std::vector, std::span (read back as a vector), std::optional,
// std::string, std::filesystem::path, rasterlab::Image, and every class type
// listed by RASTERLAB_REMOTE_FIELDS(type, field...) (generate.py writes those lists
// from the headers: all public fields, in order; a structured binding checks that
// none is missing).
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "rasterlab/image.hpp"

namespace rasterlab::remote {

// A message that does not decode: the test that received it fails with this.
class ProtocolError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class Writer {
public:
    void bytes(const void* p, std::size_t n) {
        const auto* b = static_cast<const std::byte*>(p);
        buf_.insert(buf_.end(), b, b + n);
    }
    template <class T>
    void raw(const T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        bytes(&v, sizeof v);
    }
    void count(std::size_t n) {
        if (n > UINT32_MAX) throw ProtocolError("a value too large to send (" + std::to_string(n) + " elements)");
        raw(static_cast<std::uint32_t>(n));
    }
    template <class... T>
    void put_all(const T&... v);
    std::vector<std::byte>& buffer() { return buf_; }

private:
    std::vector<std::byte> buf_;
};

class Reader {
public:
    Reader(const std::byte* p, std::size_t n) : p_(p), end_(p + n) {}
    std::size_t left() const { return static_cast<std::size_t>(end_ - p_); }
    void bytes(void* out, std::size_t n) {
        if (n > left()) throw ProtocolError("a message ends in the middle of a value");
        if (n) std::memcpy(out, p_, n);
        p_ += n;
    }
    template <class T>
    T raw() {
        static_assert(std::is_trivially_copyable_v<T>);
        T v;
        bytes(&v, sizeof v);
        return v;
    }
    // An element count, no larger than the bytes left (each element takes at least one).
    std::size_t count(std::size_t element_bytes = 1) {
        const auto n = raw<std::uint32_t>();
        if (static_cast<std::size_t>(n) * (element_bytes ? element_bytes : 1) > left())
            throw ProtocolError("a message gives " + std::to_string(n) + " elements, more than it holds");
        return n;
    }
    template <class... T>
    void get_all(T&... v);
    void expect_end() const {
        if (left()) throw ProtocolError("a message has " + std::to_string(left()) + " bytes after its last value");
    }

private:
    const std::byte* p_;
    const std::byte* end_;
};

template <class T, class = void>
struct Wire;  // no Wire<T>: T cannot be shipped (see the list above)

template <class T>
void put(Writer& w, const T& v) {
    Wire<T>::put(w, v);
}
template <class T>
void get(Reader& r, T& v) {
    Wire<T>::get(r, v);
}
template <class... T>
void Writer::put_all(const T&... v) {
    (put(*this, v), ...);
}
template <class... T>
void Reader::get_all(T&... v) {
    (get(*this, v), ...);
}

template <>
struct Wire<bool> {
    static void put(Writer& w, bool v) { w.raw(static_cast<std::uint8_t>(v ? 1 : 0)); }
    static void get(Reader& r, bool& v) {
        const auto b = r.raw<std::uint8_t>();
        if (b > 1) throw ProtocolError("a bool that is neither true nor false (" + std::to_string(b) + ")");
        v = b == 1;
    }
};

template <class T>
struct Wire<T, std::enable_if_t<(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) || std::is_enum_v<T>>> {
    static void put(Writer& w, const T& v) { w.raw(v); }
    static void get(Reader& r, T& v) { v = r.raw<T>(); }
};

template <glm::length_t L, class T, glm::qualifier Q>
struct Wire<glm::vec<L, T, Q>> {
    static void put(Writer& w, const glm::vec<L, T, Q>& v) {
        for (glm::length_t i = 0; i < L; ++i) remote::put(w, v[i]);
    }
    static void get(Reader& r, glm::vec<L, T, Q>& v) {
        for (glm::length_t i = 0; i < L; ++i) remote::get(r, v[i]);
    }
};

template <glm::length_t C, glm::length_t R, class T, glm::qualifier Q>
struct Wire<glm::mat<C, R, T, Q>> {
    static void put(Writer& w, const glm::mat<C, R, T, Q>& m) {
        for (glm::length_t c = 0; c < C; ++c) remote::put(w, m[c]);
    }
    static void get(Reader& r, glm::mat<C, R, T, Q>& m) {
        for (glm::length_t c = 0; c < C; ++c) remote::get(r, m[c]);
    }
};

template <class T, glm::qualifier Q>
struct Wire<glm::qua<T, Q>> {
    static void put(Writer& w, const glm::qua<T, Q>& q) { w.put_all(q.w, q.x, q.y, q.z); }
    static void get(Reader& r, glm::qua<T, Q>& q) { r.get_all(q.w, q.x, q.y, q.z); }
};

template <class T, std::size_t N>
struct Wire<std::array<T, N>> {
    static void put(Writer& w, const std::array<T, N>& a) {
        for (const auto& v : a) remote::put(w, v);
    }
    static void get(Reader& r, std::array<T, N>& a) {
        for (auto& v : a) remote::get(r, v);
    }
};

// The fewest bytes one T takes on the wire (a bound on what a count may claim).
template <class T>
constexpr std::size_t min_bytes() {
    if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) return sizeof(T);  // (a bool: 1 byte)
    else return 1;
}

template <class T, class A>
struct Wire<std::vector<T, A>> {
    static void put(Writer& w, const std::vector<T, A>& v) {
        w.count(v.size());
        for (const auto& e : v) remote::put(w, e);
    }
    static void get(Reader& r, std::vector<T, A>& v) {
        v.assign(r.count(min_bytes<T>()), T{});
        for (auto& e : v) remote::get(r, e);
    }
};

// Sent from the test program only (an argument); the lab server reads a vector.
template <class T, std::size_t E>
struct Wire<std::span<T, E>> {
    static void put(Writer& w, std::span<T, E> s) {
        w.count(s.size());
        for (const auto& e : s) remote::put(w, e);
    }
};

template <class T>
struct Wire<std::optional<T>> {
    static void put(Writer& w, const std::optional<T>& o) {
        remote::put(w, o.has_value());
        if (o) remote::put(w, *o);
    }
    static void get(Reader& r, std::optional<T>& o) {
        bool has = false;
        remote::get(r, has);
        o.reset();
        if (has) remote::get(r, o.emplace());
    }
};

template <>
struct Wire<std::string> {
    static void put(Writer& w, const std::string& s) {
        w.count(s.size());
        w.bytes(s.data(), s.size());
    }
    static void get(Reader& r, std::string& s) {
        s.assign(r.count(), '\0');
        r.bytes(s.data(), s.size());
    }
};

template <>
struct Wire<std::filesystem::path> {
    static void put(Writer& w, const std::filesystem::path& p) { remote::put(w, p.string()); }
    static void get(Reader& r, std::filesystem::path& p) {
        std::string s;
        remote::get(r, s);
        p = s;
    }
};

template <class T>
struct Wire<rasterlab::Image<T>> {
    static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>);
    static void put(Writer& w, const rasterlab::Image<T>& img) {
        w.put_all(img.width(), img.height(), img.channels());
        w.bytes(img.storage().data(), img.storage().size() * sizeof(T));
    }
    static void get(Reader& r, rasterlab::Image<T>& img) {
        int width = 0, height = 0, channels = 0;
        r.get_all(width, height, channels);
        if (width == 0 && height == 0 && channels == 0) {  // a default-constructed image
            img = rasterlab::Image<T>();
            return;
        }
        if (width < 0 || height < 0 || channels < 1 ||
            static_cast<double>(width) * height * channels * sizeof(T) > static_cast<double>(r.left()))
            throw ProtocolError("an image of " + std::to_string(width) + "x" + std::to_string(height) + "x" +
                                std::to_string(channels) + " that the message does not hold");
        img = rasterlab::Image<T>(width, height, channels);
        r.bytes(img.storage().data(), img.storage().size() * sizeof(T));
    }
};

}  // namespace rasterlab::remote

// Ships a class type as its fields, in declaration order (all of them: the structured
// binding does not compile if one is left out). Used at global scope (calls/labNN.inc).
#define RASTERLAB_REMOTE_FIELDS(TYPE, ...)                                \
    template <>                                                          \
    struct rasterlab::remote::Wire<TYPE> {                               \
        static void put(Writer& wire_out_, const TYPE& value_) {         \
            const auto& [__VA_ARGS__] = value_;                          \
            wire_out_.put_all(__VA_ARGS__);                              \
        }                                                                \
        static void get(Reader& wire_in_, TYPE& value_) {                \
            auto& [__VA_ARGS__] = value_;                                \
            wire_in_.get_all(__VA_ARGS__);                               \
        }                                                                \
    };
