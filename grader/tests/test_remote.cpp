// The wire format and the calls between a split lab's test program and its lab server
// (grader/remote/README.md): values round-trip; what the test program reads from the
// untrusted side is checked (a truncated message, a bool that is neither 0 nor 1, a
// count or an image larger than the message); exceptions come back as their own types;
// out parameters are written back; a lab process that ends during a call fails the call.
#include "support/catch.hpp"

#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rasterlab/error.hpp"
#include "rasterlab/image.hpp"
#include "remote/remote.hpp"
#include "remote/server.hpp"

namespace remote_test {
enum class Mood : int { calm = 1, loud = 7 };
struct Inner {
    double x = 0;
    bool flag = false;
};
struct Sample {
    int a = 0;
    Inner inner;
    std::vector<float> values;
    std::optional<glm::dmat3> m;
    std::string name;
};
}  // namespace remote_test

RASTERLAB_REMOTE_FIELDS(remote_test::Inner, x, flag)
RASTERLAB_REMOTE_FIELDS(remote_test::Sample, a, inner, values, m, name)

namespace {

using namespace rasterlab::remote;
using remote_test::Inner;
using remote_test::Mood;
using remote_test::Sample;

template <class T>
T round_trip(const T& v) {
    Writer w;
    put(w, v);
    Reader r(w.buffer().data(), w.buffer().size());
    T out{};
    get(r, out);
    r.expect_end();
    return out;
}

std::vector<std::byte> bytes_of(std::initializer_list<int> b) {
    std::vector<std::byte> out;
    for (int x : b) out.push_back(static_cast<std::byte>(x));
    return out;
}

}  // namespace

TEST_CASE("grader.remote.wire.round_trips", "[grader]") {
    CHECK(round_trip(true));
    CHECK_FALSE(round_trip(false));
    CHECK(round_trip(-123456789) == -123456789);
    CHECK(round_trip(0.1 + 0.2) == 0.1 + 0.2);  // the bytes, not a decimal form
    CHECK(round_trip(Mood::loud) == Mood::loud);
    CHECK(round_trip(glm::dvec3(1, -2, 3.5)) == glm::dvec3(1, -2, 3.5));
    const glm::mat4 m(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);
    CHECK(round_trip(m) == m);
    const glm::dquat q(0.5, -0.5, 0.25, 0.125);  // (w, x, y, z)
    CHECK(round_trip(q) == q);
    CHECK(round_trip(std::array<int, 3>{4, 5, 6}) == std::array<int, 3>{4, 5, 6});
    CHECK(round_trip(std::vector<int>{}).empty());
    CHECK(round_trip(std::string("a\0b", 3)) == std::string("a\0b", 3));
    CHECK(round_trip(std::filesystem::path("/x/y.png")) == std::filesystem::path("/x/y.png"));
    CHECK_FALSE(round_trip(std::optional<int>()).has_value());

    rasterlab::Image<float> img(3, 2, 4);
    for (std::size_t i = 0; i < img.storage().size(); ++i) img.storage()[i] = static_cast<float>(i) * 0.5f;
    const auto back = round_trip(img);
    CHECK(back.width() == 3);
    CHECK(back.height() == 2);
    CHECK(back.channels() == 4);
    CHECK(back.storage() == img.storage());
    CHECK(round_trip(rasterlab::Image<float>()).empty());

    Sample s;
    s.a = 42;
    s.inner = {2.5, true};
    s.values = {1.f, 2.f};
    s.m = glm::dmat3(2.0);
    s.name = "node";
    const Sample t = round_trip(s);
    CHECK(t.a == 42);
    CHECK(t.inner.x == 2.5);
    CHECK(t.inner.flag);
    CHECK(t.values == s.values);
    REQUIRE(t.m.has_value());
    CHECK(*t.m == glm::dmat3(2.0));
    CHECK(t.name == "node");
}

TEST_CASE("grader.remote.wire.rejects_malformed_messages", "[grader]") {
    SECTION("a bool that is neither 0 nor 1") {
        const auto b = bytes_of({2});
        Reader r(b.data(), b.size());
        bool v = false;
        CHECK_THROWS_AS(get(r, v), ProtocolError);
    }
    SECTION("a bool inside a class type") {
        Writer w;
        put(w, 1.0);
        w.raw(std::uint8_t{0xff});
        Reader r(w.buffer().data(), w.buffer().size());
        Inner v;
        CHECK_THROWS_AS(get(r, v), ProtocolError);
    }
    SECTION("a message that ends inside a value") {
        Writer w;
        put(w, 1.0);
        Reader r(w.buffer().data(), 5);
        double v = 0;
        CHECK_THROWS_AS(get(r, v), ProtocolError);
    }
    SECTION("a count larger than the message") {
        Writer w;
        w.raw(std::uint32_t{1u << 30});
        Reader r(w.buffer().data(), w.buffer().size());
        std::vector<double> v;
        CHECK_THROWS_AS(get(r, v), ProtocolError);
        std::string s;
        Reader r2(w.buffer().data(), w.buffer().size());
        CHECK_THROWS_AS(get(r2, s), ProtocolError);
    }
    SECTION("an image larger than the message, or of a bad size") {
        for (const auto& [wd, ht, ch] : {std::array<int, 3>{65536, 65536, 4}, {-1, 2, 1}, {2, 2, 0}}) {
            INFO("image " << wd << "x" << ht << "x" << ch);
            Writer w;
            w.put_all(wd, ht, ch);
            w.raw(1.0f);
            Reader r(w.buffer().data(), w.buffer().size());
            rasterlab::Image<float> img;
            CHECK_THROWS_AS(get(r, img), ProtocolError);
        }
    }
    SECTION("bytes after the last value") {
        Writer w;
        put(w, 7);
        put(w, 8);
        Reader r(w.buffer().data(), w.buffer().size());
        int v = 0;
        get(r, v);
        CHECK_THROWS_AS(r.expect_end(), ProtocolError);
    }
}

