// The lab server's side: server.hpp.
#include "remote/server.hpp"

#include <exception>
#include <map>
#include <new>
#include <stdexcept>
#include <string>

#include "rasterlab/error.hpp"
#include "remote/frames.hpp"

namespace rasterlab::remote {
namespace {

std::map<std::string, Handler>& table() {
    static std::map<std::string, Handler> t;
    return t;
}

constexpr std::size_t kMaxWhat = 16384;  // bytes of an exception's message sent back

void thrown(Writer& out, Thrown kind, const char* what) {
    out.buffer().clear();
    put(out, Status::threw);
    put(out, kind);
    std::string w = what ? what : "";
    if (w.size() > kMaxWhat) w.resize(kMaxWhat);
    put(out, w);
}

// Runs one request into `out`: the status, then the values.
void run(const std::vector<std::byte>& request, Writer& out) {
    Reader in(request.data(), request.size());
    std::string id;
    get(in, id);
    const auto it = table().find(id);
    if (it == table().end()) {
        put(out, Status::no_such_function);
        return;
    }
    put(out, Status::ok);
    try {
        it->second(in, out);
    } catch (const rasterlab::NotImplemented& e) {
        thrown(out, Thrown::not_implemented, e.what());
    } catch (const rasterlab::InputError& e) {
        thrown(out, Thrown::input_error, e.what());
        std::string where = e.where(), reason = e.reason();
        if (where.size() > kMaxWhat) where.resize(kMaxWhat);
        if (reason.size() > kMaxWhat) reason.resize(kMaxWhat);
        put(out, where);
        put(out, reason);
    } catch (const rasterlab::Error& e) {
        thrown(out, Thrown::error, e.what());
    } catch (const std::invalid_argument& e) {
        thrown(out, Thrown::invalid_argument, e.what());
    } catch (const std::domain_error& e) {
        thrown(out, Thrown::domain_error, e.what());
    } catch (const std::length_error& e) {
        thrown(out, Thrown::length_error, e.what());
    } catch (const std::out_of_range& e) {
        thrown(out, Thrown::out_of_range, e.what());
    } catch (const std::logic_error& e) {
        thrown(out, Thrown::logic_error, e.what());
    } catch (const std::range_error& e) {
        thrown(out, Thrown::range_error, e.what());
    } catch (const std::overflow_error& e) {
        thrown(out, Thrown::overflow_error, e.what());
    } catch (const std::underflow_error& e) {
        thrown(out, Thrown::underflow_error, e.what());
    } catch (const std::runtime_error& e) {
        thrown(out, Thrown::runtime_error, e.what());
    } catch (const std::bad_alloc& e) {
        thrown(out, Thrown::bad_alloc, e.what());
    } catch (const std::exception& e) {
        thrown(out, Thrown::other, e.what());
    } catch (...) {
        thrown(out, Thrown::not_std, "");
    }
}

}  // namespace

void add_function(const char* id, Handler h) { table()[id] = h; }

int serve_calls(int fd) {
    for (;;) {
        std::optional<std::vector<std::byte>> request;
        try {
            request = read_message(fd);
        } catch (const ProtocolError&) {
            return 4;
        }
        if (!request) return 0;
        Writer out;
        try {
            run(*request, out);
        } catch (const ProtocolError&) {
            return 4;  // (the test program sent it: it is trusted, so this is a bug)
        }
        if (!write_message(fd, out.buffer())) return 0;
    }
}

}  // namespace rasterlab::remote
