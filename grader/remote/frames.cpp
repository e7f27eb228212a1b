// Length-prefixed messages: frames.hpp.
#include "remote/frames.hpp"

#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

#include "remote/remote.hpp"

namespace rasterlab::remote {
namespace {

bool write_all(int fd, const std::byte* p, std::size_t n) {
    while (n > 0) {
        const ssize_t k = ::send(fd, p, n, MSG_NOSIGNAL);
        if (k < 0 && errno == EINTR) continue;
        if (k <= 0) return false;
        p += k;
        n -= static_cast<std::size_t>(k);
    }
    return true;
}

// Reads n bytes: n, or fewer at the end of the stream.
std::size_t read_all(int fd, std::byte* p, std::size_t n) {
    std::size_t got = 0;
    while (got < n) {
        const ssize_t k = ::read(fd, p + got, n - got);
        if (k < 0 && errno == EINTR) continue;
        if (k <= 0) break;
        got += static_cast<std::size_t>(k);
    }
    return got;
}

}  // namespace

bool write_message(int fd, const std::vector<std::byte>& bytes) {
    if (bytes.size() > kMaxMessage) return false;
    const auto n = static_cast<std::uint32_t>(bytes.size());
    std::byte head[4];
    std::memcpy(head, &n, 4);
    return write_all(fd, head, 4) && write_all(fd, bytes.data(), bytes.size());
}

std::optional<std::vector<std::byte>> read_message(int fd) {
    std::byte head[4];
    const std::size_t h = read_all(fd, head, 4);
    if (h == 0) return std::nullopt;
    if (h < 4) throw ProtocolError("the stream ends inside a message's length");
    std::uint32_t n = 0;
    std::memcpy(&n, head, 4);
    if (n > kMaxMessage)
        throw ProtocolError("a message of " + std::to_string(n) + " bytes, over the limit of " +
                            std::to_string(kMaxMessage));
    std::vector<std::byte> bytes(n);
    if (read_all(fd, bytes.data(), n) < n) throw ProtocolError("the stream ends inside a message");
    return bytes;
}

}  // namespace rasterlab::remote
