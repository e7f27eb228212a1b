#pragma once
// rasterlab_view's two processes and the wire between them. Not a lab file.
//
//   rasterlab_view         the HTTP server: serves the page, checks requests,
//                          writes screenshots. Links no lab: student code never
//                          runs in it.
//   rasterlab_view_worker  the renderer: loads the scene once, then draws one
//                          frame per request with the labs of the build. It may
//                          crash or hang (it runs student code); the server then
//                          reports it, kills it if needed, and starts a new one.
//
// They talk over a socketpair (the worker's end is its file descriptor 3). A
// message is a 4-byte little-endian length and that many bytes (at most
// kMaxMessage). A request is one message: its kind, a newline, then its
// arguments, each ended by a NUL byte ("frame\n--aa\0msaa4\0"); the kinds are init
// (check the view's starting options, return the starting camera), frame (one
// frame of the page), screenshot (the picture as ./lab render's PNG bytes) and
// quit (view/worker.cpp). The worker answers
// every request with two messages: "STATUS\n" + a JSON object, then the picture
// (PNG bytes; empty when there is none). STATUS is one of
//   ok      the frame was drawn (fallbacks, if any, are in the JSON's messages)
//   option  a bad option: the JSON's "error" names it (the server answers 400)
//   input   a bad file named by an option, e.g. --env (400)
//   failed  the frame failed for another reason, e.g. an exception thrown by a
//           lab function (500; the worker lives on)
// On start the worker sends one message, "ready\n{scene facts}" or
// "failed\n{error}", before it reads any request.
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "rasterlab/json.hpp"  // json_string: the JSON of the replies

namespace rasterlab::view {

inline constexpr std::uint32_t kMaxMessage = 256u << 20;
inline constexpr int kWorkerFd = 3;

using Clock = std::chrono::steady_clock;

// Writes all of `data` (never raises SIGPIPE). False when the peer is gone.
inline bool write_all(int fd, const void* data, std::size_t n) {
    const char* p = static_cast<const char*>(data);
    while (n > 0) {
        const ssize_t k = ::send(fd, p, n, MSG_NOSIGNAL);
        if (k < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        p += k;
        n -= static_cast<std::size_t>(k);
    }
    return true;
}

inline bool send_message(int fd, std::string_view body) {
    if (body.size() > kMaxMessage) return false;
    const std::uint32_t n = static_cast<std::uint32_t>(body.size());
    const unsigned char len[4] = {static_cast<unsigned char>(n), static_cast<unsigned char>(n >> 8),
                                  static_cast<unsigned char>(n >> 16), static_cast<unsigned char>(n >> 24)};
    return write_all(fd, len, 4) && write_all(fd, body.data(), body.size());
}

enum class ReadStatus { ok, closed, timeout, error };

// Reads exactly n bytes before `deadline` (Clock::time_point::max(): no limit).
inline ReadStatus read_all(int fd, void* data, std::size_t n, Clock::time_point deadline) {
    char* p = static_cast<char*>(data);
    while (n > 0) {
        if (deadline != Clock::time_point::max()) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
            if (left <= 0) return ReadStatus::timeout;
            pollfd pfd{fd, POLLIN, 0};
            const int r = ::poll(&pfd, 1, static_cast<int>(left > 60000 ? 60000 : left));
            if (r < 0 && errno == EINTR) continue;
            if (r < 0) return ReadStatus::error;
            if (r == 0) continue;  // the loop checks the deadline
        }
        const ssize_t k = ::recv(fd, p, n, 0);
        if (k == 0) return ReadStatus::closed;
        if (k < 0) {
            if (errno == EINTR) continue;
            return errno == ECONNRESET ? ReadStatus::closed : ReadStatus::error;
        }
        p += k;
        n -= static_cast<std::size_t>(k);
    }
    return ReadStatus::ok;
}

inline ReadStatus recv_message(int fd, std::string& out, Clock::time_point deadline = Clock::time_point::max()) {
    unsigned char len[4];
    if (const ReadStatus s = read_all(fd, len, 4, deadline); s != ReadStatus::ok) return s;
    const std::uint32_t n = std::uint32_t{len[0]} | std::uint32_t{len[1]} << 8 | std::uint32_t{len[2]} << 16 |
                            std::uint32_t{len[3]} << 24;
    if (n > kMaxMessage) return ReadStatus::error;
    out.resize(n);
    return n == 0 ? ReadStatus::ok : read_all(fd, out.data(), n, deadline);
}

inline std::string pack_request(std::string_view kind, const std::vector<std::string>& args) {
    std::string s(kind);
    s += '\n';
    for (const std::string& a : args) {
        s += a;
        s += '\0';
    }
    return s;
}

inline bool unpack_request(std::string_view msg, std::string& kind, std::vector<std::string>& args) {
    const std::size_t nl = msg.find('\n');
    if (nl == std::string_view::npos) return false;
    kind = std::string(msg.substr(0, nl));
    args.clear();
    std::size_t start = nl + 1;
    while (start < msg.size()) {
        const std::size_t end = msg.find('\0', start);
        if (end == std::string_view::npos) return false;
        args.emplace_back(msg.substr(start, end - start));
        start = end + 1;
    }
    return true;
}

// The first line of a reply (its status) and the rest (the JSON).
inline void split_reply(const std::string& msg, std::string& status, std::string& json) {
    const std::size_t nl = msg.find('\n');
    status = msg.substr(0, nl);
    json = nl == std::string::npos ? std::string("{}") : msg.substr(nl + 1);
}

}  // namespace rasterlab::view
