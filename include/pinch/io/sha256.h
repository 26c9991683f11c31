// Content hashes that tie skeletons and databases to the exact part file they were made from.
#pragma once
#include <cstdint>
#include <string>

namespace pinch::io {

/// Lower-case hex SHA-256 of a byte string.
std::string sha256_hex(const std::string& bytes);

/// SHA-256 of a file's content from byte `from` on, read in pieces; throws InputError when it cannot be read.
std::string sha256_file(const std::string& path, std::uint64_t from = 0);

}  // namespace pinch::io
