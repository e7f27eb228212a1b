#pragma once
// Length-prefixed messages on a stream socket, for both sides (README.md here).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace rasterlab::remote {

// Writes a 4-byte length and the bytes; false when the peer has gone.
bool write_message(int fd, const std::vector<std::byte>& bytes);

// The next message; nullopt at the end of the stream. Throws ProtocolError for a
// length over kMaxMessage or a stream that ends inside a message.
std::optional<std::vector<std::byte>> read_message(int fd);

}  // namespace rasterlab::remote
