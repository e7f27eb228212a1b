// The test program's side of a call: remote.hpp.
#include <cerrno>
#include <cstdlib>
#include <mutex>
#include <new>
#include <string>

#include "rasterlab/error.hpp"
#include "remote/frames.hpp"
#include "remote/remote.hpp"

namespace rasterlab::remote {
namespace {

// One call at a time on the one socket: a test may call from several threads (a
// renderer's tiles), and each request must meet its own reply.
std::mutex g_mutex;
int g_fd = -1;             // the socket, once found
std::string g_broken;      // why the connection can no longer be used

int connection(const char* id) {
    if (g_fd < 0) {  // (looked up until found: a test may set it after a call failed)
        const char* v = std::getenv(kFdVariable);
        char* end = nullptr;
        const long n = v ? std::strtol(v, &end, 10) : -1;
        g_fd = (v && *v && end && *end == '\0' && n > 2 && n < 1024) ? static_cast<int>(n) : -1;
    }
    if (g_fd < 0)
        throw LabProcessError(std::string(id) + ": this test program calls the lab's functions in a separate "
                              "process, and it was started without one (" + kFdVariable +
                              " is not set): the grader starts both");
    if (!g_broken.empty())
        throw LabProcessError(std::string(id) + ": the lab's process has ended (at an earlier call: " + g_broken + ")");
    return g_fd;
}

[[noreturn]] void rethrow(Reader& r) {
    Thrown kind{};
    std::string what;
    get(r, kind);
    get(r, what);
    switch (kind) {
        case Thrown::not_implemented: {
            const std::string prefix = "rasterlab::NotImplemented: ";
            throw rasterlab::NotImplemented(what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what);
        }
        case Thrown::input_error: {
            std::string where, reason;
            get(r, where);
            get(r, reason);
            throw rasterlab::InputError(where, reason);
        }
        case Thrown::error: throw rasterlab::Error(what);
        case Thrown::invalid_argument: throw std::invalid_argument(what);
        case Thrown::domain_error: throw std::domain_error(what);
        case Thrown::length_error: throw std::length_error(what);
        case Thrown::out_of_range: throw std::out_of_range(what);
        case Thrown::logic_error: throw std::logic_error(what);
        case Thrown::range_error: throw std::range_error(what);
        case Thrown::overflow_error: throw std::overflow_error(what);
        case Thrown::underflow_error: throw std::underflow_error(what);
        case Thrown::runtime_error: throw std::runtime_error(what);
        case Thrown::bad_alloc: throw std::bad_alloc();
        case Thrown::other: throw std::runtime_error(what);
        case Thrown::not_std: throw std::runtime_error("an exception that is not a std::exception");
    }
    throw ProtocolError("an exception of an unknown kind (" + std::to_string(static_cast<int>(kind)) + ")");
}

}  // namespace

std::string display_name(const char* id) {
    std::string s(id);
    s = s.substr(0, s.find('('));
    return s.rfind("rasterlab::", 0) == 0 ? s.substr(11) : s;
}

std::vector<std::byte> exchange(const char* full_id, const std::vector<std::byte>& request) {
    const std::string name = display_name(full_id);
    const char* id = name.c_str();
    std::unique_lock lock(g_mutex);
    const int fd = connection(id);
    std::optional<std::vector<std::byte>> reply;
    try {
        if (!write_message(fd, request)) {
            g_broken = "the lab's process has ended (it crashed, exited or was killed: see its output)";
            throw LabProcessError(std::string(id) + ": " + g_broken);
        }
        reply = read_message(fd);
    } catch (const ProtocolError& e) {
        g_broken = std::string("the lab's process broke the protocol (") + e.what() + ")";
        throw LabProcessError(std::string(id) + ": " + g_broken);
    }
    if (!reply) {
        g_broken = "the lab's process ended during this call (it crashed, exited or was killed: see its output)";
        throw LabProcessError(std::string(id) + ": " + g_broken);
    }
    if (reply->empty()) throw LabProcessError(std::string(id) + ": the lab's process sent an empty reply");
    lock.unlock();
    const auto status = static_cast<Status>((*reply)[0]);
    std::vector<std::byte> values(reply->begin() + 1, reply->end());
    if (status == Status::ok) return values;
    try {
        Reader r(values.data(), values.size());
        if (status == Status::threw) rethrow(r);
    } catch (const ProtocolError& e) {
        throw LabProcessError(std::string(id) + ": the lab's process sent an exception that does not decode (" +
                              e.what() + ")");
    }
    if (status == Status::no_such_function)
        throw LabProcessError(std::string(id) + ": the lab's process has no such function (its table is out of date)");
    throw LabProcessError(std::string(id) + ": the lab's process sent an unknown status " +
                          std::to_string(static_cast<int>(status)));
}

}  // namespace rasterlab::remote
