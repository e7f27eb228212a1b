#pragma once
// The lab server's side (README.md here): a table from a function's id to a handler
// that reads the arguments, calls the student's function and writes the result and
// the out parameters back. table.cpp fills it from calls/labNN.inc.
#include <cstddef>
#include <span>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "remote/remote.hpp"

namespace rasterlab::remote {

using Handler = void (*)(Reader& in, Writer& out);

void add_function(const char* id, Handler h);

// Serves calls on one connected socket until the test program closes it; returns the
// process exit code (0 at the end of the stream).
int serve_calls(int fd);

// What the server holds an argument of parameter type P in while the function runs:
// the value itself, or a vector for a span.
template <class V>
struct HeldValue {
    using type = V;
};
template <class T, std::size_t E>
struct HeldValue<std::span<T, E>> {
    using type = std::vector<std::remove_const_t<T>>;
};
template <class P>
struct Held : HeldValue<std::remove_cvref_t<P>> {};

template <class P, class H>
void write_back(Writer& out, const H& held) {
    if constexpr (is_out_parameter<P>) put(out, held);
}

template <class R, class... P, std::size_t... I>
void invoke(R (*f)(P...), Reader& in, Writer& out, std::index_sequence<I...>) {
    std::tuple<typename Held<P>::type...> held;
    (get(in, std::get<I>(held)), ...);
    in.expect_end();
    if constexpr (std::is_void_v<R>) {
        f(static_cast<P>(std::get<I>(held))...);
    } else {
        const R result = f(static_cast<P>(std::get<I>(held))...);
        put(out, result);
    }
    (write_back<P>(out, std::get<I>(held)), ...);
}

template <class R, class... P>
constexpr std::size_t arity(R (*)(P...)) {
    return sizeof...(P);
}

template <auto F>
void handle(Reader& in, Writer& out) {
    invoke(F, in, out, std::make_index_sequence<arity(F)>{});
}

}  // namespace rasterlab::remote
