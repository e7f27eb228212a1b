#pragma once
// The test program's side of a call into the lab server (README.md here).
//
// Call<R(P...)>::run(id, args...) sends the function's id and its arguments, waits
// for the reply, and returns the result; a parameter that is a non-const reference
// (an out or in-out parameter, such as lab 3's TriangleSetup&) is written back. An
// exception the student's code threw comes back as the same standard or rasterlab
// type with its message, so a test's REQUIRE_THROWS_AS and THROWS_WITH see it as
// they would in one process. The stubs (stubs.cpp) are the only users.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "remote/wire.hpp"

namespace rasterlab::remote {

// The environment variable that holds the socket's descriptor number in a test.
inline constexpr const char* kFdVariable = "RASTERLAB_REMOTE_FD";
inline constexpr std::uint32_t kMaxMessage = 1u << 30;  // bytes

enum class Status : std::uint8_t { ok = 0, threw = 1, no_such_function = 2 };

// What the student's code threw, by the most derived type the server recognised.
enum class Thrown : std::uint8_t {
    not_implemented, input_error, error, invalid_argument, domain_error, length_error, out_of_range,
    logic_error, range_error, overflow_error, underflow_error, runtime_error, bad_alloc, other, not_std
};

// The lab server ended, never answered, or answered something that does not decode.
class LabProcessError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The function's name in a message: "lab1::rotate_z" for the id "rasterlab::lab1::rotate_z(double)".
std::string display_name(const char* id);

// Sends one request (the id and the arguments) and returns the reply's values: after
// an ok status. Throws what the student's code threw, or LabProcessError.
std::vector<std::byte> exchange(const char* id, const std::vector<std::byte>& request);

template <class P>
inline constexpr bool is_out_parameter =
    std::is_lvalue_reference_v<P> && !std::is_const_v<std::remove_reference_t<P>>;

template <class Sig>
struct Call;

template <class R, class... P>
struct Call<R(P...)> {
    static R run(const char* id, P... args) {
        Writer w;
        put(w, std::string(id));
        (put(w, static_cast<const std::remove_cvref_t<P>&>(args)), ...);
        const std::vector<std::byte> reply = remote::exchange(id, w.buffer());
        Reader r(reply.data(), reply.size());
        try {
            if constexpr (std::is_void_v<R>) {
                (read_back<P>(r, args), ...);
                r.expect_end();
            } else {
                R result{};
                get(r, result);
                (read_back<P>(r, args), ...);
                r.expect_end();
                return result;
            }
        } catch (const ProtocolError& e) {
            throw LabProcessError(display_name(id) + ": the lab's process answered something that does not decode (" +
                                  e.what() + ")");
        }
    }

private:
    template <class Q, class A>
    static void read_back(Reader& r, A& arg) {
        if constexpr (is_out_parameter<Q>) get(r, arg);
    }
};

}  // namespace rasterlab::remote