// ------------------------------------------------------------------ calls through a lab server

namespace remote_test {
double scale(double x, int k) { return x * k; }
bool fill(const Inner& in, Sample& out) {  // an out parameter, as lab 3's setup_triangle has
    out.a += 1;
    out.inner = in;
    out.values.push_back(static_cast<float>(in.x));
    return true;
}
float total(std::span<const float> xs) {
    float s = 0;
    for (float x : xs) s += x;
    return s;
}
double todo(double) { throw rasterlab::NotImplemented("lab 0: todo"); }
double bad_input(double) { throw rasterlab::InputError("bad_input", "negative"); }
double bad_arg(double) { throw std::invalid_argument("no such thing"); }
double weird(double) { throw 42; }
double quits(double) { ::_exit(3); }
}  // namespace remote_test

namespace {

// The stubs, as stubs.cpp writes them for a lab.
double call_scale(double x, int k) { return Call<double(double, int)>::run("remote_test::scale(double, int)", x, k); }
bool call_fill(const Inner& in, Sample& out) {
    return Call<bool(const Inner&, Sample&)>::run("remote_test::fill", in, out);
}
float call_total(std::span<const float> xs) { return Call<float(std::span<const float>)>::run("remote_test::total", xs); }
double call_one(const char* id, double x) { return Call<double(double)>::run(id, x); }

// Starts a lab server (a forked child serving calls on a socket) and points this process's
// stubs at it, as the grader's test server does for a split lab.
void start_server() {
    add_function("remote_test::scale(double, int)", &handle<&remote_test::scale>);
    add_function("remote_test::fill", &handle<&remote_test::fill>);
    add_function("remote_test::total", &handle<&remote_test::total>);
    add_function("remote_test::todo", &handle<&remote_test::todo>);
    add_function("remote_test::bad_input", &handle<&remote_test::bad_input>);
    add_function("remote_test::bad_arg", &handle<&remote_test::bad_arg>);
    add_function("remote_test::weird", &handle<&remote_test::weird>);
    add_function("remote_test::quits", &handle<&remote_test::quits>);
    int sv[2];
    REQUIRE(::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) == 0);
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
        ::close(sv[0]);
        ::_exit(serve_calls(sv[1]));
    }
    ::close(sv[1]);
    ::setenv(kFdVariable, std::to_string(sv[0]).c_str(), 1);
}

}  // namespace

TEST_CASE("grader.remote.calls.without_a_lab_server", "[grader]") {
    ::unsetenv(kFdVariable);
    CHECK_THROWS_WITH(call_scale(1, 1), Catch::Matchers::ContainsSubstring(kFdVariable));
}

TEST_CASE("grader.remote.calls.through_a_lab_server", "[grader]") {
    start_server();
    CHECK(call_scale(1.5, 4) == 6.0);

    Sample out;
    out.a = 10;
    out.values = {9.f};
    CHECK(call_fill(Inner{2.0, true}, out));
    CHECK(out.a == 11);  // written back, not a copy
    CHECK(out.inner.flag);
    CHECK(out.values == std::vector<float>{9.f, 2.f});

    const std::vector<float> xs{1.f, 2.f, 3.5f};
    CHECK(call_total(xs) == 6.5f);

    // The student's exceptions, as their own types and messages.
    CHECK_THROWS_AS(call_one("remote_test::todo", 1), rasterlab::NotImplemented);
    CHECK_THROWS_WITH(call_one("remote_test::todo", 1), "rasterlab::NotImplemented: lab 0: todo");
    try {
        call_one("remote_test::bad_input", 1);
        FAIL("no InputError");
    } catch (const rasterlab::InputError& e) {
        CHECK(e.where() == "bad_input");
        CHECK(e.reason() == "negative");
    }
    CHECK_THROWS_AS(call_one("remote_test::bad_arg", 1), std::invalid_argument);
    CHECK_THROWS_WITH(call_one("remote_test::weird", 1), Catch::Matchers::ContainsSubstring("not a std::exception"));
    CHECK_THROWS_WITH(call_one("remote_test::missing", 1), Catch::Matchers::ContainsSubstring("no such function"));
    CHECK(call_scale(2, 3) == 6.0);  // still serving

    // A lab process that ends during a call: that call and every later one fail, and say why.
    CHECK_THROWS_WITH(call_one("remote_test::quits", 1), Catch::Matchers::ContainsSubstring("ended during this call"));
    CHECK_THROWS_WITH(call_scale(1, 1), Catch::Matchers::ContainsSubstring("has ended"));
    int status = 0;
    ::wait(&status);
    CHECK(WIFEXITED(status));
}
